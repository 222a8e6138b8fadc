// The paper's step (v += a dt, then x += v dt; constraints re-imposed) run by
// the fused kernel kernels::FusedSymplecticEuler (integrators/fused/fused_euler.hpp):
// one pass over x and v per step instead of accel() + update + project().
// Values equal the clear SymplecticEuler's (the kernel performs the same
// operations in the same order). Steps of dt up to t_out, the last one
// shorter, as FixedStepIntegrator; whole dt steps are batched into one kernel
// call, the state is checked for non-finite values after each batch.
// Scenes the kernel cannot run (rigid objects, force disturbances, grids under
// 3 x 3) are refused: init() records why, advance_to() returns it as a
// library_error Outcome (the driver reports "integrator failed ...").
#pragma once
#include <algorithm>
#include <cmath>
#include <string>

#include "integrators/integrator.hpp"
#include "integrators/fused/fused_euler.hpp"

namespace wavetank {

template <class T>
class FusedSymplecticEulerIntegrator final : public Integrator<T> {
 public:
  std::string name() const override { return "symplectic_euler_fused"; }

  void init(const Model<T>& model, T* y, double t0, const IntegratorConfig& cfg) override {
    y_ = y;
    t_ = t0;
    cfg_ = cfg;
    nd_ = model.ndof();
    this->stats_ = {};
    refused_.clear();
    std::string why;
    if (!kernels::FusedSymplecticEuler<T>::supports(model, &why)) {
      refused_ = "symplectic_euler_fused does not support this scene: " + why + " (use symplectic_euler)";
      return;
    }
    kernel_.init(model, 0);
  }

  Outcome advance_to(double t_out) override {
    if (!refused_.empty()) return {OutcomeStatus::library_error, refused_};
    const double eps = 1e-9 * cfg_.dt;  // as FixedStepIntegrator: closer steps are merged
    // batches bound the work between finiteness checks (and honour max_steps)
    constexpr long kBatch = 64;
    while (t_out - t_ > eps) {
      const long left = cfg_.max_steps - this->stats_.steps;
      if (left <= 0)
        return {OutcomeStatus::step_limit,
                "step limit of " + std::to_string(cfg_.max_steps) + " reached at t = " + std::to_string(t_)};
      // whole dt steps that stay clear of t_out, counted with the same
      // accumulated t as FixedStepIntegrator (so both take the same steps);
      // then one shorter (or exact) last step
      const long limit = std::min(left, kBatch);
      long k = 0;
      double tt = t_;
      while (k < limit && !(tt + cfg_.dt > t_out - eps)) {
        tt += cfg_.dt;
        ++k;
      }
      if (k > 0) {
        kernel_.step(y_, y_ + nd_, cfg_.dt, static_cast<int>(k));
        t_ = tt;
      } else {
        k = 1;
        kernel_.step(y_, y_ + nd_, t_out - t_, 1);
        t_ = t_out;
      }
      this->stats_.steps += k;
      this->stats_.rhs_evals += k;  // one force evaluation per step
      if (!finite())
        return {OutcomeStatus::non_finite, "state became non-finite at t = " + std::to_string(t_)};
    }
    t_ = t_out;
    return {};
  }
  void reset() override {}  // nothing cached between steps
  double time() const override { return t_; }

 private:
  bool finite() const {
    T s = T(0);  // a NaN/Inf anywhere propagates into the sum
    for (std::size_t d = 0; d < 2 * nd_; ++d) s += y_[d] * T(0);
    return s == T(0);
  }
  kernels::FusedSymplecticEuler<T> kernel_;
  T* y_ = nullptr;
  double t_ = 0;
  IntegratorConfig cfg_;
  std::size_t nd_ = 0;
  std::string refused_;
};

}  // namespace wavetank
