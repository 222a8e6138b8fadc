// Base of the own fixed-step methods: steps of dt up to t_out (the last one
// shortened to land on t_out), constraints re-imposed after every step,
// non-finite states reported as an Outcome.
#pragma once
#include <cmath>
#include <string>

#include "integrators/integrator.hpp"
#include "models/aligned.hpp"

namespace wavetank {

template <class T>
class FixedStepIntegrator : public Integrator<T> {
 public:
  void init(const Model<T>& model, T* y, double t0, const IntegratorConfig& cfg) override {
    model_ = &model;
    y_ = y;
    t_ = t0;
    cfg_ = cfg;
    nd_ = model.ndof();
    this->stats_ = {};
    allocate();
  }
  Outcome advance_to(double t_out) override {
    // tolerance for landing on t_out: steps closer than this are merged
    const double eps = 1e-9 * cfg_.dt;
    while (t_out - t_ > eps) {
      if (this->stats_.steps >= cfg_.max_steps)
        return {OutcomeStatus::step_limit, "step limit of " + std::to_string(cfg_.max_steps) + " reached at t = " +
                                               std::to_string(t_)};
      double h = cfg_.dt;
      if (t_ + h > t_out - eps) h = t_out - t_;
      if (!step(h)) return fail_;
      t_ += h;
      ++this->stats_.steps;
      model_->project(t_, y_, y_ + nd_);
      if (!finite()) return {OutcomeStatus::non_finite, "state became non-finite at t = " + std::to_string(t_)};
    }
    t_ = t_out;
    return {};
  }
  void reset() override { invalidate(); }
  double time() const override { return t_; }

 protected:
  virtual void allocate() {}
  // The caller changed y: drop anything cached from the previous step (FSAL).
  virtual void invalidate() {}
  // One step of size h from (t_, y_) in place; false (with fail_ set) when
  // the step could not be taken (e.g. Newton did not converge).
  virtual bool step(double h) = 0;
  bool finite() const {
    // cheap: a NaN/Inf anywhere propagates into the sum
    T s = T(0);
    for (std::size_t d = 0; d < 2 * nd_; ++d) s += y_[d] * T(0);
    return s == T(0);
  }
  T* x() { return y_; }
  T* v() { return y_ + nd_; }

  const Model<T>* model_ = nullptr;
  T* y_ = nullptr;
  double t_ = 0;
  IntegratorConfig cfg_;
  std::size_t nd_ = 0;
  Outcome fail_;
};

}  // namespace wavetank
