// Cost at equal accuracy: where a method's work-precision curve reaches an
// error level. The curve is the method's completed runs in ladder order
// (loosest dt or rtol first); between the two runs whose errors bracket the
// level, log cost is interpolated linearly in log error, so a power law
// err = C cost^-p is reproduced exactly. Never extrapolated: a level the
// curve never reaches is "not_reached" (NaN cost); a level its loosest run
// already meets is "upper_bound" (that run's cost: the method may be cheaper
// there still, but the ladder does not show by how much).
#pragma once
#include <string>
#include <vector>

namespace wavetank::wp {

struct CurvePoint {
  double err = 0;   // error measure of the run (here: rel L2 of heights at t_end)
  double wall = 0;  // wall time of the run [s], fastest of its repetitions
  double rhs = 0;   // RHS evaluations
  std::string setting;  // "dt 0.1" / "rtol 1e-06", for the table
};

struct LevelCost {
  std::string status = "not_reached";  // interpolated | upper_bound | not_reached
  double wall = 0, rhs = 0;            // NaN when not reached
  std::string between;                 // the bracketing runs' settings
};

LevelCost cost_at_level(const std::vector<CurvePoint>& curve, double level);

// The interpolation on synthetic power-law curves: exact inside, NaN beyond
// the last run, upper_bound before the first. Returns "" or what failed.
std::string check_cost_at_level();

}  // namespace wavetank::wp
