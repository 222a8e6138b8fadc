// work_precision: error against wall time and against RHS evaluations for
// every registered integrator (fixed-step over a dt ladder, adaptive over a
// tolerance ladder with atol = rtol * y_scale) on (a) the linear pre-tensioned
// lattice against its exact reference, (b) the paper's nonlinear scene and
// (c) a scene with an island, vertical-only edges and a moving sphere against
// tight-tolerance references (problems.hpp); best method per error level.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "experiments/common/experiment.hpp"
#include "experiments/work_precision/problems.hpp"
#include "experiments/work_precision/sweep.hpp"
#include "integrators/registry.hpp"

using namespace wavetank;

namespace {

const char* kName = "work_precision";

using exp::fmt;

struct Row {
  std::string problem, integrator;
  const IntegratorInfo* info;
  wp::CaseConfig cfg;
  wp::CaseResult res;
};

// least-squares slope of log err against log x
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double a = std::log(x[k]), b = std::log(y[k]);
    sx += a, sy += b, sxx += a * a, sxy += a * b;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

int run(int argc, char** argv) {
  // dense-Jacobian methods (dense LU of the 6n unknowns every Jacobian update)
  // take 15-25 s for ONE loose run on 12x12: by default they run once, on
  // (a), and are recorded as skipped elsewhere; --with-dense runs them all.
  bool with_dense = false;
  const auto a = exp::parse_args(
      argc, argv, kName, "error against wall time and RHS evaluations for every integrator on three problems",
      exp::Options().flag("--with-dense", with_dense, "run the dense-Jacobian methods on every problem, not only (a)"));
  auto is_dense = [](const IntegratorInfo& i) { return i.summary.find("dense") != std::string::npos; };
  exp::Output out(a);
  exp::Checks check(kName, /*print_passes=*/true);

  wp::Sizes sz;
  // small grids: the dense-Jacobian methods (cvode_bdf_dense, gsl_rk2imp/rk4imp/bsimp/msbdf) run an
  // O(N^3) LU of the 6n-unknown system; at 16x16 one of them alone took > 30 s on 2 shared cores
  if (a.quick) sz = {10, 6.0, 3};
  else sz = {12, 16.0, 8};
  const double amp = 1e-5;  // (a): nonlinearity ~0.6 A^2 far below every error target
  const std::vector<double> dts = a.quick ? std::vector<double>{0.2, 0.1, 0.05}
                                          : std::vector<double>{0.4, 0.2, 0.1, 0.05, 0.025};
  const std::vector<double> rtols = a.quick ? std::vector<double>{1e-3, 1e-5, 1e-7}
                                            : std::vector<double>{1e-2, 1e-4, 1e-6, 1e-8, 1e-10};
  const double budget_s = a.quick ? 0.3 : 1.0;  // a slower run ends that method's ladder (rows "skipped")
  const long max_steps = 20000;

  // ---- the model's nonlinearity on (a): A^2 scaling, the floor -------------
  exp::progress(kName, "problem (a): nonlinearity of the model against the scheme reference");
  exp::Table tn({"amplitude", "integrator", "dt", "precision", "reference", "nonlinear_rel_l2_final",
                 "over_amplitude_squared"});
  double nl_floor = NAN, nl_ratio = NAN;
  {
    std::vector<double> amps = {amp, 10 * amp, 100 * amp};
    std::vector<double> e;
    for (double A : amps) {
      e.push_back(wp::nonlinear_rel_error(a, sz, A, 0.1));
      tn.row().add(A).add("symplectic_euler").add(0.1).add("double").add("LinearReference kind scheme (dt 0.1)")
          .add(e.back()).add(e.back() / (A * A));
      exp::progress(kName, "  A " + fmt(A) + ": nonlinear rel L2 " + fmt(e.back()));
    }
    nl_floor = e[0];
    nl_ratio = e[2] / e[1];
  }
  tn.write(out.path("nonlinearity.csv"));
  // leading nonlinearity: quadratic in-plane forcing feeding back cubically,
  // so the relative error scales as A^2: factor 100 per decade (the 10A/100A
  // pair is used, far above roundoff); a factor 2 either way allows the A^4 term.
  check(nl_ratio > 50 && nl_ratio < 200, "(a) nonlinear error scales as A^2 (ratio per decade " + fmt(nl_ratio) + ")");

  std::vector<wp::Problem> probs;
  probs.push_back(wp::make_lattice_problem(a, sz, amp));
  probs.back().floor_rel_l2 = nl_floor;
  probs.back().floor_time_max = nl_floor;
  probs.back().floor_how = "model nonlinearity: symplectic Euler vs LinearReference scheme at A = " + fmt(amp);
  exp::progress(kName, "problem (b): tight reference");
  const std::string n_s = std::to_string(sz.n) + "x" + std::to_string(sz.n);
  probs.push_back(wp::make_tight_problem(
      "paper", n_s + " fixed edges, s = 1, Table 1 (m 4, c 7, gamma 0.05), diagonals, exact 1/l, central velocity kick 1 radius 2, t_end " + fmt(sz.t_end),
      wp::paper_scene(a, sz)));
  if (!a.quick) {
    exp::progress(kName, "problem (c): tight reference");
    probs.push_back(wp::make_tight_problem(
        "obstacles", n_s + " vertical-only edges, fixed disc island r 1.5, sphere r 2 (dip 0.5) moving south-north, s = 1, Table 1, velocity kick 1, t_end " + fmt(sz.t_end) + "; constraints re-imposed every 0.4",
        wp::obstacle_scene(a, sz)));
  }
  exp::Table tp({"problem", "description", "nodes", "state_size", "reference", "floor_rel_l2_final",
                 "floor_rel_l2_time_max", "floor_how", "y_scale_for_atol", "t_end", "snapshots"});
  for (const auto& p : probs) {
    tp.row().add(p.name).add(p.description).add(static_cast<long>(p.scene.params.nodes()))
        .add(static_cast<long>(6 * p.scene.params.nodes())).add(p.reference).add(p.floor_rel_l2)
        .add(p.floor_time_max).add(p.floor_how).add(p.y_scale).add(p.scene.time.t_end)
        .add(static_cast<long>(p.scene.record.snapshots.size()));
    exp::progress(kName, "  " + p.name + ": floor " + fmt(p.floor_rel_l2) + " (" + p.floor_how + ")");
  }
  tp.write(out.path("problems.csv"));

  // ---- the sweep -------------------------------------------------------------------
  const std::vector<std::string> quick_set = {"symplectic_euler", "velocity_verlet", "rk4", "cvode_bdf",
                                              "gsl_rk8pd", "arkode_erk_dormand_prince"};
  std::vector<Row> rows;
  for (const auto& p : probs) {
    for (const auto& info : integrator_registry()) {
      if (a.quick && std::find(quick_set.begin(), quick_set.end(), info.name) == quick_set.end()) continue;
      const auto& ladder = info.adaptive ? rtols : dts;
      std::string skip;
      if (!with_dense && is_dense(info) && p.name != "lattice")
        skip = "not run by default: dense-Jacobian method, its loosest run on (a) exceeded the budget (--with-dense runs it)";
      for (double q : ladder) {
        Row r{p.name, info.name, &info, {}, {}};
        r.cfg.max_steps = max_steps;
        if (info.adaptive) r.cfg.rtol = q, r.cfg.atol = q * p.y_scale, r.cfg.dt = 0.4;
        else r.cfg.dt = q;
        if (!skip.empty()) {
          r.res.status = "skipped";
          r.res.message = skip;
        } else {
          r.res = wp::run_case(p, info.name, r.cfg);
          if (r.res.wall_min > budget_s)
            skip = "not run: the previous point took " + fmt(r.res.wall_min) + " s > budget " + fmt(budget_s) + " s";
          if (info.adaptive && r.res.message.find("step_limit") != std::string::npos)
            skip = "not run: the previous (looser) tolerance hit the step limit";
        }
        exp::progress(kName, "  " + p.name + " " + info.name + (info.adaptive ? " rtol " : " dt ") + fmt(q) + ": " +
                                 r.res.status + (r.res.status == "ok" ? " err " + fmt(r.res.err_final_l2) + " wall " +
                                                                            fmt(r.res.wall_min) + " s"
                                                                      : " " + r.res.message.substr(0, 100)));
        rows.push_back(r);
      }
    }
  }

  exp::Table t({"problem", "integrator", "library", "order", "implicit", "adaptive", "symplectic", "dt", "rtol",
                "atol", "precision", "status", "message", "steps", "rhs_evals", "jac_evals", "jv_evals", "rejected",
                "reps", "wall_s_min", "wall_s_median", "wall_s_max", "err_final_rel_l2", "err_final_max_rel",
                "err_time_max_rel_l2", "phase_lag_t", "phase_error_rel", "residual_after_shift_rel_l2",
                "reference", "reference_floor_rel_l2", "paper_setting"});
  for (const auto& r : rows) {
    const wp::Problem* p = nullptr;
    for (const auto& pp : probs) if (pp.name == r.problem) p = &pp;
    const bool okr = r.res.status == "ok";
    const double T = p->scene.time.t_end;
    const bool paper = r.integrator == "symplectic_euler" && std::abs(r.cfg.dt - 0.4) < 1e-12;
    t.row().add(r.problem).add(r.integrator).add(r.info->library).add(r.info->order)
        .add(r.info->implicit ? "yes" : "no").add(r.info->adaptive ? "yes" : "no")
        .add(r.info->symplectic ? "yes" : "no").add(r.info->adaptive ? NAN : r.cfg.dt)
        .add(r.info->adaptive ? r.cfg.rtol : NAN).add(r.info->adaptive ? r.cfg.atol : NAN).add("double")
        .add(r.res.status).add(r.res.message).add(r.res.steps).add(r.res.rhs).add(r.res.jac).add(r.res.jv)
        .add(r.res.rejected).add(r.res.reps).add(r.res.reps ? r.res.wall_min : NAN)
        .add(r.res.reps ? r.res.wall_med : NAN).add(r.res.reps ? r.res.wall_max : NAN)
        .add(okr ? r.res.err_final_l2 : NAN).add(okr ? r.res.err_final_max : NAN)
        .add(okr ? r.res.err_time_max : NAN).add(okr ? r.res.phase_lag_t : NAN)
        .add(okr ? std::abs(r.res.phase_lag_t) / T : NAN).add(okr ? r.res.residual_after_shift : NAN)
        .add(p->reference).add(p->floor_rel_l2).add(paper ? "yes" : "no");
  }
  t.write(out.path("work_precision.csv"));

  // ---- best method per error level ------------------------------------------------
  exp::Table tb({"problem", "error_target_rel_l2", "by", "status", "integrator", "library", "dt", "rtol",
                 "err_final_rel_l2", "wall_s_median", "rhs_evals", "reference_floor_rel_l2"});
  double smallest_claimed = INFINITY;
  for (const auto& p : probs) {
    for (double target : {1e-2, 1e-4, 1e-6, 1e-8}) {
      for (const std::string by : {"wall_s_median", "rhs_evals"}) {
        const Row* best = nullptr;
        auto cost = [&](const Row& r) { return by == "rhs_evals" ? double(r.res.rhs) : r.res.wall_med; };
        for (const auto& r : rows)
          if (r.problem == p.name && r.res.status == "ok" && r.res.err_final_l2 <= target &&
              (!best || cost(r) < cost(*best)))
            best = &r;
        // a target within 10x of the reference's own error is not resolvable
        const std::string st = p.floor_rel_l2 > 0.1 * target ? "below_reference_floor" : best ? "found" : "none_reached";
        tb.row().add(p.name).add(target).add(by).add(st);
        if (st == "found") {
          smallest_claimed = std::min(smallest_claimed, target);
          tb.add(best->integrator).add(best->info->library).add(best->info->adaptive ? NAN : best->cfg.dt)
              .add(best->info->adaptive ? best->cfg.rtol : NAN).add(best->res.err_final_l2).add(best->res.wall_med)
              .add(best->res.rhs).add(p.floor_rel_l2);
        } else {
          tb.add("").add("").add(NAN).add(NAN).add(NAN).add(NAN).add(NAN).add(p.floor_rel_l2);
        }
      }
    }
  }
  tb.write(out.path("best_per_error_level.csv"));

  // ---- invariants -------------------------------------------------------------------
  for (const auto& p : probs)
    check(p.floor_rel_l2 < 1e-9, p.name + ": reference floor " + fmt(p.floor_rel_l2) +
                                     " < 1e-9, a decade below the smallest error target 1e-8");
  // order slopes on (a): fit over completed points whose error is > 100x the
  // floor; the fitted ladder sits where omega dt <= 0.4 for the kick's band,
  // so the next-order term shifts the slope by well under 0.3.
  for (const auto& [name, order] : std::vector<std::pair<std::string, int>>{
           {"symplectic_euler", 1}, {"velocity_verlet", 2}, {"rk4", 4}}) {
    std::vector<double> x, y;
    for (const auto& r : rows)
      if (r.problem == "lattice" && r.integrator == name && r.res.status == "ok" &&
          r.res.err_final_l2 > 100 * nl_floor && r.cfg.dt <= 0.2 + 1e-12)
        x.push_back(r.cfg.dt), y.push_back(r.res.err_final_l2);
    const double sl = x.size() >= 3 ? loglog_slope(x, y) : NAN;
    check(x.size() >= 3 && std::abs(sl - order) < 0.3,
          "(a) " + name + " error falls at its order " + std::to_string(order) + ": slope " + fmt(sl) + " over " +
              std::to_string(x.size()) + " dt (tolerance 0.3)");
  }
  for (const std::string name : {"cvode_bdf", "gsl_rk8pd", "arkode_erk_dormand_prince"}) {
    std::vector<double> e;
    for (const auto& r : rows)
      if (r.problem == "lattice" && r.integrator == name && r.res.status == "ok") e.push_back(r.res.err_final_l2);
    bool falls = e.size() >= 3;
    for (std::size_t k = 1; k < e.size(); ++k) falls = falls && e[k] < e[k - 1];
    // 4 decades of rtol must buy at least one decade of error
    check(falls && e.back() < 0.1 * e.front(), "(a) " + name + " error falls monotonically with tolerance (" +
                                                   (e.empty() ? "none" : fmt(e.front()) + " -> " + fmt(e.back())) + ")");
  }
  double max_floor = 0;
  for (const auto& p : probs) max_floor = std::max(max_floor, p.floor_rel_l2);
  check(std::isfinite(smallest_claimed) && max_floor < smallest_claimed,
        "every reference floor (max " + fmt(max_floor) + ") is below the smallest error claimed (" +
            fmt(smallest_claimed) + ")");

  nlohmann::json jp = nlohmann::json::array();
  for (const auto& p : probs)
    jp.push_back({{"name", p.name}, {"description", p.description}, {"reference", p.reference},
                  {"floor_rel_l2", p.floor_rel_l2}, {"floor_how", p.floor_how}, {"y_scale", p.y_scale}});
  exp::write_meta(a, out,
                  {{"checks", check.json()}, {"problems", jp}, {"dt_ladder", dts}, {"rtol_ladder", rtols},
                   {"atol", "rtol * y_scale (y_scale = kick amplitude: the peak of |y0|)"},
                   {"adaptive_dt_hint", 0.4}, {"max_steps", max_steps}, {"budget_s_per_point", budget_s},
                   {"dense_jacobian_methods", with_dense ? "all problems" : "problem (a) only (--with-dense for all)"},
                   {"timing", "wall_s = driver time inside advance_to; up to 3 repetitions for runs under 0.25 s, else 1"},
                   {"precision", "double"}, {"model", "spring_mass (full 3-D), diagonals, exact 1/l, stable stretch"}});
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main(kName, argc, argv, run); }
