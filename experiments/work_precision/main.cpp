// work_precision: error against wall time and against RHS evaluations for
// every registered integrator (fixed-step over a dt ladder, adaptive over a
// tolerance ladder with atol = rtol * y_scale) on (a) the linear pre-tensioned
// lattice against its exact reference, (b) the paper's nonlinear scene and
// (c) a scene with an island, vertical-only edges and a moving sphere against
// tight-tolerance references (problems.hpp), each at several grid sizes (12,
// 50, 256 by default: where the 12 x 12 runs are overhead, the larger ones
// are work); best method per error level and the cost of each method at
// equal accuracy (tables.hpp, accuracy.hpp).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>

#include "experiments/common/experiment.hpp"
#include "experiments/common/fit.hpp"
#include "experiments/work_precision/accuracy.hpp"
#include "experiments/work_precision/budget.hpp"
#include "experiments/work_precision/problems.hpp"
#include "experiments/work_precision/sweep.hpp"
#include "experiments/work_precision/tables.hpp"
#include "integrators/registry.hpp"
#include "run/sweep_plan.hpp"

using namespace wavetank;

namespace {

const char* kName = "work_precision";

using exp::fmt;

// least-squares slope of log err against log x (exp::fit_line)
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> lx(x.size()), ly(y.size());
  std::transform(x.begin(), x.end(), lx.begin(), [](double v) { return std::log(v); });
  std::transform(y.begin(), y.end(), ly.begin(), [](double v) { return std::log(v); });
  return exp::fit_line(lx, ly).slope;
}

// "12,50,256" -> {12, 50, 256}; empty on a bad list (the caller exits 2).
std::vector<int> parse_grids(const std::string& s, std::string* why) {
  std::vector<int> g;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || v < 6 || v > 512) {
      *why = "'" + item + "' is not a grid size n in 6 .. 512";
      return {};
    }
    if (!g.empty() && v <= g.back()) {
      *why = "grid sizes must increase (" + item + " after " + std::to_string(g.back()) + ")";
      return {};
    }
    g.push_back(v);
  }
  if (g.empty()) *why = "no grid size given";
  return g;
}

// The subset run on a large grid: per library family the methods owning the
// most points of that family's lower envelope (error against fastest wall
// time, over every problem) on the largest grid run in full, and the paper's
// symplectic Euler.
std::vector<std::string> envelope_subset(const std::vector<wp::Row>& rows, int n_full, int per_family) {
  std::map<std::string, std::map<std::string, int>> owned;  // family -> method -> envelope points
  std::map<std::string, std::string> fam;
  for (const auto& r : rows) fam[r.integrator] = wp::family(*r.info);
  std::vector<std::string> problems;
  for (const auto& r : rows)
    if (std::find(problems.begin(), problems.end(), r.problem) == problems.end()) problems.push_back(r.problem);
  for (const auto& p : problems) {
    std::map<std::string, std::vector<const wp::Row*>> by_fam;
    for (const auto& r : rows)
      if (r.n == n_full && r.problem == p && r.res.status == "ok") by_fam[fam[r.integrator]].push_back(&r);
    for (auto& [f, v] : by_fam) {
      std::sort(v.begin(), v.end(), [](auto* x, auto* y) { return x->res.wall_min < y->res.wall_min; });
      double best = INFINITY;
      for (const auto* r : v)
        if (r->res.err_final_l2 < best) best = r->res.err_final_l2, ++owned[f][r->integrator];
    }
  }
  std::vector<std::string> out = {"symplectic_euler"};
  for (auto& [f, m] : owned) {
    std::vector<std::pair<int, std::string>> v;
    for (auto& [name, k] : m) v.push_back({-k, name});
    std::sort(v.begin(), v.end());
    for (int k = 0; k < per_family && k < static_cast<int>(v.size()); ++k)
      if (std::find(out.begin(), out.end(), v[k].second) == out.end()) out.push_back(v[k].second);
  }
  return out;
}

int run(int argc, char** argv) {
  // dense-Jacobian methods (dense LU of the 6n unknowns every Jacobian update)
  // take 15-25 s for ONE loose run on 12x12: by default they run once, on
  // (a) of the smallest grid, and are recorded as skipped elsewhere;
  // --with-dense runs them on every problem of the smallest grid (never on
  // larger ones: the LU grows as n^6).
  bool with_dense = false, full = false;
  std::string grids_s;
  const auto a = exp::parse_args(
      argc, argv, kName,
      "error against wall time and RHS evaluations for every integrator on three problems at several grid sizes",
      exp::Options()
          .flag("--with-dense", with_dense, "run the dense-Jacobian methods on every problem of the smallest grid")
          .flag("--full", full, "every method and the whole ladder on the large grids too (default: a subset there)")
          .option("--grids", grids_s, "grid sizes n (n x n), increasing, comma-separated (default 12,50,256; --quick 10,20)"));
  std::string why;
  const std::vector<int> grids = parse_grids(grids_s.empty() ? (a.quick ? "10,20" : "12,50,256") : grids_s, &why);
  if (grids.empty()) {
    std::cerr << kName << ": --grids: " << why << "\n";
    return 2;
  }
  // a grid above this runs the subset unless --full; it needs a grid run in full before it
  const int subset_above = a.quick ? 12 : 100;
  if (!full && grids.front() > subset_above) {
    std::cerr << kName << ": --grids: the first grid (" << grids.front() << ") is above " << subset_above
              << ", where only a subset runs; the subset is chosen on a smaller grid run in full before it (or --full)\n";
    return 2;
  }
  auto is_dense = [](const IntegratorInfo& i) { return i.summary.find("dense") != std::string::npos; };
  exp::Output out(a);
  exp::Checks check(kName, /*print_passes=*/true);

  const std::string interp = wp::check_cost_at_level();
  check(interp.empty(), "cost-at-accuracy interpolation exact on a power law, NaN beyond the curve, upper bound "
                        "before it" + (interp.empty() ? std::string() : ": " + interp));

  const double t_end = a.quick ? 6.0 : 16.0;
  const int snapshots = a.quick ? 3 : 8;
  const double amp = 1e-5;  // (a): the model's nonlinearity (~A^2) far below every error target
  const std::vector<double> dts = a.quick ? std::vector<double>{0.2, 0.1, 0.05}
                                          : std::vector<double>{0.4, 0.2, 0.1, 0.05, 0.025};
  const std::vector<double> rtols = a.quick ? std::vector<double>{1e-3, 1e-5, 1e-7}
                                            : std::vector<double>{1e-2, 1e-4, 1e-6, 1e-8, 1e-10};
  // the subset's bounded ladders: enough to bracket 1e-2 .. 1e-6
  const std::vector<double> dts_sub = a.quick ? dts : std::vector<double>{0.4, 0.2, 0.1, 0.05};
  const std::vector<double> rtols_sub = a.quick ? rtols : std::vector<double>{1e-2, 1e-4, 1e-6, 1e-8};
  const int per_family = 2;
  const long max_steps = 20000;
  const std::vector<std::string> quick_set = {"symplectic_euler", "velocity_verlet", "rk4", "cvode_bdf",
                                              "gsl_rk8pd", "arkode_erk_dormand_prince"};

  exp::Table tn({"grid_n", "amplitude", "integrator", "dt", "precision", "reference", "nonlinear_rel_l2_final",
                 "over_amplitude_squared"});
  exp::Table tp({"grid_n", "problem", "description", "nodes", "state_size", "reference", "floor_rel_l2_final",
                 "floor_rel_l2_time_max", "floor_how", "y_scale_for_atol", "t_end", "snapshots", "method_set",
                 "budget_s_per_point"});
  std::vector<wp::GridProblem> probs;
  std::vector<wp::Row> rows;
  nlohmann::json jsub = nlohmann::json::object();
  double lattice_floor_smallest = NAN;
  int last_full = 0;
  // (problem, method) -> (n, predicted cost of its loosest point: budget.hpp)
  std::map<std::pair<std::string, std::string>, std::pair<int, double>> loosest;
  for (int n : grids) {
    const wp::Sizes sz{n, t_end, snapshots};
    const std::string n_s = std::to_string(n) + "x" + std::to_string(n);
    // ---- the model's nonlinearity on (a): A^2 scaling, the floor ---------------------
    exp::progress(kName, n_s + " problem (a): nonlinearity of the model against the scheme reference");
    std::vector<double> e;
    for (double A : {amp, 10 * amp, 100 * amp}) {
      e.push_back(wp::nonlinear_rel_error(a, sz, A, 0.1));
      tn.row().add(n).add(A).add("symplectic_euler").add(0.1).add("double").add("LinearReference kind scheme (dt 0.1)")
          .add(e.back()).add(e.back() / (A * A));
    }
    // leading nonlinearity: quadratic in-plane forcing feeding back cubically,
    // so the relative error scales as A^2: factor 100 per decade (the 10A/100A
    // pair is used, far above roundoff); a factor 2 either way allows the A^4 term.
    const double nl_ratio = e[2] / e[1];
    check(nl_ratio > 50 && nl_ratio < 200, n_s + " (a) nonlinear error scales as A^2 (ratio per decade " +
                                               fmt(nl_ratio) + ")");
    if (n == grids.front()) lattice_floor_smallest = e[0];
    std::vector<wp::Problem> ps;
    ps.push_back(wp::make_lattice_problem(a, sz, amp));
    ps.back().floor_rel_l2 = ps.back().floor_time_max = e[0];
    ps.back().floor_how = "model nonlinearity: symplectic Euler vs LinearReference scheme at A = " + fmt(amp);
    exp::progress(kName, n_s + " problem (b): tight reference");
    ps.push_back(wp::make_tight_problem(
        "paper", n_s + " fixed edges, s = 1, Table 1 (m 4, c 7, gamma 0.05), diagonals, exact 1/l, central velocity kick 1 radius 2, t_end " + fmt(t_end),
        wp::paper_scene(a, sz)));
    // (c) on the subset grids only with --full: its tight reference restarts at every constraint
    // time, and at 256^2 that reference alone is most of the default report's budget
    if (!a.quick && (full || n <= subset_above)) {
      exp::progress(kName, n_s + " problem (c): tight reference");
      ps.push_back(wp::make_tight_problem(
          "obstacles", n_s + " vertical-only edges, fixed disc island r 1.5, sphere r 2 (dip 0.5) moving south-north (12x12 layout at the centre), s = 1, Table 1, velocity kick 1, t_end " + fmt(t_end) + "; constraints re-imposed every 0.4",
          wp::obstacle_scene(a, sz)));
    }
    // ---- which methods, which ladders ---------------------------------------------------
    const bool subset = !full && n > subset_above;
    std::vector<std::string> chosen;
    std::string method_set = "all";
    if (subset) {
      chosen = envelope_subset(rows, last_full, per_family);
      method_set = "subset: symplectic_euler (the paper's) and per library family (own, CVODE, ARKODE, GSL) the " +
                   std::to_string(per_family) + " methods owning most points of its lower envelope (error vs fastest wall) at " +
                   std::to_string(last_full) + "x" + std::to_string(last_full) + "; bounded ladders";
      jsub[n_s] = {{"methods", chosen}, {"rule", method_set}, {"dt_ladder", dts_sub}, {"rtol_ladder", rtols_sub}};
    } else {
      last_full = n;
    }
    // a per-point budget that grows with the work of one run (nodes), so the
    // larger grids still reach their tighter points
    const double budget_s = (a.quick ? 0.3 : 1.0) * std::max(1.0, double(n) * n / (50.0 * 50.0) * 0.25);
    for (const auto& p : ps) {
      tp.row().add(n).add(p.name).add(p.description).add(static_cast<long>(p.scene.params.nodes()))
          .add(static_cast<long>(6 * p.scene.params.nodes())).add(p.reference).add(p.floor_rel_l2)
          .add(p.floor_time_max).add(p.floor_how).add(p.y_scale).add(p.scene.time.t_end)
          .add(static_cast<long>(p.scene.record.snapshots.size())).add(method_set).add(budget_s);
      exp::progress(kName, "  " + n_s + " " + p.name + ": floor " + fmt(p.floor_rel_l2) + " (" + p.floor_how + ")");
      // the reference agreement: a decade below the smallest target (1e-8)
      check(p.floor_rel_l2 < 1e-9, n_s + " " + p.name + ": reference floor " + fmt(p.floor_rel_l2) +
                                       " < 1e-9, a decade below the smallest error target 1e-8 (" + p.floor_how + ")");
    }
    // ---- the sweep ---------------------------------------------------------------------
    // why a method's whole ladder on problem p does not run ("" when it runs)
    auto first_skip = [&](const wp::Problem& p, const IntegratorInfo& info) -> std::string {
      if (is_dense(info) && n != grids.front())
        return "not run: dense-Jacobian method, its LU of the 6n unknowns grows as n^6 (smallest grid only)";
      if (!with_dense && is_dense(info) && p.name != "lattice")
        return "not run by default: dense-Jacobian method, its loosest run on (a) exceeded the budget (--with-dense runs it)";
      // the loosest point would end the ladder anyway: its predicted cost at the
      // previous grid times the node ratio (a lower bound: implicit solves grow
      // faster); a subset's methods were chosen to run, so they get their first point
      const auto prev = loosest.find({p.name, info.name});
      if (!full && !subset && prev != loosest.end()) {
        const double pred = prev->second.second * double(n) * n / (double(prev->second.first) * prev->second.first);
        if (pred > budget_s)
          return "not run: its loosest point at " + std::to_string(prev->second.first) + "x" +
                 std::to_string(prev->second.first) + " was predicted at " + fmt(prev->second.second) +
                 " s, x the node ratio " + fmt(pred) + " s > budget " + fmt(budget_s) + " s (--full runs it)";
      }
      return "";
    };
    // The plan, as data the sweep engine expands: the methods (registry
    // order) x the ladder's rungs, zipped: rung k is dt_k for a fixed-step
    // method and rtol_k (atol = rtol * y_scale, dt 0.4 its first step) for an
    // adaptive one, so a method's rungs run in a row, loosest first, and the
    // budget below can end its ladder.
    std::vector<std::string> methods;
    for (const auto& info : integrator_registry()) {
      if (a.quick && std::find(quick_set.begin(), quick_set.end(), info.name) == quick_set.end()) continue;
      if (subset && std::find(chosen.begin(), chosen.end(), info.name) == chosen.end()) continue;
      methods.push_back(info.name);
    }
    const auto& dt_ladder = subset ? dts_sub : dts;
    const auto& rtol_ladder = subset ? rtols_sub : rtols;
    if (dt_ladder.size() != rtol_ladder.size()) throw std::logic_error("the dt and rtol ladders must have one rung each");
    sweep::Axis rungs;
    rungs.keys = {"time.dt", "time.rtol"};
    for (std::size_t k = 0; k < dt_ladder.size(); ++k) rungs.values.push_back({dt_ladder[k], rtol_ladder[k]});
    const std::vector<sweep::Run> plan =
        methods.empty() ? std::vector<sweep::Run>{}
                        : sweep::expand({}, {sweep::Axis::of("time.integrator", methods), rungs}, kName);
    for (const auto& p : ps) {
      const long nodes = static_cast<long>(p.scene.params.nodes());
      const IntegratorInfo* method = nullptr;  // the method whose ladder is running
      std::string skip;                        // why the rest of its ladder does not run
      double last_cost = 0, last_q = 0;        // the previous rung's predicted cost and dt or rtol
      for (const auto& run : plan) {
        if (!method || method->name != run.text("time.integrator")) {  // a new method: its ladder starts
          method = find_integrator(run.text("time.integrator"));
          skip = first_skip(p, *method);
          last_cost = 0;
        }
        const IntegratorInfo& info = *method;
        const auto& ladder = info.adaptive ? rtol_ladder : dt_ladder;
        const double q = run.number(info.adaptive ? "time.rtol" : "time.dt");
        wp::Row r{n, p.name, info.name, &info, method_set, {}, {}};
        r.cfg.max_steps = max_steps;
        if (info.adaptive) r.cfg.rtol = q, r.cfg.atol = q * p.y_scale, r.cfg.dt = 0.4;
        else r.cfg.dt = q;
        // This rung's cost predicted from the previous one's (budget.hpp): the
        // steps grow as 1/dt at a fixed step, and as rtol^(-1/(p+1)) for an
        // adaptive method of order p (its local error per step ~ h^(p+1));
        // a rung predicted over the budget ends the ladder before it runs.
        if (skip.empty() && last_cost > 0) {
          const double growth = info.adaptive ? std::pow(last_q / q, 1.0 / (info.order + 1)) : last_q / q;
          if (last_cost * growth > budget_s)
            skip = "not run: predicted " + fmt(last_cost * growth) + " s (the previous point's " + fmt(last_cost) +
                   " s x " + fmt(growth) + ") > budget " + fmt(budget_s) + " s";
        }
        if (!skip.empty()) {
          r.res.status = "skipped";
          r.res.message = skip;
        } else {
          r.res = wp::run_case(p, info.name, r.cfg);
          last_cost = wp::predicted_cost_s(info, nodes, r.res), last_q = q;
          if (q == ladder.front() && r.res.reps > 0) loosest[{p.name, info.name}] = {n, last_cost};
          if (info.adaptive && r.res.message.find("step_limit") != std::string::npos)
            skip = "not run: the previous (looser) tolerance hit the step limit";
        }
        exp::progress(kName, "  " + n_s + " " + p.name + " " + info.name + (info.adaptive ? " rtol " : " dt ") +
                                 fmt(q) + ": " + r.res.status +
                                 (r.res.status == "ok" ? " err " + fmt(r.res.err_final_l2) + " wall " +
                                                             fmt(r.res.wall_min) + " s"
                                                       : " " + r.res.message.substr(0, 100)));
        rows.push_back(r);
      }
    }
    for (auto& p : ps) probs.push_back({n, std::move(p)});
  }
  tn.write(out.path("nonlinearity.csv"));
  tp.write(out.path("problems.csv"));
  wp::write_runs(out.path("work_precision.csv"), rows, probs);
  const double smallest_claimed = wp::write_best_per_level(out.path("best_per_error_level.csv"), rows, probs);
  wp::write_cost_at_accuracy(out.path("cost_at_accuracy.csv"), rows, probs);

  // ---- invariants on the smallest grid (the full ladders) ------------------------------
  // order slopes on (a): fit over completed points whose error is > 100x the
  // floor; the fitted ladder sits where omega dt <= 0.4 for the kick's band,
  // so the next-order term shifts the slope by well under 0.3.
  const int n0 = grids.front();
  for (const auto& [name, order] : std::vector<std::pair<std::string, int>>{
           {"symplectic_euler", 1}, {"velocity_verlet", 2}, {"rk4", 4}}) {
    std::vector<double> x, y;
    for (const auto& r : rows)
      if (r.n == n0 && r.problem == "lattice" && r.integrator == name && r.res.status == "ok" &&
          r.res.err_final_l2 > 100 * lattice_floor_smallest && r.cfg.dt <= 0.2 + 1e-12)
        x.push_back(r.cfg.dt), y.push_back(r.res.err_final_l2);
    const double sl = x.size() >= 3 ? loglog_slope(x, y) : NAN;
    check(x.size() >= 3 && std::abs(sl - order) < 0.3,
          "(a) " + name + " error falls at its order " + std::to_string(order) + ": slope " + fmt(sl) + " over " +
              std::to_string(x.size()) + " dt (tolerance 0.3)");
  }
  for (const std::string name : {"cvode_bdf", "gsl_rk8pd", "arkode_erk_dormand_prince"}) {
    std::vector<double> e;
    for (const auto& r : rows)
      if (r.n == n0 && r.problem == "lattice" && r.integrator == name && r.res.status == "ok")
        e.push_back(r.res.err_final_l2);
    bool falls = e.size() >= 3;
    for (std::size_t k = 1; k < e.size(); ++k) falls = falls && e[k] < e[k - 1];
    // 4 decades of rtol must buy at least one decade of error
    check(falls && e.back() < 0.1 * e.front(), "(a) " + name + " error falls monotonically with tolerance (" +
                                                   (e.empty() ? "none" : fmt(e.front()) + " -> " + fmt(e.back())) + ")");
  }
  double max_floor = 0;
  for (const auto& g : probs) max_floor = std::max(max_floor, g.p.floor_rel_l2);
  check(std::isfinite(smallest_claimed) && max_floor < smallest_claimed,
        "every reference floor (max " + fmt(max_floor) + ") is below the smallest error claimed (" +
            fmt(smallest_claimed) + ")");

  nlohmann::json jp = nlohmann::json::array();
  for (const auto& g : probs)
    jp.push_back({{"grid_n", g.n}, {"name", g.p.name}, {"description", g.p.description}, {"reference", g.p.reference},
                  {"floor_rel_l2", g.p.floor_rel_l2}, {"floor_how", g.p.floor_how}, {"y_scale", g.p.y_scale}});
  exp::write_meta(a, out,
                  {{"checks", check.json()}, {"problems", jp}, {"grids", grids}, {"full", full},
                   {"subsets", jsub}, {"dt_ladder", dts}, {"rtol_ladder", rtols}, {"cost_levels", wp::kCostLevels},
                   {"atol", "rtol * y_scale (y_scale = kick amplitude: the peak of |y0|)"},
                   {"adaptive_dt_hint", 0.4}, {"max_steps", max_steps},
                   {"budget_s_per_point", "1 s (0.3 --quick) x max(1, nodes / 10000), on the cost predicted from the "
                                          "work counts (budget.hpp), never the wall time: a rung predicted over it "
                                          "ends the ladder"},
                   {"dense_jacobian_methods", with_dense ? "every problem of the smallest grid"
                                                         : "problem (a) of the smallest grid only (--with-dense: all its problems)"},
                   {"timing", "wall_s = driver time inside advance_to; up to 3 repetitions for runs under 0.25 s, "
                              "else 1; costs use the fastest (wall_s_min)"},
                   {"precision", "double"}, {"model", "spring_mass (full 3-D), diagonals, exact 1/l, stable stretch"}});
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main(kName, argc, argv, run); }
