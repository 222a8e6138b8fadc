// Runs a scene with a registry integrator through the one driver and hands
// the state to a callback every `sample_dt` up to t_max (the run's series
// events, in a private copy of the scene that records nothing else), so an
// experiment can measure fields (fronts, norms) on the fly and stop early
// (e.g. before a front reaches the walls). An instability is a status, never
// an abort.
#pragma once
#include <cmath>
#include <functional>
#include <string>

#include "integrators/registry.hpp"
#include "run/driver.hpp"

namespace wavetank::exp {

struct FieldRunResult {
  std::string status = "completed";  // completed (to t_max, or stopped by the callback) | unstable | failed
  std::string message;
  double t_stop = 0;
  long steps = 0;
};

// on_sample(t, model, x) -> keep going? (x = the state, displacements first, SoA by component)
template <class T>
FieldRunResult run_fields(const Scene& sc0, double sample_dt, double t_max,
                          const std::function<bool(double, const Model<T>&, const T*)>& on_sample) {
  Scene sc = sc0;
  const double last_sample = std::floor(t_max / sample_dt + 1e-9) * sample_dt;
  sc.time.t_end = last_sample > 0 ? last_sample : t_max;  // the run ends at the last sample
  sc.record.series_dt = sample_dt;
  sc.record.snapshots.clear();
  sc.record.probes.clear();
  auto model = make_model<T>(sc);
  auto integ = make_integrator<T>(sc.time.integrator);
  FieldRunResult r;
  CallbackObserver<T> obs([&](const Sample<T>& s) {
    if (!(s.what & kSeries)) return true;
    if (on_sample(s.t, s.model, s.y)) return true;
    r.message = "stopped by the experiment at t = " + std::to_string(s.t);
    return false;
  });
  Driver<T> d(sc, *model, *integ, &obs);
  const RunReport& rep = d.run();
  r.t_stop = rep.t_stop;
  r.steps = rep.steps;
  if (rep.status != RunStatus::completed) {
    r.status = rep.status == RunStatus::unstable ? "unstable" : "failed";
    r.message = rep.message;
  }
  return r;
}

}  // namespace wavetank::exp
