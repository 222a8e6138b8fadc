// A run driven directly from an experiment: scene -> model + integrator bound
// to an in-memory state (precision T), the caller sets the initial state (e.g.
// one lattice mode, a shaped pulse) or applies the scene's t = 0 disturbances,
// and reads heights between advance_to() calls. Used where run_scene()'s
// disturbance timeline and file output are not needed (field_run.hpp builds
// on it).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "models/aligned.hpp"
#include "models/model.hpp"

namespace wavetank::exp {

template <class T = double>
class DirectRun {
 public:
  explicit DirectRun(const Scene& sc)
      : scene_(sc), model_(make_model<T>(sc)), integ_(make_integrator<T>(sc.time.integrator)),
        y_(model_->state_size(), T(0)) {}
  const Model<T>& model() const { return *model_; }
  const ModelParams& params() const { return scene_.params; }
  std::size_t nodes() const { return model_->nodes(); }
  // Vertical displacement and velocity of node k (writable before start()).
  T& uz(std::size_t k) { return y_[zoff() + k]; }
  T& vz(std::size_t k) { return y_[model_->ndof() + zoff() + k]; }
  // The scene's velocity/position disturbances applied as run_scene() does
  // "just before the first step" (after project()); false when one acts at
  // t > 0 (not handled here). Call before start().
  bool apply_initial_disturbances() {
    const std::size_t nd = model_->ndof();
    model_->project(0.0, y_.data(), y_.data() + nd);
    for (std::size_t q = 0; q < model_->forcing().impulses.size(); ++q)
      if (model_->forcing().impulses[q].spec.t != 0.0) return false;
    for (std::size_t q = 0; q < model_->forcing().impulses.size(); ++q)
      model_->apply_impulse(q, y_.data(), y_.data() + nd);
    return true;
  }
  // Binds the integrator at t = 0 after the caller set the initial state.
  void start() {
    model_->project(0.0, y_.data(), y_.data() + model_->ndof());
    integ_->init(*model_, y_.data(), 0.0, integrator_config(scene_));
    started_ = true;
  }
  // false (message in error(), outcome in outcome()) when the integrator
  // failed or the state blew up.
  bool advance_to(double t) {
    if (!ok_) return false;
    outcome_ = integ_->advance_to(t);
    if (!outcome_.ok()) {
      ok_ = false;
      error_ = outcome_.message;
    }
    return ok_;
  }
  void heights(std::vector<double>& z) const {
    z.resize(nodes());
    model_->heights(y_.data(), z.data());
  }
  const T* displacements() const { return y_.data(); }
  double time() const { return integ_->time(); }
  long steps() const { return integ_->stats().steps; }
  const std::string& error() const { return error_; }
  const Outcome& outcome() const { return outcome_; }
  bool ok() const { return ok_; }

 private:
  std::size_t zoff() const { return model_->components() == 3 ? 2 * model_->nodes() : 0; }
  Scene scene_;
  std::unique_ptr<Model<T>> model_;
  std::unique_ptr<Integrator<T>> integ_;
  AlignedVector<T> y_;
  bool started_ = false, ok_ = true;
  std::string error_;
  Outcome outcome_;
};

}  // namespace wavetank::exp
