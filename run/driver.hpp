// The one driver: scene + model + integrator -> observed run. It owns time:
// it walks the scene's schedule (run/schedule.hpp), gives fixed-step methods
// their steps (StepClock) and stops adaptive ones at every event, applies
// disturbances "just before a step" (paper), re-imposes moving constraints
// on the scene's constraint schedule (time.constraint_dt, identical for every
// method), restarts the method after it changed the state, records through
// observers, and detects instability: a non-finite state or energy past the
// scene's bound stops the run and is recorded as "unstable at step k, t =
// ...", never written as NaNs. For symplectic Euler and velocity Verlet the
// growth bound follows the modified energy (run/modified_energy.hpp), which a
// stable run conserves, with a second bound on the plain energy for a mode
// past the stability limit (kPlainGrowth below). Every caller (the CLI, the experiments, the
// viewer, the references' recorder, the benchmarks' set-up) runs through it.
#pragma once
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "integrators/integrator.hpp"
#include "io/result.hpp"
#include "models/aligned.hpp"
#include "run/modified_energy.hpp"
#include "run/observers.hpp"
#include "run/schedule.hpp"

namespace wavetank {

// The automatic growth bound's factors (docs/theory.md s.4), here so that
// what predicts the detector (reference/detector_lag.hpp) uses the driver's
// own numbers. The motion energy (total minus the rest state's) may not
// exceed kGrowth times its value right after the disturbances; for a method
// with a modified energy that bound is on the modified one, and the plain
// motion energy may not exceed kPlainGrowth times the modified reference.
namespace detector {
inline constexpr double kGrowth = 100.0;
inline constexpr double kPlainGrowth = 1e6;
}  // namespace detector

enum class RunStatus { completed, unstable, failed };
const char* to_string(RunStatus s);

struct RunReport {
  RunStatus status = RunStatus::completed;
  std::string message;       // "unstable at step k, t = ..." or the library's message
  double t_stop = 0;
  long steps = 0;
  double wall_step_s = 0;    // time inside the integrator only
  double wall_total_s = 0;   // including events and recording
  double energy_reference = 0;  // motion energy (total - rest) after the disturbances (growth bound base)
  bool stopped_early = false;   // an observer ended the run before t_end
  std::string recording;        // how output times relate to the method's steps
  long off_grid_records = 0;    // recording requests between steps, recorded at the next step end
  IntegratorStats stats;
};

// Integrator configuration from the scene's [time] table.
IntegratorConfig integrator_config(const Scene& scene);

template <class T>
class Driver {
 public:
  Driver(const Scene& scene, const Model<T>& model, Integrator<T>& integrator, Observer<T>* observer = nullptr);
  Driver(const Scene& scene, const Model<T>& model, Integrator<T>& integrator, const IntegratorConfig& cfg,
         Observer<T>* observer = nullptr);

  // The state y (model.state_size() values), zero before start(); a caller
  // may write an initial state (a lattice mode, a shaped pulse) first.
  T* state() { return y_.data(); }
  const T* state() const { return y_.data(); }
  AlignedVector<T>& state_vector() { return y_; }

  // Re-imposes the constraints on the initial state, binds the integrator and
  // handles the events at t = 0 (disturbances, the first records).
  void start();
  // start() if needed, then on to t_end (or until an observer stops it or the
  // run fails); the report says which.
  const RunReport& run();
  // Handles every event requested at or before time t: adaptive methods stop
  // at the last such event, fixed-step ones at the end of the step that
  // reaches (or, off their grid, passes) it. False once the run has ended
  // (t_end, failure, instability, an observer). For interactive use and for
  // experiments that sample the state at event times.
  bool advance_until(double t);
  // The caller changed the state at the current time (a kick from the
  // viewer): constraints are re-imposed and the method restarts.
  void state_changed();

  double time() const { return t_; }
  bool finished() const { return finished_; }
  const RunReport& report();  // as of now

 private:
  // t: the state's time; label: the time recorded for it (see Segment)
  bool process_event(double t, unsigned what, double requested, double label);
  bool fixed_segment(const Segment& s);
  bool adaptive_event(const Event& e);
  void fail(RunStatus st, const std::string& msg, double t);
  bool check_outcome(const Outcome& o);
  bool driven_heights_ok(const T* y, long step, double t);  // the wave-maker runs' growth bound

  Scene scene_;
  const Model<T>& model_;
  Integrator<T>& integ_;
  Observer<T>* obs_;
  IntegratorConfig cfg_;
  AlignedVector<T> y_;
  std::unique_ptr<StepClock> clock_;   // fixed-step methods
  std::unique_ptr<Schedule> sched_;    // adaptive methods
  std::vector<bool> applied_;          // impulses applied
  double t_ = 0, e_ref_ = 0, e_rest_ = 0, tol_ = 0;
  ModifiedEnergy<T> modified_;           // symplectic splits: what the growth bound follows
  double em_ref_ = 0, em_rest_ = 0;      // its reference and rest values
  double driven_amplitude_ = 0;          // the wave makers' largest amplitude (0: none)
  std::vector<double> z_start_, z_now_;  // heights at the start and now (driven runs only)
  bool auto_bound_ = true, started_ = false, finished_ = false;
  bool have_pending_ = false;
  Segment pending_seg_;
  Event pending_ev_;
  double step_s_ = 0;
  std::chrono::steady_clock::time_point t_start_;
  RunReport rep_;
};

// Runs a scene to its end: results through `sink` (ResultRecorder), the
// final state into `final_state` when given.
template <class T>
RunReport run_scene(const Scene& scene, const Model<T>& model, Integrator<T>& integrator, const IntegratorConfig& cfg,
                    ResultSink* sink, AlignedVector<T>* final_state = nullptr);

// The same with an observer of the caller's.
template <class T>
RunReport run_observed(const Scene& scene, const Model<T>& model, Integrator<T>& integrator,
                       const IntegratorConfig& cfg, Observer<T>* observer, AlignedVector<T>* final_state = nullptr);

}  // namespace wavetank
