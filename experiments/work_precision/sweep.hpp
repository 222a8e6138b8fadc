// One work-precision case: a registry integrator at one dt (fixed-step) or one
// tolerance (adaptive) on one problem, timed with repetitions, its heights
// compared with the problem's reference:
//   err_final_rel_l2 = ||z(T) - z_ref(T)||_2 / ||z_ref(T)||_2
//   err_final_max    = max|z(T) - z_ref(T)| / max|z_ref(T)|
//   err_time_max     = max over snapshots t_k of ||z - z_ref||_2 / ||z_ref||_2
//   phase_lag_t      = (lattice only) tau minimising ||z(T) - z_ref(T - tau)||,
//                      the simulation's time lag; residual_after_shift is the
//                      rel L2 left after that shift (amplitude/shape error).
// The method's options are the problem scene's [integrator] keys.
// wall_s: the driver's time inside advance_to (stepping, Jacobians, solves);
// model construction, init and recording are excluded.
#pragma once
#include <string>
#include <vector>

#include "experiments/work_precision/problems.hpp"
#include "integrators/integrator.hpp"

namespace wavetank::wp {

struct CaseResult {
  std::string status = "ok";  // ok | unstable | failed | skipped
  std::string message;
  long steps = 0, rhs = 0, jac = 0, jv = 0, rejected = 0;
  int reps = 0;
  double wall_min = 0, wall_med = 0, wall_max = 0;
  double err_final_l2 = 0, err_final_max = 0, err_time_max = 0;
  double phase_lag_t = 0, residual_after_shift = 0;
};

struct CaseConfig {
  double dt = 0.4, rtol = 0, atol = 0;
  long max_steps = 20000;
  int max_reps = 3;
  double reps_below_s = 0.25;  // repeat only runs faster than this (slow ones: one run)
};

CaseResult run_case(const Problem& p, const std::string& integrator, const CaseConfig& c);

}  // namespace wavetank::wp
