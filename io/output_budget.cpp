#include "io/output_budget.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "integrators/registry.hpp"

namespace wavetank {

namespace {
constexpr double kBytesPerCell = 25;  // "%.17g" of a double and a comma, at most
// t, step, energies (3), momenta (6), max/min height, and the modified energy
// (only symplectic Euler and velocity Verlet write it: counted for every
// method, so the estimate stays an upper bound)
constexpr double kColumns = 14;
// A count as a whole number while it is one, else in exponent form.
std::string count_text(double n) {
  char buf[40];
  std::snprintf(buf, sizeof buf, n < 1e15 ? "%.0f" : "%.4g", n);
  return buf;
}
}  // namespace

OutputEstimate estimate_output(const Scene& sc) {
  OutputEstimate e;
  const double sdt = sc.record.series_dt > 0 ? sc.record.series_dt : sc.time.dt;
  // k = 0..floor(t_end / sdt) on the grid, and the end row (infinite when the
  // quotient overflows: refused, never cast)
  e.series_rows = std::floor(sc.time.t_end / sdt) + 2;
  const double cols = kColumns + static_cast<double>(sc.record.probes.size());
  e.series_bytes = e.series_rows * cols * kBytesPerCell;
  e.frames = static_cast<double>(sc.record.snapshots.size());
  const double values =
      1 + (sc.record.positions ? 3 : 0) + (sc.record.normals ? 3 : 0) + (sc.record.velocity ? 3 : 0);
  e.frame_bytes = static_cast<double>(sc.params.nx) * sc.params.ny * values * 8;
  e.snapshot_bytes = e.frames * (e.frame_bytes + 3 * kBytesPerCell);
  return e;
}

void check_output_size(const Scene& sc, double max_bytes) {
  const OutputEstimate e = estimate_output(sc);
  if (!(e.total_bytes() > max_bytes)) return;
  char buf[512];
  const bool series = e.series_bytes >= e.snapshot_bytes;
  if (series)
    std::snprintf(buf, sizeof buf,
                  "the run would write about %s of series.csv (%s rows: t_end = %.6g every %s %.6g), more than "
                  "--max-output %s; record fewer rows (a larger record.series_dt) or raise --max-output",
                  size_text(e.total_bytes()).c_str(), count_text(e.series_rows).c_str(), sc.time.t_end,
                  sc.record.series_dt > 0 ? "record.series_dt =" : "time.dt =",
                  sc.record.series_dt > 0 ? sc.record.series_dt : sc.time.dt, size_text(max_bytes).c_str());
  else
    std::snprintf(buf, sizeof buf,
                  "the run would write about %s of snapshots (%s frames of %s), more than --max-output %s; "
                  "record fewer snapshots (or no record.positions / record.normals / record.velocity) or raise "
                  "--max-output",
                  size_text(e.total_bytes()).c_str(), count_text(e.frames).c_str(), size_text(e.frame_bytes).c_str(),
                  size_text(max_bytes).c_str());
  throw SceneError(series ? "record.series_dt" : "record.snapshots", buf);
}

void check_timeline(const Scene& sc) {
  constexpr double kExact = 9007199254740992.0;  // 2^53
  auto grid = [&](double step, const char* key) {
    const double n = sc.time.t_end / step;
    if (!(n <= kExact)) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "t_end / %s = %.6g / %.6g = %.4g grid points, more than 2^53 (the step times "
                    "would no longer be exact)", key, sc.time.t_end, step, n);
      throw SceneError(key, buf);
    }
  };
  grid(sc.time.dt, "time.dt");
  if (sc.record.series_dt > 0) grid(sc.record.series_dt, "record.series_dt");
  if (!sc.objects.empty()) grid(sc.time.constraint_dt, "time.constraint_dt");
  const IntegratorInfo* info = find_integrator(sc.time.integrator);
  const double steps = std::floor(sc.time.t_end / sc.time.dt);
  if (info && !info->adaptive && steps > static_cast<double>(sc.time.max_steps)) {
    char buf[320];
    std::snprintf(buf, sizeof buf, "%.0f, but the fixed-step run needs %.4g steps (time.t_end / time.dt = %.6g / "
                  "%.6g) and would stop at the step limit: raise time.max_steps or shorten the run",
                  static_cast<double>(sc.time.max_steps), steps, sc.time.t_end, sc.time.dt);
    throw SceneError("time.max_steps", buf);
  }
}

bool parse_size(const std::string& text, double& bytes) {
  if (text.empty() || text.size() > 40) return false;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(v) || v < 0) return false;
  std::string unit(end);
  while (!unit.empty() && unit.front() == ' ') unit.erase(0, 1);
  struct U {
    const char* name;
    double factor;
  };
  static const U units[] = {{"", 1},           {"B", 1},           {"K", 1024.0},        {"KiB", 1024.0},
                            {"KB", 1e3},       {"M", 1048576.0},   {"MiB", 1048576.0},   {"MB", 1e6},
                            {"G", 1073741824.0}, {"GiB", 1073741824.0}, {"GB", 1e9},     {"T", 1099511627776.0},
                            {"TiB", 1099511627776.0}, {"TB", 1e12}};
  for (const auto& u : units)
    if (unit == u.name) {
      bytes = v * u.factor;
      return std::isfinite(bytes);
    }
  return false;
}

std::string size_text(double b) {
  if (!std::isfinite(b)) return "an unbounded amount";
  static const char* names[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int k = 0;
  while (b >= 1024 && k < 6) b /= 1024, ++k;
  char buf[64];
  if (b >= 1e6) std::snprintf(buf, sizeof buf, "%.3g %s", b, names[k]);
  else std::snprintf(buf, sizeof buf, k == 0 ? "%.0f %s" : "%.3g %s", b, names[k]);
  return buf;
}

}  // namespace wavetank
