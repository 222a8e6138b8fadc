// The driver's timeline, replicated for references (integrators/run.cpp):
// series samples every record.series_dt (0 = every dt), snapshots,
// disturbance times and t_end, merged when closer than 1e-9 max(1, t_end);
// and the fixed-step schedule FixedStepIntegrator takes between two stops
// (steps of dt, the last one shortened to land on the stop, eps = 1e-9 dt).
// Replicating both lets the scheme-exact reference take the very same steps.
#pragma once
#include <vector>

#include "models/scene.hpp"

namespace wavetank {

struct TimelineEvent {
  double t;
  bool series, snapshot, impulse, end;
};
std::vector<TimelineEvent> driver_timeline(const Scene& scene);

// Step sizes from t0 to t1 as FixedStepIntegrator::advance_to takes them.
std::vector<double> fixed_step_schedule(double t0, double t1, double dt);

// Whether two scene times are the same event for the driver.
bool same_time(const Scene& scene, double a, double b);

}  // namespace wavetank
