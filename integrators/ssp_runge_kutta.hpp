// Strong-stability-preserving Runge-Kutta methods in Shu-Osher form: each
// stage is a convex combination of forward-Euler steps, so any property a
// forward-Euler step keeps under dt <= dt_FE (positivity of the water depth,
// a TVD bound) is kept under the same step (SSP coefficient 1):
//   SSP-RK2 (Heun)   y1 = y + h f(t, y)
//                    y  = 1/2 y + 1/2 (y1 + h f(t + h, y1))                 (order 2)
//   SSP-RK3          y1 = y + h f(t, y)
//                    y2 = 3/4 y + 1/4 (y1 + h f(t + h, y1))
//                    y  = 1/3 y + 2/3 (y2 + h f(t + h/2, y2))               (order 3)
// (Shu & Osher 1988; Gottlieb, Shu & Tadmor 2001, SIAM Review 43). They see
// only y and the model's rhs, so they run first- and second-order models.
#pragma once
#include "integrators/fixed_step.hpp"

namespace wavetank {

template <class T>
class SspRk2 final : public FixedStepIntegrator<T> {
 public:
  std::string name() const override { return "ssp_rk2"; }

 protected:
  bool needs_second_order() const override { return false; }
  void allocate() override {
    f_.assign(this->n_, T(0));
    y1_.assign(this->n_, T(0));
  }
  bool step(double h) override {
    const std::size_t n = this->n_;
    T* y = this->y_;
    const T hh = static_cast<T>(h), half = T(0.5);
    const auto& m = *this->model_;
    m.rhs(this->t_, y, f_.data());
    for (std::size_t d = 0; d < n; ++d) y1_[d] = y[d] + hh * f_[d];
    m.rhs(this->t_ + h, y1_.data(), f_.data());
    for (std::size_t d = 0; d < n; ++d) y[d] = half * y[d] + half * (y1_[d] + hh * f_[d]);
    this->stats_.rhs_evals += 2;
    return true;
  }

 private:
  AlignedVector<T> f_, y1_;
};

template <class T>
class SspRk3 final : public FixedStepIntegrator<T> {
 public:
  std::string name() const override { return "ssp_rk3"; }

 protected:
  bool needs_second_order() const override { return false; }
  void allocate() override {
    f_.assign(this->n_, T(0));
    ys_.assign(this->n_, T(0));
  }
  bool step(double h) override {
    const std::size_t n = this->n_;
    T* y = this->y_;
    const T hh = static_cast<T>(h);
    const T a2 = T(0.75), b2 = T(0.25), a3 = T(1) / T(3), b3 = T(2) / T(3);
    const auto& m = *this->model_;
    m.rhs(this->t_, y, f_.data());
    for (std::size_t d = 0; d < n; ++d) ys_[d] = y[d] + hh * f_[d];
    m.rhs(this->t_ + h, ys_.data(), f_.data());
    for (std::size_t d = 0; d < n; ++d) ys_[d] = a2 * y[d] + b2 * (ys_[d] + hh * f_[d]);
    m.rhs(this->t_ + 0.5 * h, ys_.data(), f_.data());
    for (std::size_t d = 0; d < n; ++d) y[d] = a3 * y[d] + b3 * (ys_[d] + hh * f_[d]);
    this->stats_.rhs_evals += 3;
    return true;
  }

 private:
  AlignedVector<T> f_, ys_;
};

}  // namespace wavetank
