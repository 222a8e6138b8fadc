// One stability trial of the experiment: a scene run for a number of steps
// at one dt, classified by what stopped it (experiments/stability/bracket.hpp),
// and the evaluations per step counted through the model.
#pragma once
#include <string>

#include "experiments/stability/bracket.hpp"
#include "io/scene_io.hpp"
#include "models/aligned.hpp"
#include "run/driver.hpp"

namespace wavetank::stability {

// The scene as one trial: `steps` steps of `integ` at dt, energy checked ten
// times (the driver checks for non-finite states at every check as well).
Scene trial_scene(Scene sc, const std::string& integ, double dt, long steps);

// Classifies a finished run: completed = stable; a solver's failure is not
// instability; the detector's growth bound against a non-finite state.
Trial classify(const RunReport& r);

// A trial of the scene's double-precision model; a scene or integrator that
// refuses the setting, or a library that throws, is a trial that failed.
Trial run_trial(const Scene& sc, const std::string& integ, double dt, long steps, AlignedVector<double>* y = nullptr);

struct Evaluations {
  double forces = 0;      // spring-force (RHS) evaluations per step, counted in the model
  double jac_vecs = 0;    // Jacobian-vector products per step, counted in the model
  double jacobians = 0;   // assembled Jacobians per step, counted in the model
  double reported = 0;    // the integrator's own rhs_evals per step (for comparison)
  bool completed = false;
  // how to read the counts: "counted"; "not through the model" when the
  // method evaluates its forces on its own (position-based and local-global
  // solvers: 0); else why the counting run did not complete (the counts are
  // then NaN: a kernel that refuses the wrapped model, the fused one)
  std::string note;
};

// `steps` steps at dt through the counting model.
Evaluations count_evaluations(const Scene& sc, const std::string& integ, double dt, long steps);

}  // namespace wavetank::stability
