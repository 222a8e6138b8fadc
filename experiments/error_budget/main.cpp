// error_budget: the error of the pre-tensioned spring-mass scene against
// linear water, in metres, split by its source (docs/theory.md s.15). The
// lattice is mapped to water by the least-squares fit of the dispersion
// experiment (experiments/dispersion/water_fit.hpp: metres per grid step L
// and, through the model's own c (1-s)/m, seconds per time unit T), on the
// band of wavelengths 4 d .. 40 d of the scene's depth d. The height error at
// t_end telescopes through the references of reference/linear_reference.hpp:
//   sim - water = (sim - scheme)         nonlinearity
//               + (scheme - lattice)     time stepping (scheme: symplectic
//                                        Euler's exact linear solution at dt)
//               + (lattice - membrane)   lattice (the exact lattice against
//                                        the continuum wave equation)
//               + (membrane - water)     model (the continuum against water),
// the nonlinearity estimated without a linear reference, from the amplitude
// alone: the vertical field is odd in the amplitude A (the flat lattice is
// symmetric under z -> -z), z(A) = A z1 + A^3 z3 + O(A^5), so
// (4/3) (z(A) - 2 z(A/2)) = A^3 z3 + O(A^5). Each part is measured under
// refinement of its own variable (dt; h on the same domain, with the mass and
// damping per node x 1/4 so that c0 and gamma/m stay; A) and its convergence
// order fitted as the slope of log error against log variable (experiments/
// common/fit.hpp). The nonlinearity part, an amplitude effect, is also
// measured against dt (at the scene's h) and h (at dt / 4, where every grid
// here is as far inside its stability limit as the scene itself): its slopes
// there say whether it depends on the discretisation at all. Norms: RMS over the grid's nodes (an L2 norm of the same
// domain on every grid) and max, both in metres.
#include <cmath>
#include <string>
#include <vector>

#include "experiments/common/experiment.hpp"
#include "experiments/common/field_run.hpp"
#include "experiments/common/fit.hpp"
#include "experiments/dispersion/water_fit.hpp"
#include "integrators/registry.hpp"
#include "io/scene_io.hpp"
#include "models/registry.hpp"
#include "reference/linear_reference.hpp"

using namespace wavetank;

namespace {

const char* kName = "error_budget";
using exp::fmt;
using Field = std::vector<double>;

struct Norms {
  double l2 = 0, max = 0;  // metres
};

// RMS over nodes and max of (a - b) x scale (metres per length unit)
Norms diff(const Field& a, const Field& b, double scale) {
  Norms n;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double d = std::abs(a[k] - b[k]) * scale;
    n.l2 += d * d;
    n.max = std::max(n.max, d);
  }
  n.l2 = std::sqrt(n.l2 / static_cast<double>(a.size()));
  return n;
}

// The mapping of the scene's lattice to its water, and the grid refinements.
struct Setup {
  Scene base;            // the scene file (the coarsest grid)
  exp::WaterFit fit;     // L = metres per h of the coarsest grid, kappa per s^2
  double scale = 0;      // metres per length unit
  double T = 0;          // seconds per time unit
  double band_lo = 0, band_hi = 0;
};

// The scene on grid refinement r (h / 2^r on the same domain), step dt, amplitude A.
Scene refined(const exp::Args& a, const Setup& s, int r, double dt, double amp, double gamma_scale = 1.0) {
  const auto& p = s.base.params;
  const int f = 1 << r;
  const double h = p.h / f, m = p.m / (f * f);
  const int nx = p.nx * f, ny = p.ny * f;
  return exp::own_scene(a, "budget.toml",
                        {{"grid.nx", static_cast<long long>(nx)},
                         {"grid.ny", static_cast<long long>(ny)},
                         {"grid.h", h},
                         {"model.m", m},
                         {"model.gamma", gamma_scale * p.gamma / (f * f)},
                         {"time.dt", dt},
                         {"time.t_end", s.base.time.t_end},
                         {"disturbance.0.center", std::vector<double>{0.5 * nx * h, 0.5 * ny * h}},
                         {"disturbance.0.amplitude", amp}});
}

WaterMapping mapping(const Setup& s, const Scene& sc) {
  WaterMapping wm = water_mapping(sc);  // water.g, water.sigma_over_rho, bathymetry.depth
  wm.metres_per_h = s.scale * sc.params.h;
  wm.seconds_per_unit = s.T;
  return wm;
}

Field reference_at(const Setup& s, const Scene& sc, ReferenceKind kind, double t) {
  LinearReference ref(sc, kind, mapping(s, sc));
  Field z(static_cast<std::size_t>(sc.params.nodes())), vz(z.size());
  ref.state_at(t, z.data(), vz.data());
  return z;
}

Field simulate(const Scene& sc, std::string* status) {
  Field z(static_cast<std::size_t>(sc.params.nodes()));
  const double t_end = sc.time.t_end;
  const auto r = exp::run_fields<double>(sc, t_end, t_end, [&](double t, const Model<double>& m, const double* x) {
    if (std::abs(t - t_end) <= 1e-9 * t_end) m.heights(x, z.data());
    return true;
  });
  *status = r.status;
  return z;
}

struct Series {
  std::string component, variable;
  std::vector<double> x;
  std::vector<Norms> e;
  exp::LineFit order() const {
    std::vector<double> lx, ly;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (e[i].l2 > 0) lx.push_back(std::log(x[i])), ly.push_back(std::log(e[i].l2));
    return exp::fit_line(lx, ly);
  }
};

int run(int argc, char** argv) {
  const auto a = exp::parse_args(argc, argv, kName,
                                 "the pre-tensioned scene's error against linear water, in metres, split into "
                                 "nonlinearity, time stepping, lattice and model, each with its convergence order");
  exp::Output out(a);
  exp::Checks check(kName);
  const int levels = a.quick ? 3 : 4;  // refinements of dt, h and A (at least 3: an order needs 3 points)
  Overrides quick;
  if (a.quick)
    quick = {{"grid.nx", 40LL}, {"grid.ny", 40LL}, {"time.t_end", 8.0},  // the hump's table (cutoff x radius) fits
             {"disturbance.0.center", std::vector<double>{20.0, 20.0}}};

  // ---- the mapping to water ---------------------------------------------------
  Setup s;
  s.base = exp::own_scene(a, "budget.toml", quick);
  const auto& p = s.base.params;
  if (!p.diagonals) throw SceneError("grid.diagonals", "the lattice-to-water fit is for the lattice with diagonals");
  if (!(p.s < 1)) throw SceneError("model.s", "the budget needs the pre-tensioned, linear lattice: s < 1");
  const double d = s.base.bathymetry.depth;
  const WaterConstants wc = water_constants(s.base);
  s.band_lo = 4 * d, s.band_hi = 40 * d;
  exp::progress(kName, "fitting the lattice to water " + fmt(d) + " m deep on wavelengths " + fmt(s.band_lo) +
                           " .. " + fmt(s.band_hi) + " m");
  s.fit = exp::fit_lattice_to_water({"budget", s.band_lo, s.band_hi, a.quick ? 30 : 80}, d, wc);
  check(s.fit.converged, "lattice-to-water fit converged (" + s.fit.message + ")");
  s.scale = s.fit.metres_per_h / p.h;
  s.T = std::sqrt(p.c * (1 - p.s) / (p.m * s.fit.kappa_per_s2));
  const double A = s.base.disturbances.at(0).amplitude, dt0 = s.base.time.dt, t_end = s.base.time.t_end;
  exp::progress(kName, "  " + fmt(s.fit.metres_per_h) + " m per h, " + fmt(s.T) + " s per time unit");

  // ---- the budget's grid: simulations at A, A/2, ..., and the references -----
  const Scene sc0 = refined(a, s, 0, dt0, A);
  Series nl{"nonlinearity", "amplitude_m", {}, {}}, ts{"time_stepping", "dt_s", {}, {}}, lat{"lattice", "h_m", {}, {}},
      mod{"model", "h_m", {}, {}};
  std::vector<Field> zA;
  for (int q = 0; q <= levels; ++q) {
    std::string st;
    zA.push_back(simulate(refined(a, s, 0, dt0, A / (1 << q)), &st));
    check(st == "completed", "simulation at amplitude A/" + std::to_string(1 << q) + " completed (" + st + ")");
  }
  for (int q = 0; q < levels; ++q) {  // the nonlinear part at A/2^q, scaled back to amplitude A/2^q
    Field est(zA[0].size()), zero(zA[0].size(), 0.0);
    for (std::size_t k = 0; k < est.size(); ++k) est[k] = 4.0 / 3.0 * (zA[q][k] - 2 * zA[q + 1][k]);
    nl.x.push_back(A / (1 << q) * s.scale);
    nl.e.push_back(diff(est, zero, s.scale));
  }
  // the same estimate at other dt and h: three of each (an order and its
  // standard error need three points). At h / 2^r the fastest mode is 2^r
  // times faster (m / 4^r at the same c), so dt0 / 4 keeps omega_max dt at or
  // below the scene's own on the finest of them.
  auto nl_at = [&](int r, double dt) {
    std::string s1, s2;
    const Field z1 = simulate(refined(a, s, r, dt, A), &s1), z2 = simulate(refined(a, s, r, dt, A / 2), &s2);
    check(s1 == "completed" && s2 == "completed", "simulations at h/" + std::to_string(1 << r) + ", dt " + fmt(dt) +
                                                      " completed (" + s1 + ", " + s2 + ")");
    Field est(z1.size()), zero(z1.size(), 0.0);
    for (std::size_t k = 0; k < est.size(); ++k) est[k] = 4.0 / 3.0 * (z1[k] - 2 * z2[k]);
    return diff(est, zero, s.scale);
  };
  const int nl_points = 3;
  const double dt_h = dt0 / (1 << (nl_points - 1));
  Series nl_dt{"nonlinearity_in_dt", "dt_s", {}, {}}, nl_h{"nonlinearity_in_h", "h_m", {}, {}};
  exp::progress(kName, "nonlinearity against dt and h");
  for (int q = 0; q < nl_points; ++q) {
    nl_dt.x.push_back(dt0 / (1 << q) * s.T);
    nl_dt.e.push_back(q == 0 ? nl.e[0] : nl_at(0, dt0 / (1 << q)));
  }
  for (int r = 0; r < nl_points; ++r) {
    nl_h.x.push_back(p.h / (1 << r) * s.scale);
    nl_h.e.push_back(r == 0 ? nl_dt.e.back() : nl_at(r, dt_h));
  }
  const Field scheme0 = reference_at(s, sc0, ReferenceKind::scheme, t_end);
  const Norms nl_direct = diff(zA[0], scheme0, s.scale);
  for (int q = 0; q < levels; ++q) {
    const Scene sc = refined(a, s, 0, dt0 / (1 << q), A);
    ts.x.push_back(dt0 / (1 << q) * s.T);
    ts.e.push_back(diff(reference_at(s, sc, ReferenceKind::scheme, t_end),
                        reference_at(s, sc, ReferenceKind::lattice, t_end), s.scale));
  }
  Field water0, lattice0, membrane0;
  for (int r = 0; r < levels; ++r) {
    exp::progress(kName, "references on grid " + std::to_string(p.nx << r) + "^2");
    const Scene sc = refined(a, s, r, dt0, A);
    const Field zl = reference_at(s, sc, ReferenceKind::lattice, t_end);
    const Field zm = reference_at(s, sc, ReferenceKind::membrane, t_end);
    const Field zw = reference_at(s, sc, ReferenceKind::water, t_end);
    lat.x.push_back(sc.params.h * s.scale);
    lat.e.push_back(diff(zl, zm, s.scale));
    mod.x.push_back(sc.params.h * s.scale);
    mod.e.push_back(diff(zm, zw, s.scale));
    if (r == 0) water0 = zw, lattice0 = zl, membrane0 = zm;
  }
  const Norms total = diff(zA[0], water0, s.scale);
  const Field zero(water0.size(), 0.0);
  const Norms wnorm = diff(water0, zero, s.scale);
  // what unlike conventions would add: the lattice against water left undamped (model.gamma = 0)
  const Norms undamped = diff(lattice0, reference_at(s, refined(a, s, 0, dt0, A, 0.0), ReferenceKind::water, t_end),
                              s.scale);
  const Norms matched = diff(lattice0, water0, s.scale);

  // ---- the table, the convergence data, a profile -----------------------------
  exp::Table tab({"component", "compares", "error_l2_m", "error_max_m", "rel_l2_of_water", "order_in", "order",
                  "order_se", "refinements", "at", "at_value"});
  exp::Table conv({"component", "variable", "value", "error_l2_m", "error_max_m"});
  nlohmann::json orders = nlohmann::json::object();
  double sum_l2 = 0;
  const struct {
    const Series* s;
    const char* compares;
  } parts[] = {{&nl, "(4/3)(z(A) - 2 z(A/2)), simulation"},
               {&ts, "scheme-exact (symplectic Euler, exact per mode) - exact lattice"},
               {&lat, "exact lattice - continuum membrane"},
               {&mod, "continuum membrane - linear water"}};
  // one series' row in budget.csv, its points in convergence.csv, its order
  auto emit = [&](const Series& se, const std::string& compares) {
    const exp::LineFit f = se.order();
    tab.row().add(se.component).add(compares).add(se.e[0].l2).add(se.e[0].max).add(se.e[0].l2 / wnorm.l2)
        .add(se.variable).add(f.slope).add(f.slope_se).add(long(se.x.size())).add(se.variable).add(se.x[0]);
    for (std::size_t i = 0; i < se.x.size(); ++i)
      conv.row().add(se.component).add(se.variable).add(se.x[i]).add(se.e[i].l2).add(se.e[i].max);
    orders[se.component] = {{"in", se.variable}, {"order", f.slope}, {"se", f.slope_se}, {"points", f.n}};
    return f;
  };
  for (const auto& part : parts) {
    const Series& se = *part.s;
    const exp::LineFit f = emit(se, part.compares);
    sum_l2 += se.e[0].l2;
    exp::progress(kName, "  " + se.component + ": " + fmt(se.e[0].l2) + " m (L2), order " + fmt(f.slope) +
                             " in " + se.variable);
  }
  // the nonlinearity part against the discretisation: rows of their own (the
  // part itself is the row above, at the scene's dt and h)
  const struct {
    const Series* s;
    std::string compares;
  } nl_parts[] = {{&nl_dt, "the nonlinearity part at dt .. dt/" + std::to_string(1 << (nl_points - 1)) +
                               ", the scene's h"},
                  {&nl_h, "the nonlinearity part at h .. h/" + std::to_string(1 << (nl_points - 1)) + ", dt/" +
                              std::to_string(1 << (nl_points - 1))}};
  for (const auto& part : nl_parts) {
    const Series& se = *part.s;
    const exp::LineFit f = emit(se, part.compares);
    exp::progress(kName, "  " + se.component + ": order " + fmt(f.slope) + " +- " + fmt(f.slope_se));
  }
  tab.row().add("total").add("simulation - linear water").add(total.l2).add(total.max).add(total.l2 / wnorm.l2)
      .add("").add(std::nan("")).add(std::nan("")).add(0L).add("").add(std::nan(""));
  tab.row().add("unmatched_damping").add("exact lattice - water left undamped (model.gamma = 0)").add(undamped.l2)
      .add(undamped.max).add(undamped.l2 / wnorm.l2).add("").add(std::nan("")).add(std::nan("")).add(0L).add("")
      .add(std::nan(""));
  tab.write(out.path("budget.csv"));
  conv.write(out.path("convergence.csv"));
  exp::Table prof({"source", "x_m", "z_m"});
  {
    const int n = p.nx, j = p.ny / 2;
    const std::pair<const char*, const Field*> src[] = {
        {"simulation", &zA[0]}, {"lattice", &lattice0}, {"membrane", &membrane0}, {"water", &water0}};
    for (const auto& [name, z] : src)
      for (int i = 0; i < n; ++i)
        prof.row().add(name).add((i - n / 2) * p.h * s.scale).add((*z)[static_cast<std::size_t>(j) * n + i] * s.scale);
  }
  prof.write(out.path("profile.csv"));

  // ---- checks -----------------------------------------------------------------
  // The amplitude-halving estimate leaves (1/4) A^5 z5, of relative size
  // ~(A/R)^2 (the hump's slope squared, ~3e-4 here) against A^3 z3: 5 %
  // leaves room for its constant.
  check(std::abs(nl.e[0].l2 - nl_direct.l2) <= 0.05 * nl_direct.l2,
        "amplitude halving " + fmt(nl.e[0].l2) + " m agrees with simulation - scheme-exact " + fmt(nl_direct.l2) +
            " m within 5 %");
  // the triangle inequality of the telescoping sum, with the nonlinearity estimated (5 %, above)
  check(total.l2 <= sum_l2 + 0.05 * nl.e[0].l2,
        "total " + fmt(total.l2) + " m within the sum of the parts " + fmt(sum_l2) + " m");
  // cubic leading term: the next (A^5) changes the slope by ~(A/R)^2
  check(std::abs(orders["nonlinearity"]["order"].get<double>() - 3) < 0.1,
        "nonlinearity is cubic in the amplitude (order " + fmt(orders["nonlinearity"]["order"].get<double>()) + ")");
  // symplectic Euler converges at least at its stated order (the registry's); 0.2 for the fit
  const int stated = find_integrator("symplectic_euler")->order;
  check(orders["time_stepping"]["order"].get<double>() > stated - 0.2,
        "time stepping converges at order " + fmt(orders["time_stepping"]["order"].get<double>()) + " >= symplectic Euler's " +
            std::to_string(stated) + " - 0.2");
  // the lattice's dispersion error is (k h)^2 relative (docs/theory.md s.2): second order, 0.5 allowed for the
  // coarsest grid, where the hump (radius 3 h) is not yet in the asymptotic range
  check(orders["lattice"]["order"].get<double>() > 1.5,
        "lattice error converges at order " + fmt(orders["lattice"]["order"].get<double>()) + " in h (second order expected)");
  // the model error is the continuum's dispersion against water's, a property of the media, not of h
  check(std::abs(orders["model"]["order"].get<double>()) < 0.5,
        "model error stays as h shrinks (order " + fmt(orders["model"]["order"].get<double>()) + ", 0 expected)");
  // an amplitude effect: the cubic term of the lattice's response, whose
  // discretisation errors are those of the linear parts (a few % here, the
  // time-stepping and lattice rows), so its slope in dt and in h is ~0; 0.5
  // allowed, as for the model part
  for (const auto& [c, var] : {std::pair{"nonlinearity_in_dt", "dt"}, std::pair{"nonlinearity_in_h", "h"}})
    check(std::abs(orders[c]["order"].get<double>()) < 0.5,
          std::string("the nonlinearity part does not depend on ") + var + " (slope " +
              fmt(orders[c]["order"].get<double>()) + " +- " + fmt(orders[c]["se"].get<double>()) + ", 0 expected)");
  LinearReference wref(sc0, ReferenceKind::water, mapping(s, sc0));
  check(wref.damping_rate() == require_model(sc0).damping(sc0) && wref.damping_rate() == p.gamma / p.m,
        "the water reference damps at the rate the model states, gamma/m (like with like)");

  exp::write_meta(a, out,
                  {{"checks", check.json()},
                   {"mapping",
                    {{"metres_per_h", s.fit.metres_per_h},
                     {"seconds_per_unit", s.T},
                     {"kappa_per_s2", s.fit.kappa_per_s2},
                     {"fit_band_m", {s.band_lo, s.band_hi}},
                     {"fit_max_rel_err", s.fit.max_rel_err},
                     {"depth_m", d},
                     {"g", wc.g},
                     {"sigma_over_rho", s.base.water.sigma_over_rho},
                     {"water_reference", wref.describe()}}},
                   {"t_end", t_end},
                   {"t_end_s", t_end * s.T},
                   {"amplitude_m", A * s.scale},
                   {"water_l2_m", wnorm.l2},
                   {"water_max_m", wnorm.max},
                   {"nonlinearity_direct_l2_m", nl_direct.l2},
                   {"total_l2_m", total.l2},
                   {"sum_of_parts_l2_m", sum_l2},
                   {"matched_lattice_vs_water_l2_m", matched.l2},
                   {"undamped_lattice_vs_water_l2_m", undamped.l2},
                   {"orders", orders},
                   {"norms", "L2: RMS over the grid's nodes; max: largest |difference|; heights in metres at t_end"},
                   {"scene", scene_to_json(sc0)}});
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main(kName, argc, argv, run); }
