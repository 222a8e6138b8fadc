// The driver: scene + model + integrator -> result. It walks the timeline of
// events (series samples, snapshots, disturbances, object updates, t_end),
// advances the integrator between them, applies disturbances "just before a
// step" (paper), re-imposes constraints, and detects instability: a
// non-finite state or energy past the scene's bound stops the run and is
// recorded as "unstable at step k, t = ...", never written as NaNs.
#pragma once
#include <string>

#include "integrators/integrator.hpp"
#include "models/aligned.hpp"
#include "io/result.hpp"

namespace wavetank {

enum class RunStatus { completed, unstable, failed };
const char* to_string(RunStatus s);

struct RunReport {
  RunStatus status = RunStatus::completed;
  std::string message;       // "unstable at step k, t = ..." or the library's message
  double t_stop = 0;
  long steps = 0;
  double wall_step_s = 0;    // time inside the integrator only
  double wall_total_s = 0;   // including recording
  double energy_reference = 0;  // motion energy (total - rest) after the disturbances (growth bound base)
  IntegratorStats stats;
};

template <class T>
RunReport run_scene(const Scene& scene, const Model<T>& model, Integrator<T>& integrator, const IntegratorConfig& cfg,
                    ResultSink* sink, AlignedVector<T>* final_state = nullptr);

// Integrator configuration from the scene's [time] table.
IntegratorConfig integrator_config(const Scene& scene);

}  // namespace wavetank
