// The stability experiment's parts, one file each; main.cpp runs them in
// order. Each writes its CSVs into the output and adds its checks.
#pragma once
#include <nlohmann/json.hpp>

#include "experiments/common/experiment.hpp"

namespace wavetank::stability {

inline const char* kName = "stability";

// Symplectic Euler's dt_max against the analytic bound over c, m and gamma
// (16 x 16), and the bound of the paper's 50 x 50 grid with its measured
// dt_max: dt_max_sweep.csv, bound_grids.csv.
void bound_against_measurement(const exp::Args& a, exp::Output& out, exp::Checks& check, nlohmann::json& meta);
// How far past the bound a damped trial still looks stable: the measured
// bracket against the detector's predicted trip (reference/detector_lag.hpp)
// per damped gamma and start: detector_lag.csv.
void detector_lag(const exp::Args& a, exp::Output& out, exp::Checks& check, nlohmann::json& meta);
// Why a long undamped run just below the bound can blow up: the top mode's
// stiffness about the moving state per noise amplitude: near_limit_cause.csv.
void near_limit_cause(const exp::Args& a, exp::Output& out, exp::Checks& check, nlohmann::json& meta);
// Every fixed-step integrator's dt_max at Table 1: bracket, precision, what
// stopped it, horizon dependence, evaluations per step: dt_max_integrators.csv.
void integrators_dt_max(const exp::Args& a, exp::Output& out, exp::Checks& check, nlohmann::json& meta);
// Stability maps over (dt, c) of the newer methods: stability_map.csv.
void stability_maps(const exp::Args& a, exp::Output& out, exp::Checks& check, nlohmann::json& meta);

}  // namespace wavetank::stability
