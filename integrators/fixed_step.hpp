// Base of the own fixed-step methods: the driver hands it runs of k steps of
// size h from time t; each step is the method's step(h) at time t_, and a
// non-finite state after any step is reported as an Outcome (the sum of
// y * 0 is a NaN exactly when some component is not finite).
// Methods that need the mechanical split y = [x; v] (symplectic Euler,
// Verlet, the implicit velocity solvers) read so_; general ones (forward
// Euler, RK4) see only y and the model's rhs.
#pragma once
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "integrators/integrator.hpp"
#include "models/aligned.hpp"
#include "models/second_order_model.hpp"

namespace wavetank {

template <class T>
class FixedStepIntegrator : public Integrator<T> {
 public:
  bool adaptive() const final { return false; }
  void init(const Model<T>& model, T* y, double t0, const IntegratorConfig& cfg) override {
    model_ = &model;
    so_ = model.second_order();
    if (needs_second_order() && !so_)
      throw std::invalid_argument(this->name() + " needs a second-order (x, v) model; '" + model.name() +
                                  "' is first-order");
    y_ = y;
    t_ = t0;
    cfg_ = cfg;
    n_ = model.state_size();
    nd_ = so_ ? so_->ndof() : n_;
    this->stats_ = {};
    allocate();
  }
  Outcome steps(double t, double h, long k) override {
    t_ = t;
    for (long q = 0; q < k; ++q) {
      if (!step(h)) return fail_;  // time() stays at the start of the failed step
      t_ += h;
      ++this->stats_.steps;
      if (!finite()) return {OutcomeStatus::non_finite, "state became non-finite at t = " + std::to_string(t_)};
    }
    return {};
  }
  double time() const override { return t_; }
  void reset(double t) override {
    t_ = t;
    ++this->stats_.restarts;
    invalidate();
  }

 protected:
  // true for methods built on the split y = [x; v]
  virtual bool needs_second_order() const { return true; }
  virtual void allocate() {}
  // The caller changed y: drop anything cached from the previous step (FSAL).
  virtual void invalidate() {}
  // One step of size h from (t_, y_) in place; false (with fail_ set) when
  // the step could not be taken (e.g. Newton did not converge).
  virtual bool step(double h) = 0;
  bool finite() const {
    T s = T(0);
    for (std::size_t d = 0; d < n_; ++d) s += y_[d] * T(0);
    return s == T(0);
  }
  T* x() { return y_; }
  T* v() { return y_ + nd_; }

  const Model<T>* model_ = nullptr;
  const SecondOrderModel<T>* so_ = nullptr;  // null for a first-order model
  T* y_ = nullptr;
  double t_ = 0;
  IntegratorConfig cfg_;
  std::size_t n_ = 0;   // state size
  std::size_t nd_ = 0;  // second-order: length of x (and v); first-order: n_
  Outcome fail_;
};

// Base of the kick-drift methods with exact damping (velocity Verlet, the
// splitting compositions): a kick uses the conservative acceleration at x
// (zero velocity: the damping rate of each dof, rate_, is applied exactly by
// the method), and the acceleration of a step's last kick is reused by the
// next step's first (FSAL) until the caller changes the state or objects may
// have moved it.
template <class T>
class KickDriftIntegrator : public FixedStepIntegrator<T> {
 protected:
  void allocate() override {
    const std::size_t n = this->nd_;
    a_.assign(n, T(0));
    zero_.assign(n, T(0));
    rate_.resize(n);
    for (std::size_t d = 0; d < n; ++d) rate_[d] = this->so_->damping_rate(d);
    have_a_ = false;
  }
  void invalidate() override { have_a_ = false; }
  // a_ = the conservative acceleration at (t, x), unless the last kick's still holds
  void first_kick_accel(double t, const T* x) {
    if (!have_a_ || this->so_->has_objects()) {
      this->so_->accel(t, x, zero_.data(), a_.data());
      ++this->stats_.rhs_evals;
    }
  }

  AlignedVector<T> a_, zero_;
  std::vector<double> rate_;
  bool have_a_ = false;
};

}  // namespace wavetank
