// Cost at equal accuracy on a work-precision curve (accuracy.hpp).
#include "experiments/work_precision/accuracy.hpp"

#include <cmath>
#include <sstream>

namespace wavetank::wp {

LevelCost cost_at_level(const std::vector<CurvePoint>& curve, double level) {
  LevelCost c;
  c.wall = c.rhs = NAN;
  if (curve.empty() || !(level > 0)) return c;
  if (curve.front().err <= level) {
    c.status = "upper_bound";
    c.wall = curve.front().wall, c.rhs = curve.front().rhs;
    c.between = curve.front().setting;
    return c;
  }
  // first crossing in ladder order: the cheapest point of the curve at the level
  for (std::size_t k = 0; k + 1 < curve.size(); ++k) {
    const CurvePoint &a = curve[k], &b = curve[k + 1];
    if (!(a.err > level && b.err <= level)) continue;
    // fraction along the segment in log error; log cost follows linearly
    const double f = (std::log(level) - std::log(a.err)) / (std::log(b.err) - std::log(a.err));
    auto lerp = [f](double x, double y) { return std::exp(std::log(x) + f * (std::log(y) - std::log(x))); };
    c.status = "interpolated";
    c.wall = lerp(a.wall, b.wall);
    c.rhs = lerp(a.rhs, b.rhs);
    c.between = a.setting + " .. " + b.setting;
    return c;
  }
  return c;
}

std::string check_cost_at_level() {
  // err = 3 cost^-2 (wall) and rhs = 40 wall: on the curve's own points and
  // between them the interpolated cost is the power law's inverse,
  // cost = (3 / err)^(1/2), to roundoff of exp/log (1e-12 relative).
  std::vector<CurvePoint> curve;
  for (double w : {1.0, 10.0, 100.0, 1000.0}) curve.push_back({3 / (w * w), w, 40 * w, "w " + std::to_string(w)});
  std::ostringstream why;
  for (double level : {1e-1, 1e-2, 3e-4, 1e-5, 4e-6}) {
    const LevelCost c = cost_at_level(curve, level);
    const double w = std::sqrt(3 / level);
    if (c.status != "interpolated" || std::abs(c.wall / w - 1) > 1e-12 || std::abs(c.rhs / (40 * w) - 1) > 1e-12)
      why << "level " << level << ": " << c.status << " wall " << c.wall << " (exact " << w << "); ";
  }
  // below the tightest run (3e-6): not reached, NaN, never extrapolated
  const LevelCost lo = cost_at_level(curve, 1e-6);
  if (lo.status != "not_reached" || !std::isnan(lo.wall) || !std::isnan(lo.rhs)) why << "1e-6 not NaN; ";
  // at or above the loosest run's error: its own cost as an upper bound
  const LevelCost hi = cost_at_level(curve, 10);
  if (hi.status != "upper_bound" || hi.wall != 1 || hi.rhs != 40) why << "10: not the loosest run's cost; ";
  // a curve that rises again (error floor) is read at its first crossing
  std::vector<CurvePoint> bent = curve;
  bent.push_back({1e-2, 1e4, 4e5, "w 1e4"});
  const LevelCost b = cost_at_level(bent, 1e-2);
  if (b.status != "interpolated" || std::abs(b.wall / std::sqrt(300.0) - 1) > 1e-12) why << "first crossing; ";
  if (!std::isnan(cost_at_level({}, 1e-2).wall)) why << "empty curve not NaN; ";
  return why.str();
}

}  // namespace wavetank::wp
