// A run driven directly from an experiment: scene -> model + integrator bound
// to an in-memory state, the caller sets the initial state (e.g. one lattice
// mode, a shaped pulse) and reads heights between advance_to() calls. Used
// where run_scene()'s disturbance timeline and file output are not needed.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "integrators/registry.hpp"
#include "integrators/run.hpp"
#include "models/aligned.hpp"
#include "models/model.hpp"

namespace wavetank::exp {

class DirectRun {
 public:
  explicit DirectRun(const Scene& sc)
      : scene_(sc), model_(make_model<double>(sc)), integ_(make_integrator<double>(sc.time.integrator)),
        y_(model_->state_size(), 0.0) {}
  const Model<double>& model() const { return *model_; }
  const ModelParams& params() const { return scene_.params; }
  std::size_t nodes() const { return model_->nodes(); }
  // Vertical displacement and velocity of node k (writable before start()).
  double& uz(std::size_t k) { return y_[zoff() + k]; }
  double& vz(std::size_t k) { return y_[model_->ndof() + zoff() + k]; }
  // Binds the integrator at t = 0 after the caller set the initial state.
  void start() {
    model_->project(0.0, y_.data(), y_.data() + model_->ndof());
    integ_->init(*model_, y_.data(), 0.0, integrator_config(scene_));
    started_ = true;
  }
  // false (message in error()) when the integrator failed or the state blew up.
  bool advance_to(double t) {
    if (!ok_) return false;
    const Outcome o = integ_->advance_to(t);
    if (!o.ok()) {
      ok_ = false;
      error_ = o.message;
    }
    return ok_;
  }
  void heights(std::vector<double>& z) const {
    z.resize(nodes());
    model_->heights(y_.data(), z.data());
  }
  double time() const { return integ_->time(); }
  const std::string& error() const { return error_; }
  bool ok() const { return ok_; }

 private:
  std::size_t zoff() const { return model_->components() == 3 ? 2 * model_->nodes() : 0; }
  Scene scene_;
  std::unique_ptr<Model<double>> model_;
  std::unique_ptr<Integrator<double>> integ_;
  AlignedVector<double> y_;
  bool started_ = false, ok_ = true;
  std::string error_;
};

}  // namespace wavetank::exp
