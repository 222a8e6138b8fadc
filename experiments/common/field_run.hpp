// Runs a scene whose disturbances all act at t = 0 with a registry integrator
// and hands the displacement state to a callback every `sample_dt`, so an
// experiment can measure fields (fronts, norms) on the fly and stop early
// (e.g. before a front reaches the walls). Same order of operations as the
// driver run_scene(): impulses "just before the first step", then project().
// An instability is a status, never an abort.
#pragma once
#include <cmath>
#include <functional>
#include <string>

#include "integrators/registry.hpp"
#include "models/aligned.hpp"
#include "models/model.hpp"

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
  auto model = make_model<T>(sc);
  auto integ = make_integrator<T>(sc.time.integrator);
  IntegratorConfig cfg;
  cfg.dt = sc.time.dt;
  cfg.max_steps = sc.time.max_steps;
  const std::size_t nd = model->ndof();
  AlignedVector<T> y(2 * nd, T(0));
  model->project(0.0, y.data(), y.data() + nd);
  for (std::size_t q = 0; q < model->forcing().impulses.size(); ++q) {
    if (model->forcing().impulses[q].spec.t != 0.0) {
      r.status = "failed";
      r.message = "run_fields handles disturbances at t = 0 only";
      return r;
    }
    model->apply_impulse(q, y.data(), y.data() + nd);
  }
  model->project(0.0, y.data(), y.data() + nd);
  integ->init(*model, y.data(), 0.0, cfg);
  const long n_samples = static_cast<long>(std::floor(t_max / sample_dt + 1e-9));
  if (!on_sample(0.0, *model, y.data())) {
    r.message = "stopped by the experiment at t = 0";
    return r;
  }
  for (long k = 1; k <= n_samples; ++k) {
    const double t = k * sample_dt;
    const Outcome o = integ->advance_to(t);
    r.steps = integ->stats().steps;
    r.t_stop = integ->time();
    if (!o.ok()) {
      r.status = o.status == OutcomeStatus::non_finite ? "unstable" : "failed";
      r.message = o.message;
      return r;
    }
    if (!on_sample(t, *model, y.data())) {
      r.message = "stopped by the experiment at t = " + std::to_string(t);
      return r;
    }
  }
  return r;
}

}  // namespace wavetank::exp
