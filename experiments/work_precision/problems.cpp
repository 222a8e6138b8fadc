// Scenes and references of the work-precision problems (problems.hpp).
#include "experiments/work_precision/problems.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "integrators/registry.hpp"
#include "run/driver.hpp"

namespace wavetank::wp {

namespace {

// A number in the problem descriptions, %g: 1e-05, not 1.0000000000000001e-05.
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// What every problem varies: the grid size, the run length, a series row and
// a snapshot at t_end k / n (k = 1..n).
Overrides sized(const Sizes& s) {
  std::vector<double> snaps;
  for (int k = 1; k <= s.snapshots; ++k) snaps.push_back(k * s.t_end / s.snapshots);
  return {{"grid.nx", static_cast<long long>(s.n)},
          {"grid.ny", static_cast<long long>(s.n)},
          {"time.t_end", s.t_end},
          {"record.series_dt", s.t_end / s.snapshots},
          {"record.snapshots", snaps}};
}

Overrides with(Overrides a, const Overrides& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

Scene lattice_scene(const exp::Args& a, const Sizes& s, double amplitude) {
  const double c = 0.5 * s.n;
  return exp::own_scene(a, "lattice.toml",
                        with(sized(s), {{"disturbance.0.center", std::vector<double>{c, c}},
                                        {"disturbance.0.amplitude", amplitude}}));
}

Scene paper_scene(const exp::Args& a, const Sizes& s) {
  const double c = 0.5 * (s.n - 1);
  return exp::own_scene(a, "paper.toml", with(sized(s), {{"disturbance.0.center", std::vector<double>{c, c}}}));
}

Scene obstacle_scene(const exp::Args& a, const Sizes& s) {
  // island west of centre; sphere (radius 2, dipping 0.5 below the rest
  // plane) crossing south to north east of centre; a kick north-west. The
  // layout is that of a 12 x 12 tank around the centre at every grid size,
  // so a larger grid is the same problem in a wider tank (scaled with the
  // grid, the sphere would cross 256 nodes in t_end: another problem).
  const double c = 0.5 * s.n, L = 12;
  auto at = [&](double fx, double fy) { return std::vector<double>{c + (fx - 0.5) * L, c + (fy - 0.5) * L}; };
  const auto p0 = at(0.65, 0.2), p1 = at(0.65, 0.8);
  const std::vector<std::vector<double>> path = {{0.0, p0[0], p0[1], 1.5}, {s.t_end, p1[0], p1[1], 1.5}};
  return exp::own_scene(a, "obstacles.toml",
                        with(sized(s), {{"constraint.0.center", at(0.3, 0.5)},
                                        {"object.0.path", path},
                                        {"disturbance.0.center", at(0.3, 0.75)}}));
}

std::vector<std::vector<double>> run_heights(const Scene& sc0, const std::string& integ, double dt, double rtol,
                                             double atol, std::string* why) {
  Scene sc = sc0;
  sc.time.integrator = integ;
  auto model = make_model<double>(sc);
  auto in = make_integrator<double>(integ);
  IntegratorConfig cfg;
  cfg.dt = dt;
  cfg.rtol = rtol;
  cfg.atol = atol;
  cfg.max_steps = 2'000'000;
  SnapshotHeights<double> snaps;
  const auto rep = run_observed<double>(sc, *model, *in, cfg, &snaps);
  if (rep.status != RunStatus::completed || snaps.heights.size() != sc.record.snapshots.size()) {
    if (why) *why = rep.message;
    return {};
  }
  return snaps.heights;
}

double rel_l2(const std::vector<double>& a, const std::vector<double>& ref) {
  double num2 = 0, den2 = 0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    num2 += (a[k] - ref[k]) * (a[k] - ref[k]);
    den2 += ref[k] * ref[k];
  }
  return std::sqrt(num2 / den2);
}

double rel_max(const std::vector<double>& a, const std::vector<double>& ref) {
  double d = 0, r = 0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    d = std::max(d, std::abs(a[k] - ref[k]));
    r = std::max(r, std::abs(ref[k]));
  }
  return d / r;
}

Problem make_lattice_problem(const exp::Args& a, const Sizes& s, double amplitude) {
  Problem p;
  p.name = "lattice";
  p.scene = lattice_scene(a, s, amplitude);
  p.description = std::to_string(s.n) + "x" + std::to_string(s.n) +
                  " periodic, s = 0.8, m 4, c 7, gamma 0.05, diagonals, exact 1/l, velocity kick A = " + num(amplitude) +
                  " radius 2, t_end " + num(s.t_end);
  p.reference = "LinearReference kind lattice (exact linearised lattice, closed form per mode)";
  p.exact = std::make_shared<LinearReference>(p.scene, ReferenceKind::lattice);
  const std::size_t n = p.scene.params.nodes();
  std::vector<double> z(n), vz(n);
  for (double t : p.scene.record.snapshots) {
    p.exact->state_at(t, z.data(), vz.data());
    p.ref_z.push_back(z);
  }
  p.y_scale = amplitude;
  return p;
}

Problem make_tight_problem(const std::string& name, const std::string& description, const Scene& sc) {
  Problem p;
  p.name = name;
  p.scene = sc;
  p.description = description;
  p.y_scale = 1.0;  // kick amplitude 1
  const double tol = 1e-12;
  p.reference = "gsl_rk8pd rtol 1e-12 atol 1e-12 (cross-check arkode_erk_fehlberg, same tolerances)";
  std::string why;
  p.ref_z = run_heights(sc, "gsl_rk8pd", 0.4, tol, tol * p.y_scale, &why);
  if (p.ref_z.empty()) throw std::runtime_error(name + ": reference run gsl_rk8pd failed: " + why);
  const auto check = run_heights(sc, "arkode_erk_fehlberg", 0.4, tol, tol * p.y_scale, &why);
  if (check.empty()) throw std::runtime_error(name + ": cross-check arkode_erk_fehlberg failed: " + why);
  p.floor_rel_l2 = rel_l2(check.back(), p.ref_z.back());
  for (std::size_t k = 0; k < check.size(); ++k)
    p.floor_time_max = std::max(p.floor_time_max, rel_l2(check[k], p.ref_z[k]));
  p.floor_how = "rel L2 difference gsl_rk8pd vs arkode_erk_fehlberg, both rtol 1e-12";
  return p;
}

double nonlinear_rel_error(const exp::Args& a, const Sizes& s, double amplitude, double dt) {
  Scene sc = lattice_scene(a, s, amplitude);
  sc.time.dt = dt;  // the scheme reference takes the driver's steps of scene dt
  std::string why;
  const auto z = run_heights(sc, "symplectic_euler", dt, 0, 0, &why);
  if (z.empty()) return NAN;
  LinearReference ref(sc, ReferenceKind::scheme);
  const std::size_t n = sc.params.nodes();
  std::vector<double> zr(n), vz(n);
  ref.state_at(sc.time.t_end, zr.data(), vz.data());
  return rel_l2(z.back(), zr);
}

}  // namespace wavetank::wp
