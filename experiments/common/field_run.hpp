// Runs a scene whose disturbances all act at t = 0 with a registry integrator
// and hands the displacement state to a callback every `sample_dt`, so an
// experiment can measure fields (fronts, norms) on the fly and stop early
// (e.g. before a front reaches the walls). Same order of operations as the
// driver run_scene(): impulses "just before the first step", then project()
// (DirectRun::apply_initial_disturbances).
// An instability is a status, never an abort.
#pragma once
#include <cmath>
#include <functional>
#include <string>

#include "experiments/common/direct_run.hpp"

namespace wavetank::exp {

struct FieldRunResult {
  std::string status = "completed";  // completed (to t_max, or stopped by the callback) | unstable | failed
  std::string message;
  double t_stop = 0;
  long steps = 0;
};

// on_sample(t, model, x) -> keep going? (x = displacements, SoA by component)
template <class T>
FieldRunResult run_fields(const Scene& sc, double sample_dt, double t_max,
                          const std::function<bool(double, const Model<T>&, const T*)>& on_sample) {
  FieldRunResult r;
  DirectRun<T> run(sc);
  if (!run.apply_initial_disturbances()) {
    r.status = "failed";
    r.message = "run_fields handles disturbances at t = 0 only";
    return r;
  }
  run.start();
  const long n_samples = static_cast<long>(std::floor(t_max / sample_dt + 1e-9));
  if (!on_sample(0.0, run.model(), run.displacements())) {
    r.message = "stopped by the experiment at t = 0";
    return r;
  }
  for (long k = 1; k <= n_samples; ++k) {
    const double t = k * sample_dt;
    const bool ok = run.advance_to(t);
    r.steps = run.steps();
    r.t_stop = run.time();
    if (!ok) {
      r.status = run.outcome().status == OutcomeStatus::non_finite ? "unstable" : "failed";
      r.message = run.outcome().message;
      return r;
    }
    if (!on_sample(t, run.model(), run.displacements())) {
      r.message = "stopped by the experiment at t = " + std::to_string(t);
      return r;
    }
  }
  return r;
}

}  // namespace wavetank::exp
