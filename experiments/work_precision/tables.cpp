// Tables of the work-precision sweep (tables.hpp).
#include "experiments/work_precision/tables.hpp"

#include <cmath>

#include "experiments/work_precision/accuracy.hpp"
#include "experiments/work_precision/budget.hpp"

namespace wavetank::wp {

namespace {

const Problem& find(const std::vector<GridProblem>& probs, int n, const std::string& name) {
  for (const auto& g : probs)
    if (g.n == n && g.p.name == name) return g.p;
  throw std::logic_error("work_precision: no problem " + name + " at " + std::to_string(n));
}

std::string setting(const Row& r) {
  return r.info->adaptive ? "rtol " + exp::fmt(r.cfg.rtol) : "dt " + exp::fmt(r.cfg.dt);
}

}  // namespace

std::string family(const IntegratorInfo& i) {
  if (i.library == "wavetank") return "own";
  if (i.library == "gsl") return "GSL";
  if (i.name.rfind("cvode", 0) == 0) return "CVODE";
  if (i.name.rfind("arkode", 0) == 0) return "ARKODE";
  return i.library;
}

void write_runs(const std::string& path, const std::vector<Row>& rows, const std::vector<GridProblem>& probs) {
  exp::Table t({"grid_n", "nodes", "problem", "integrator", "library", "family", "method_set", "order", "implicit",
                "adaptive", "symplectic", "dt", "rtol", "atol", "precision", "status", "message", "steps",
                "rhs_evals", "jac_evals", "jv_evals", "rejected", "reps", "wall_s_min", "wall_s_median", "wall_s_max",
                "wall_per_simulated_s", "predicted_cost_s", "err_final_rel_l2", "err_final_max_rel", "err_time_max_rel_l2",
                "phase_lag_t", "phase_error_rel", "residual_after_shift_rel_l2", "reference",
                "reference_floor_rel_l2", "paper_setting"});
  for (const auto& r : rows) {
    const Problem& p = find(probs, r.n, r.problem);
    const bool okr = r.res.status == "ok";
    const double T = p.scene.time.t_end;
    const bool paper = r.integrator == "symplectic_euler" && std::abs(r.cfg.dt - 0.4) < 1e-12;
    const bool timed = r.res.reps > 0;
    t.row().add(r.n).add(static_cast<long>(p.scene.params.nodes())).add(r.problem).add(r.integrator)
        .add(r.info->library).add(family(*r.info)).add(r.method_set).add(r.info->order)
        .add(r.info->implicit ? "yes" : "no").add(r.info->adaptive ? "yes" : "no")
        .add(r.info->symplectic ? "yes" : "no").add(r.info->adaptive ? NAN : r.cfg.dt)
        .add(r.info->adaptive ? r.cfg.rtol : NAN).add(r.info->adaptive ? r.cfg.atol : NAN).add("double")
        .add(r.res.status).add(r.res.message).add(r.res.steps).add(r.res.rhs).add(r.res.jac).add(r.res.jv)
        .add(r.res.rejected).add(r.res.reps).add(timed ? r.res.wall_min : NAN).add(timed ? r.res.wall_med : NAN)
        .add(timed ? r.res.wall_max : NAN).add(timed ? r.res.wall_min / T : NAN)
        .add(timed ? predicted_cost_s(*r.info, static_cast<long>(p.scene.params.nodes()), r.res) : NAN)
        .add(okr ? r.res.err_final_l2 : NAN).add(okr ? r.res.err_final_max : NAN)
        .add(okr ? r.res.err_time_max : NAN).add(okr ? r.res.phase_lag_t : NAN)
        .add(okr ? std::abs(r.res.phase_lag_t) / T : NAN).add(okr ? r.res.residual_after_shift : NAN)
        .add(p.reference).add(p.floor_rel_l2).add(paper ? "yes" : "no");
  }
  t.write(path);
}

double write_best_per_level(const std::string& path, const std::vector<Row>& rows,
                            const std::vector<GridProblem>& probs) {
  exp::Table tb({"grid_n", "problem", "error_target_rel_l2", "by", "status", "integrator", "library", "dt", "rtol",
                 "err_final_rel_l2", "wall_s_min", "rhs_evals", "reference_floor_rel_l2"});
  double smallest_claimed = INFINITY;
  for (const auto& g : probs) {
    for (double target : {1e-2, 1e-4, 1e-6, 1e-8}) {
      for (const std::string by : {"wall_s_min", "rhs_evals"}) {
        const Row* best = nullptr;
        auto cost = [&](const Row& r) { return by == "rhs_evals" ? double(r.res.rhs) : r.res.wall_min; };
        for (const auto& r : rows)
          if (r.n == g.n && r.problem == g.p.name && r.res.status == "ok" && r.res.err_final_l2 <= target &&
              (!best || cost(r) < cost(*best)))
            best = &r;
        // a target within 10x of the reference's own error is not resolvable
        const std::string st =
            g.p.floor_rel_l2 > 0.1 * target ? "below_reference_floor" : best ? "found" : "none_reached";
        tb.row().add(g.n).add(g.p.name).add(target).add(by).add(st);
        if (st == "found") {
          smallest_claimed = std::min(smallest_claimed, target);
          tb.add(best->integrator).add(best->info->library).add(best->info->adaptive ? NAN : best->cfg.dt)
              .add(best->info->adaptive ? best->cfg.rtol : NAN).add(best->res.err_final_l2).add(best->res.wall_min)
              .add(best->res.rhs).add(g.p.floor_rel_l2);
        } else {
          tb.add("").add("").add(NAN).add(NAN).add(NAN).add(NAN).add(NAN).add(g.p.floor_rel_l2);
        }
      }
    }
  }
  tb.write(path);
  return smallest_claimed;
}

void write_cost_at_accuracy(const std::string& path, const std::vector<Row>& rows,
                            const std::vector<GridProblem>& probs) {
  exp::Table t({"grid_n", "problem", "integrator", "family", "method_set", "error_level", "error_measure",
                "reference", "reference_floor_rel_l2", "status", "wall_s", "wall_per_simulated_s", "rhs_evals",
                "between", "runs_on_curve", "timing"});
  for (const auto& g : probs) {
    // methods in registry order, each once per grid and problem
    std::vector<std::string> names;
    for (const auto& r : rows)
      if (r.n == g.n && r.problem == g.p.name && (names.empty() || names.back() != r.integrator))
        names.push_back(r.integrator);
    for (const auto& name : names) {
      std::vector<CurvePoint> curve;  // completed runs, loosest first (the ladder's order)
      const Row* any = nullptr;
      for (const auto& r : rows) {
        if (r.n != g.n || r.problem != g.p.name || r.integrator != name) continue;
        any = &r;
        if (r.res.status == "ok")
          curve.push_back({r.res.err_final_l2, r.res.wall_min, static_cast<double>(r.res.rhs), setting(r)});
      }
      for (double level : kCostLevels) {
        LevelCost c = cost_at_level(curve, level);
        // a level within 10x of the reference's own error is not measurable
        if (g.p.floor_rel_l2 > 0.1 * level) c = {"below_reference_floor", NAN, NAN, ""};
        if (curve.empty()) c.status = "no_completed_run";
        t.row().add(g.n).add(g.p.name).add(name).add(family(*any->info)).add(any->method_set).add(level)
            .add("err_final_rel_l2: ||z(T) - z_ref(T)|| / ||z_ref(T)|| over all node heights")
            .add(g.p.reference).add(g.p.floor_rel_l2).add(c.status).add(c.wall).add(c.wall / g.p.scene.time.t_end)
            .add(c.rhs).add(c.between).add(static_cast<long>(curve.size()))
            .add("wall time inside advance_to, fastest of the run's repetitions");
      }
    }
  }
  t.write(path);
}

}  // namespace wavetank::wp
