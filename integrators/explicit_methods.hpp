// The own explicit one-step methods on y = [x; v], y' = [v; a(t, x, v)]:
//   forward Euler   y1 = y0 + h f(t0, y0)                          (order 1)
//   classic RK4     four stages, weights 1/6 1/3 1/3 1/6            (order 4)
//   velocity Verlet with damping split off exactly (Strang):
//     v <- e^{-C h/2} v;  v += h/2 a_c(x0);  x += h v;  v += h/2 a_c(x1);  v <- e^{-C h/2} v
//   where a_c = (f(x) + f_ext(t)) / m is the conservative part (accel with v = 0)
//   and C = diag(gamma / m). The damping flow v' = -C v is solved exactly and
//   the undamped flow by Verlet (2nd order, symmetric); their symmetric
//   composition is symmetric, hence 2nd order (Hairer, Lubich, Wanner, GNI
//   II.5). Explicit damping inside the kick would drop it to 1st order.
#pragma once
#include <cmath>

#include "integrators/fixed_step.hpp"

namespace wavetank {

template <class T>
class ForwardEuler final : public FixedStepIntegrator<T> {
 public:
  std::string name() const override { return "forward_euler"; }

 protected:
  bool needs_second_order() const override { return false; }
  void allocate() override { f_.assign(this->n_, T(0)); }
  bool step(double h) override {
    this->model_->rhs(this->t_, this->y_, f_.data());
    ++this->stats_.rhs_evals;
    const T dt = static_cast<T>(h);
    for (std::size_t d = 0; d < this->n_; ++d) this->y_[d] += dt * f_[d];
    return true;
  }

 private:
  AlignedVector<T> f_;
};

template <class T>
class RungeKutta4 final : public FixedStepIntegrator<T> {
 public:
  std::string name() const override { return "rk4"; }

 protected:
  bool needs_second_order() const override { return false; }
  void allocate() override {
    const std::size_t n = this->n_;
    for (auto* b : {&k1_, &k2_, &k3_, &k4_, &tmp_}) b->assign(n, T(0));
  }
  bool step(double h) override {
    const std::size_t n = this->n_;
    T* y = this->y_;
    const double t = this->t_;
    const T hh = static_cast<T>(h), h2 = static_cast<T>(0.5 * h);
    const auto& m = *this->model_;
    m.rhs(t, y, k1_.data());
    for (std::size_t d = 0; d < n; ++d) tmp_[d] = y[d] + h2 * k1_[d];
    m.rhs(t + 0.5 * h, tmp_.data(), k2_.data());
    for (std::size_t d = 0; d < n; ++d) tmp_[d] = y[d] + h2 * k2_[d];
    m.rhs(t + 0.5 * h, tmp_.data(), k3_.data());
    for (std::size_t d = 0; d < n; ++d) tmp_[d] = y[d] + hh * k3_[d];
    m.rhs(t + h, tmp_.data(), k4_.data());
    this->stats_.rhs_evals += 4;
    const T w = hh / T(6);
    for (std::size_t d = 0; d < n; ++d) y[d] += w * (k1_[d] + T(2) * (k2_[d] + k3_[d]) + k4_[d]);
    return true;
  }

 private:
  AlignedVector<T> k1_, k2_, k3_, k4_, tmp_;
};

template <class T>
class VelocityVerlet final : public KickDriftIntegrator<T> {
 public:
  std::string name() const override { return "velocity_verlet"; }

 protected:
  void allocate() override {
    KickDriftIntegrator<T>::allocate();
    decay_.resize(this->nd_);
    decay_h_ = -1;
  }
  bool step(double h) override {
    const std::size_t n = this->nd_;
    T* x = this->x();
    T* v = this->v();
    const auto& m = *this->so_;
    if (h != decay_h_) {  // e^{-C h/2}; recomputed only when h changes (the last, shortened step)
      for (std::size_t d = 0; d < n; ++d) decay_[d] = static_cast<T>(std::exp(-0.5 * h * this->rate_[d]));
      decay_h_ = h;
    }
    // conservative acceleration at x0: reused from the previous step (FSAL)
    // unless the caller or an object projection changed x since
    this->first_kick_accel(this->t_, x);
    const T hh = static_cast<T>(h), h2 = static_cast<T>(0.5 * h);
    for (std::size_t d = 0; d < n; ++d) {
      v[d] = decay_[d] * v[d] + h2 * this->a_[d];
      x[d] += hh * v[d];
    }
    m.accel(this->t_ + h, x, this->zero_.data(), this->a_.data());
    ++this->stats_.rhs_evals;
    for (std::size_t d = 0; d < n; ++d) v[d] = decay_[d] * (v[d] + h2 * this->a_[d]);
    this->have_a_ = true;
    return true;
  }

 private:
  AlignedVector<T> decay_;
  double decay_h_ = -1;
};

}  // namespace wavetank
