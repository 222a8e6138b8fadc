#include "reference/timeline.hpp"

#include <algorithm>
#include <cmath>

namespace wavetank {

bool same_time(const Scene& sc, double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, sc.time.t_end); }

std::vector<TimelineEvent> driver_timeline(const Scene& sc) {
  std::vector<TimelineEvent> ev;
  const double T = sc.time.t_end, dt = sc.time.dt;
  const double sdt = sc.record.series_dt > 0 ? sc.record.series_dt : dt;
  const long ns = static_cast<long>(std::floor(T / sdt + 1e-9));
  for (long k = 0; k <= ns; ++k) ev.push_back({k * sdt, true, false, false, false});
  for (double t : sc.record.snapshots) ev.push_back({t, false, true, false, false});
  for (const auto& d : sc.disturbances)
    if (d.kind != DisturbanceKind::force) ev.push_back({d.t, false, false, true, false});
  ev.push_back({T, false, false, false, true});
  std::stable_sort(ev.begin(), ev.end(), [](const TimelineEvent& a, const TimelineEvent& b) { return a.t < b.t; });
  std::vector<TimelineEvent> merged;
  const double tol = 1e-9 * std::max(1.0, T);
  for (const auto& e : ev) {
    if (e.t > T + tol) continue;
    if (!merged.empty() && std::abs(merged.back().t - e.t) <= tol) {
      auto& m = merged.back();
      m.series |= e.series;
      m.snapshot |= e.snapshot;
      m.impulse |= e.impulse;
      m.end |= e.end;
    } else {
      merged.push_back(e);
    }
  }
  return merged;
}

std::vector<double> fixed_step_schedule(double t0, double t1, double dt) {
  std::vector<double> hs;
  const double eps = 1e-9 * dt;
  double t = t0;
  while (t1 - t > eps) {
    double h = dt;
    if (t + h > t1 - eps) h = t1 - t;
    hs.push_back(h);
    t += h;
  }
  return hs;
}

}  // namespace wavetank
