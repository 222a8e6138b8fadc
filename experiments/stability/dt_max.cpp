// Parts 1 and 2 of the stability experiment: measured dt_max brackets
// against the analytic bound, and of every fixed-step integrator.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "experiments/stability/bracket.hpp"
#include "experiments/stability/omega_max.hpp"
#include "experiments/stability/sections.hpp"
#include "experiments/stability/trials.hpp"
#include "integrators/registry.hpp"
#include "reference/stability_bound.hpp"
#include "run/sweep_plan.hpp"

namespace wavetank::stability {

namespace {

using exp::fmt;

// The search every dt_max row uses: a scan from kScanLo by factors of 2 up
// to kScanHi, then bisection; none of it depends on any bound.
constexpr double kScanLo = 1e-2, kScanHi = 20.0, kScanFactor = 2.0;

Bracket search(const Scene& sc, const std::string& integ, long steps, double rel) {
  return find_bracket([&](double dt) { return run_trial(sc, integ, dt, steps); }, kScanLo, kScanHi, kScanFactor, rel);
}

// The paper's 50 x 50 scene with the probe's kind of start: seeded noise on
// every velocity component, small enough for the linear bound.
Scene paper_grid_probe(const exp::Args& a) {
  return exp::shared_scene(a, "paper_fig4.toml",
                           {{"disturbance.0.kind", std::string("noise")},
                            {"disturbance.0.radius", 0.0},
                            {"disturbance.0.amplitude", 0.01},
                            {"disturbance.0.direction", std::vector<double>{1, 1, 1}},
                            {"record.snapshots", std::vector<double>{}}});
}

}  // namespace

void bound_against_measurement(const exp::Args& a, exp::Output& out, exp::Checks& check, nlohmann::json& meta) {
  exp::progress(kName, "symplectic Euler's dt_max bracket against the analytic bound over c, m, gamma");
  const long steps = a.quick ? 800 : 1500;
  const double rel = a.quick ? 1e-3 : 1e-4;
  const std::vector<double> cs = a.quick ? std::vector<double>{1, 7, 100} : std::vector<double>{1, 3, 7, 20, 100, 400};
  const std::vector<double> ms = a.quick ? std::vector<double>{1, 16} : std::vector<double>{0.5, 1, 4, 16};
  const std::vector<double> gs = a.quick ? std::vector<double>{0, 2} : std::vector<double>{0, 0.05, 0.5, 2, 8};
  // the sweep as data: one axis per parameter, the other two at Table 1
  // (c 7, m 4, gamma 0.05), each expanded by the sweep engine
  struct Part {
    std::string param;
    Overrides fixed;
    sweep::Axis axis;
  };
  const std::vector<Part> parts = {
      {"c", {{"model.m", 4.0}, {"model.gamma", 0.05}}, sweep::Axis::of("model.c", cs)},
      {"m", {{"model.c", 7.0}, {"model.gamma", 0.05}}, sweep::Axis::of("model.m", ms)},
      {"gamma", {{"model.c", 7.0}, {"model.m", 4.0}}, sweep::Axis::of("model.gamma", gs)}};
  exp::Table t({"sweep", "c", "m", "gamma", "integrator", "precision", "steps_per_trial", "omega_max",
                "dt_bound_analytic", "dt_lo_stable", "dt_hi_not_stable", "bracket_rel_width", "stop_at_hi",
                "lo_over_bound", "hi_over_bound", "trials"});
  bool never_below = true;
  double worst_gap = 0, worst_lag = 0;
  std::vector<std::pair<std::string, sweep::Run>> runs;  // (the parameter swept, the run)
  for (const auto& part : parts)
    for (auto& run : sweep::expand(part.fixed, {part.axis}, std::string(kName) + " dt_max_sweep"))
      runs.emplace_back(part.param, std::move(run));
  for (const auto& [param, run] : runs) {
    const double c = run.number("model.c"), m = run.number("model.m"), gamma = run.number("model.gamma");
    const Scene sc = exp::own_scene(a, "probe.toml", run.set);
    auto model = make_second_order_model<double>(sc);
    const double w2 = omega_max_squared(*model);
    const double bound = symplectic_euler_dt_bound(w2, gamma / m);
    const Bracket b = search(sc, "symplectic_euler", steps, rel);
    // undamped without pre-tension the vertical motion has no restoring
    // force and drifts, stretching the springs: the state leaves the rest
    // state the bound linearises about, so only damped rows are held to it
    if (gamma > 0) {
      never_below = never_below && b.hi > bound;
      const double gap = b.lo / bound - 1;
      if (gap < 0) worst_gap = std::max(worst_gap, -gap);
      else worst_lag = std::max(worst_lag, gap);
    }
    t.row().add(param).add(c).add(m).add(gamma).add("symplectic_euler").add("double").add(steps)
        .add(std::sqrt(w2)).add(bound).add(b.lo).add(b.hi).add(b.rel_width()).add(to_string(b.at_hi))
        .add(b.lo / bound).add(b.hi / bound).add(b.trials);
    exp::progress(kName, "  " + param + ": c " + fmt(c) + " m " + fmt(m) + " gamma " + fmt(gamma) +
                             ": bound " + fmt(bound) + ", bracket [" + fmt(b.lo) + ", " + fmt(b.hi) + "]");
  }
  t.write(out.path("dt_max_sweep.csv"));
  // Linear theory: every step below the bound is stable, so the bracket's
  // lower end (the largest step that stayed stable) lies below the bound by
  // at most the bracket's width, 1e-3 with margin: a larger gap there is a
  // detector or bound error (a stable run flagged). Above the bound the top
  // mode must first grow by the driver's factor within the trial's steps
  // (damped: 100 x on the modified energy, which the growing mode carries),
  // so the lower end lags past the bound by a horizon effect. lag.cpp
  // predicts that lag and holds the bracket to it from both sides where the
  // derivation applies (the noise without its vertical part); this start's
  // vertical noise on the un-pretensioned lattice holds the top mode below
  // the factor for longer (docs/theory.md s.4), so here the lag is recorded
  // (damped_rows_largest_lag_over_bound), and lag.cpp records it against the
  // prediction.
  // (a step just below the bound may still fail: the noise start's finite
  // amplitude moves the limit slightly either way, so `never_below` is
  // recorded, not required)
  meta["damped_rows_never_failed_below_bound"] = never_below;
  meta["damped_rows_largest_lag_over_bound"] = worst_lag;
  check(worst_gap < 1e-3, "damped rows: no bracket's lower end lies more than 1e-3 below the bound (worst " +
                              fmt(worst_gap) + "; largest lag above it " + fmt(worst_lag) + ")");

  // ---- the detector just below and just above the limit, undamped, long runs
  // The driver's growth bound follows symplectic Euler's modified energy,
  // which a stable run keeps, and bounds the plain energy only far above it
  // (docs/theory.md s.4), so the top mode's swing of the plain energy by up
  // to 1 / (1 - theta / 2) is no false alarm; the same run at 1.001 must be
  // caught. Pre-tensioned (s = 0.9): every mode has a restoring force, so the
  // undamped state stays near the rest state the bound is for (without
  // pre-tension the vertical motion drifts and the lattice stiffens).
  {
    const long long_steps = a.quick ? 5000 : 20000;
    const Scene sc = exp::own_scene(a, "probe.toml", {{"model.gamma", 0.0}, {"model.s", 0.9}});
    auto model = make_second_order_model<double>(sc);
    const double bound = symplectic_euler_dt_bound(omega_max_squared(*model), 0.0);
    exp::Table d({"start", "gamma", "s", "dt_over_bound", "dt", "steps", "status", "message"});
    for (const double f : {0.999, 1.001}) {
      const Trial tr = run_trial(sc, "symplectic_euler", f * bound, long_steps);
      d.row().add("noise").add(0.0).add(0.9).add(f).add(f * bound).add(long_steps).add(tr.stable() ? "completed" : to_string(tr.stop))
          .add(tr.message);
      // Just below the bound the long undamped run at this amplitude is
      // recorded, not checked: over the full horizon it blows up, a real
      // finite-amplitude instability (near_limit.cpp measures why, and checks
      // a smaller amplitude instead).
      if (f > 1) check(!tr.stable(), "undamped, pre-tensioned, noise start, 1.001 of the bound: detected as unstable");
    }
    d.write(out.path("detector_near_limit.csv"));
  }

  // ---- the bound of the paper's grid, by Lanczos, and the measured bracket there
  exp::progress(kName, "the bound on the paper's 50 x 50 grid (Lanczos) and its measured bracket");
  exp::Table g({"grid", "nodes", "free_components", "omega2_method", "omega2_max", "lanczos_residual",
                "lanczos_iterations", "dt_bound_analytic", "dt_lo_stable", "dt_hi_not_stable", "bracket_rel_width",
                "stop_at_hi", "steps_per_trial"});
  double dense16 = 0, lanczos16 = 0, bound50 = 0;
  for (const bool paper : {false, true}) {
    const Scene sc = paper ? paper_grid_probe(a) : exp::own_scene(a, "probe.toml");
    auto model = make_second_order_model<double>(sc);
    std::size_t nf = 0;
    for (std::size_t d = 0; d < model->ndof(); ++d) nf += model->is_free(d);
    const LanczosEstimate le = omega_max_squared_lanczos(*model);
    const double gm = sc.params.gamma / sc.params.m;
    const Bracket b = search(sc, "symplectic_euler", steps, rel);
    const std::string grid = std::to_string(sc.params.nx) + "x" + std::to_string(sc.params.ny);
    if (!paper) {
      dense16 = omega_max_squared(*model);
      lanczos16 = le.omega2;
      g.row().add(grid).add(long(model->nodes())).add(long(nf)).add("dense").add(dense16).add(NAN).add(0L)
          .add(symplectic_euler_dt_bound(dense16, gm)).add(b.lo).add(b.hi).add(b.rel_width()).add(to_string(b.at_hi))
          .add(steps);
    } else {
      bound50 = symplectic_euler_dt_bound(le.omega2, gm);
      check(b.hi > bound50 && std::abs(b.lo / bound50 - 1) < 1e-3,
            "on the paper's 50 x 50 the bracket [" + fmt(b.lo) + ", " + fmt(b.hi) + "] sits on the Lanczos bound " +
                fmt(bound50) + " (as on 16 x 16)");
    }
    g.row().add(grid).add(long(model->nodes())).add(long(nf)).add("lanczos").add(le.omega2).add(le.residual)
        .add(long(le.iterations)).add(symplectic_euler_dt_bound(le.omega2, gm)).add(b.lo).add(b.hi)
        .add(b.rel_width()).add(to_string(b.at_hi)).add(steps);
    exp::progress(kName, "  " + grid + ": omega_max^2 " + fmt(le.omega2) + " (Lanczos, residual " +
                             fmt(le.residual) + "), bound " + fmt(symplectic_euler_dt_bound(le.omega2, gm)));
  }
  g.write(out.path("bound_grids.csv"));
  // Lanczos converges to the extreme eigenvalue first; on 16 x 16 it must
  // reproduce the dense solve to far better than any bracket's width.
  check(std::abs(lanczos16 / dense16 - 1) < 1e-8,
        "Lanczos reproduces the dense omega_max^2 on 16 x 16 (" + fmt(lanczos16) + " vs " + fmt(dense16) + ")");
  meta["dt_bound_paper_grid"] = bound50;
}

void integrators_dt_max(const exp::Args& a, exp::Output& out, exp::Checks& check, nlohmann::json& meta) {
  exp::progress(kName, "dt_max bracket of every fixed-step integrator (Table 1 parameters, 16 x 16)");
  const long steps = a.quick ? 150 : 400;
  const long horizon = 4 * steps;
  const double rel = a.quick ? 0.05 : 0.02;
  exp::Table t({"integrator", "order", "implicit", "symplectic", "library", "precision", "steps_per_trial",
                "dt_lo_stable", "dt_hi_not_stable", "bracket_rel_width", "stop_at_hi", "message_at_hi",
                "horizon_steps", "stable_at_lo_over_horizon", "dt_lo_over_horizon", "dt_hi_over_horizon",
                "horizon_lo_ratio", "limited_by", "rhs_evals_per_step",
                "jac_vecs_per_step", "jacobians_per_step", "rhs_count", "reported_rhs_evals_per_step",
                "dt_max_per_rhs_eval",
                "trials", "search_lo", "search_hi", "dt_bound_symplectic_euler"});
  const Scene sc = exp::own_scene(a, "probe.toml");
  auto model = make_second_order_model<double>(sc);
  const double bound = symplectic_euler_dt_bound(omega_max_squared(*model), sc.params.gamma / sc.params.m);
  std::map<std::string, Bracket> found;
  std::map<std::string, Evaluations> evals;
  std::map<std::string, std::string> limited;
  // the sweep: one axis of every fixed-step method (adaptive ones choose
  // their own steps; work_precision measures them), expanded by the engine
  std::vector<std::string> fixed_step;
  for (const auto& info : integrator_registry())
    if (!info.adaptive) fixed_step.push_back(info.name);
  for (const auto& run :
       sweep::expand({}, {sweep::Axis::of("time.integrator", fixed_step)}, std::string(kName) + " dt_max_integrators")) {
    const IntegratorInfo& info = *find_integrator(run.text("time.integrator"));
    const Bracket b = search(sc, info.name, steps, rel);
    // the same method at the bracket's lower end for four times the steps;
    // where it fails there, the bracket again at that horizon. A method with
    // a stability limit keeps it (the lower end moves only by the detector's
    // lag); one unstable at every step (a stability region without an
    // interval of the imaginary axis: explicit Euler, Heun) grows slowly at
    // every step (explicit Euler by ~ dt^2 omega^2 a step), so its "dt_max"
    // falls as the trial grows (explicit Euler's halves for four times the
    // steps). Two brackets of one threshold, each rel wide, differ in their
    // lower ends by less than 2 rel: a larger move is the horizon's.
    const bool lasts = b.lo > 0 && run_trial(sc, info.name, b.lo, horizon).stable();
    Bracket bh = b;
    if (b.lo > 0 && !lasts)
      bh = find_bracket([&](double dt) { return run_trial(sc, info.name, dt, horizon); }, b.lo / 16, b.lo, 2.0, rel);
    const double ratio = b.lo > 0 ? bh.lo / b.lo : NAN;
    const bool horizon_limited = !lasts && b.lo > 0 && ratio < 1 - 2 * rel;
    std::string lim = b.lo <= 0                      ? "unstable at the smallest step searched"
                      : horizon_limited              ? "the trial's horizon (dt_max falls as the trial grows)"
                      : b.at_hi == Stop::search_limit ? "nothing up to the search limit"
                      : b.at_hi == Stop::solver_failure ? "its solver failing (not instability)"
                      : b.at_hi == Stop::refused      ? "refused"
                                                      : "instability";
    const Evaluations ev = count_evaluations(sc, info.name, b.lo > 0 ? b.lo : kScanLo, steps);
    found[info.name] = b;
    evals[info.name] = ev;
    limited[info.name] = lim;
    t.row().add(info.name).add(info.order).add(info.implicit ? "yes" : "no").add(info.symplectic ? "yes" : "no")
        .add(info.library).add("double").add(steps).add(b.lo).add(b.hi).add(b.rel_width()).add(to_string(b.at_hi))
        .add(b.message).add(horizon).add(lasts ? "yes" : "no").add(bh.lo).add(bh.hi).add(ratio).add(lim).add(ev.forces).add(ev.jac_vecs)
        .add(ev.jacobians).add(ev.note).add(ev.reported).add(ev.forces > 0 ? b.lo / ev.forces : NAN).add(b.trials).add(kScanLo)
        .add(kScanHi).add(bound);
    exp::progress(kName, "  " + info.name + ": [" + fmt(b.lo) + ", " + fmt(b.hi) + "], " + lim + ", " +
                             fmt(ev.forces) + " RHS evaluations a step (" + ev.note + ")");
  }
  t.write(out.path("dt_max_integrators.csv"));
  if (found.count("symplectic_euler_fused"))
    check(found["symplectic_euler_fused"].lo == found["symplectic_euler"].lo &&
              found["symplectic_euler_fused"].hi == found["symplectic_euler"].hi,
          "the fused symplectic Euler has the clear one's bracket (the same operations)");
  // the counting model and the methods' own counters see the same calls for
  // the project's own explicit one-step methods
  for (const std::string n : {"symplectic_euler", "velocity_verlet", "rk4", "ssp_rk3"})
    if (evals.count(n))
      check(std::abs(evals[n].forces - evals[n].reported) < 0.01,
            n + ": RHS evaluations counted in the model (" + fmt(evals[n].forces) + ") = its own count (" +
                fmt(evals[n].reported) + ")");
  if (limited.count("forward_euler"))
    check(limited["forward_euler"].rfind("the trial's horizon", 0) == 0,
          "forward Euler's 'dt_max' is the trial's horizon: it falls when the trial is " + std::to_string(horizon) +
              " steps long");
  if (limited.count("symplectic_euler"))
    check(limited["symplectic_euler"] == "instability", "symplectic Euler's dt_max is a stability limit, not a horizon");
  meta["integrator_search"] = {{"scan", "from " + fmt(kScanLo) + " by factors of " + fmt(kScanFactor) + " to " +
                                            fmt(kScanHi) + ", then bisection in log dt"},
                               {"bracket_rel_width_target", rel},
                               {"steps_per_trial", steps},
                               {"horizon_steps", horizon}};
}

}  // namespace wavetank::stability
