// The paper's step (v += a dt, then x += v dt; held nodes re-imposed) run by
// the fused kernel kernels::FusedSymplecticEuler (integrators/fused/fused_euler.hpp):
// one pass over x and v per step instead of accel() + update. Values equal
// the clear SymplecticEuler's (the kernel performs the same operations in the
// same order). A run of k steps from the driver is one kernel call per batch
// of at most 64 steps; the state is checked for non-finite values after each
// batch. Scenes the kernel cannot run (rigid objects, force disturbances,
// grids under 3 x 3) are refused: init() records why, steps() returns it as a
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
  bool adaptive() const override { return false; }

  void init(const Model<T>& model, T* y, double, const IntegratorConfig&) override {
    y_ = y;
    n_ = model.state_size();
    this->stats_ = {};
    refused_.clear();
    const SecondOrderModel<T>* so = model.second_order();
    std::string why = "it is first-order";
    if (so && (so->has_sponge() || !so->wavemakers().empty())) why = "absorbing edges and wave makers are not in its pass";
    if (!so || so->has_sponge() || !so->wavemakers().empty() || !kernels::FusedSymplecticEuler<T>::supports(*so, &why)) {
      refused_ = "symplectic_euler_fused does not support this scene: " + why + " (use symplectic_euler)";
      return;
    }
    nd_ = so->ndof();
    kernel_.init(*so, 0);
  }

  Outcome steps(double t, double h, long k) override {
    t_ = t;
    if (!refused_.empty()) return {OutcomeStatus::library_error, refused_};
    constexpr long kBatch = 64;  // bounds the work between finiteness checks
    for (long done = 0; done < k;) {
      const long b = std::min(kBatch, k - done);
      kernel_.step(y_, y_ + nd_, h, static_cast<int>(b));
      for (long q = 0; q < b; ++q) t_ += h;
      done += b;
      this->stats_.steps += b;
      this->stats_.rhs_evals += b;  // one force evaluation per step
      if (!finite()) return {OutcomeStatus::non_finite, "state became non-finite at t = " + std::to_string(t_)};
    }
    return {};
  }
  void reset(double t) override {  // nothing cached between steps
    t_ = t;
    ++this->stats_.restarts;
  }
  double time() const override { return t_; }

 private:
  bool finite() const {
    T s = T(0);  // a NaN/Inf anywhere propagates into the sum
    for (std::size_t d = 0; d < n_; ++d) s += y_[d] * T(0);
    return s == T(0);
  }
  kernels::FusedSymplecticEuler<T> kernel_;
  T* y_ = nullptr;
  double t_ = 0;
  std::size_t n_ = 0, nd_ = 0;
  std::string refused_;
};

}  // namespace wavetank
