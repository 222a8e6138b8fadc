// Island shadow and moving-object wake runs (island_wake.hpp).
// The pulse is made right-moving in the long-wave limit: u = A g(x - x0),
// v = -c0 du/dx with c0 = h sqrt(3 c (1-s) / m) (docs/theory.md s.2), so only a
// small dispersive remnant runs west.
#include "experiments/reflection/island_wake.hpp"

#include <cmath>

#include "experiments/common/direct_run.hpp"
#include "experiments/common/fit.hpp"
#include "reference/dispersion.hpp"

namespace wavetank::reflect {

IslandRun run_island(const exp::Args& a, const IslandSetup& s, bool with_island) {
  IslandRun out;
  Overrides ov = {{"grid.nx", static_cast<long long>(s.nx)},
                  {"grid.ny", static_cast<long long>(s.ny)},
                  {"model.s", s.s},
                  {"time.dt", s.dt},
                  {"time.t_end", s.t_end}};
  if (with_island) {
    ov.push_back({"constraint.0.center", std::vector<double>{s.island_x, 0.5 * s.ny}});
    ov.push_back({"constraint.0.radius", s.island_r});
  }
  const long steps = static_cast<long>(std::ceil(s.t_end / s.dt - 1e-9));
  std::vector<double> times;
  for (long st = 1; st <= steps; ++st) times.push_back(std::min(s.t_end, st * s.dt));
  exp::DirectRun run(exp::own_scene(a, with_island ? "island.toml" : "island_open.toml", ov), times);
  const double c0 = membrane_speed(run.params());
  for (int j = 0; j < s.ny; ++j)
    for (int i = 0; i < s.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * s.nx + i;
      const double dx = i - s.x0, g = s.amplitude * std::exp(-dx * dx / (2 * s.radius * s.radius));
      run.uz(k) = g;
      run.vz(k) = c0 * dx / (s.radius * s.radius) * g;  // -c0 d/dx of the bump
    }
  run.start();
  std::vector<double> z;
  run.heights(z);
  out.max_height = z;
  const long snap_every = std::max(1L, steps / 4);
  for (long st = 1; st <= steps; ++st) {
    if (!run.advance_to(std::min(s.t_end, st * s.dt))) {
      out.status = "unstable";
      out.message = run.error();
      return out;
    }
    run.heights(z);
    for (std::size_t k = 0; k < z.size(); ++k) out.max_height[k] = std::max(out.max_height[k], z[k]);
    if (st % snap_every == 0) {
      out.snapshots.insert(out.snapshots.end(), z.begin(), z.end());
      out.snapshot_t.push_back(run.time());
    }
  }
  return out;
}

WakeRun run_wake(const exp::Args& a, const WakeSetup& s, const std::vector<double>& times) {
  WakeRun out;
  const double zc = s.sphere_r - s.dip, yc = 0.5 * s.ny;
  const double x_end = s.x_start + s.speed * s.t_end;
  const std::vector<std::vector<double>> path = {{0.0, s.x_start, yc, zc}, {s.t_end, x_end, yc, zc}};
  exp::DirectRun run(exp::own_scene(a, "wake.toml",
                                    {{"grid.nx", static_cast<long long>(s.nx)},
                                     {"grid.ny", static_cast<long long>(s.ny)},
                                     {"model.s", s.s},
                                     {"time.dt", s.dt},
                                     {"time.t_end", s.t_end},
                                     {"object.0.radius", s.sphere_r},
                                     {"object.0.path", path}}),
                     times);
  run.start();
  std::vector<double> z;
  for (double t : times) {
    if (!run.advance_to(t)) {
      out.status = "unstable";
      out.message = run.error();
      return out;
    }
    run.heights(z);
    out.snapshots.insert(out.snapshots.end(), z.begin(), z.end());
    out.snapshot_t.push_back(t);
    out.object_x.push_back(s.x_start + s.speed * t);
  }
  return out;
}

double wake_half_angle_deg(const std::vector<double>& z, int nx, int ny, double x_obj, double threshold,
                           double behind_min, double behind_max) {
  double zmax = 0;
  for (double v : z) zmax = std::max(zmax, std::abs(v));
  if (!(zmax > 0)) return NAN;
  const double yc = 0.5 * ny;
  std::vector<double> behind, half_width;
  for (int i = 0; i < nx; ++i) {
    const double b = x_obj - i;
    if (b < behind_min || b > behind_max) continue;
    double ymax = -1;
    for (int j = 0; j < ny; ++j)
      if (std::abs(z[static_cast<std::size_t>(j) * nx + i]) > threshold * zmax) ymax = std::max(ymax, std::abs(j - yc));
    if (ymax < 0) continue;
    behind.push_back(b);
    half_width.push_back(ymax);
  }
  const exp::LineFit f = exp::fit_line(behind, half_width);
  if (!f.ok()) return NAN;
  return std::atan(f.slope) * 180.0 / 3.14159265358979323846;
}

}  // namespace wavetank::reflect
