// A run driven from an experiment through the one driver (run/driver.hpp):
// scene -> model + integrator bound to an in-memory state (precision T). The
// caller may set the initial state (one lattice mode, a shaped pulse) before
// start(), then reads the state at its sample times, which are declared up
// front and become the run's snapshot events (a private copy of the scene
// records nothing else, so the steps are exactly those of a run that stops
// at the samples). Disturbances of the scene are applied by the driver at
// their times, as in every run.
#pragma once
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "integrators/registry.hpp"
#include "models/aligned.hpp"
#include "run/driver.hpp"

namespace wavetank::exp {

template <class T = double>
class DirectRun {
 public:
  DirectRun(const Scene& sc, std::vector<double> sample_times)
      : scene_(sample_scene(sc, std::move(sample_times))), model_(make_second_order_model<T>(scene_)),
        integ_(make_integrator<T>(scene_.time.integrator)), driver_(scene_, *model_, *integ_) {}
  const SecondOrderModel<T>& model() const { return *model_; }
  const ModelParams& params() const { return scene_.params; }
  std::size_t nodes() const { return model_->nodes(); }
  // Vertical displacement and velocity of node k (writable before start()).
  T& uz(std::size_t k) { return driver_.state()[zoff() + k]; }
  T& vz(std::size_t k) { return driver_.state()[model_->ndof() + zoff() + k]; }
  void start() { driver_.start(); }
  // To sample time t (one of the declared ones); false (message in error())
  // when the integrator failed or the state blew up.
  bool advance_to(double t) {
    driver_.advance_until(t);
    const RunReport& r = driver_.report();
    if (r.status != RunStatus::completed) {
      error_ = r.message;
      return false;
    }
    return true;
  }
  void heights(std::vector<double>& z) const {
    z.resize(nodes());
    model_->heights(driver_.state(), z.data());
  }
  const T* displacements() const { return driver_.state(); }
  double time() const { return driver_.time(); }
  long steps() const { return integ_->stats().steps; }
  const std::string& error() const { return error_; }

 private:
  static Scene sample_scene(Scene sc, std::vector<double> times) {
    for (double t : times) sc.time.t_end = std::max(sc.time.t_end, t);  // the run reaches every sample
    sc.record.snapshots = std::move(times);
    sc.record.series_dt = sc.time.t_end;  // rows at 0 and t_end only: no other stops
    sc.record.probes.clear();
    return sc;
  }
  std::size_t zoff() const { return model_->components() == 3 ? 2 * model_->nodes() : 0; }
  Scene scene_;
  std::unique_ptr<SecondOrderModel<T>> model_;
  std::unique_ptr<Integrator<T>> integ_;
  Driver<T> driver_;
  std::string error_;
};

}  // namespace wavetank::exp
