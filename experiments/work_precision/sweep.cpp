// Running and scoring one work-precision case (sweep.hpp).
#include "experiments/work_precision/sweep.hpp"

#include <algorithm>
#include <cmath>

#include "integrators/registry.hpp"
#include "run/driver.hpp"

namespace wavetank::wp {

namespace {

// tau minimising ||z - z_ref(T - tau)||: scan [-2, 2] then golden section
// around the best scan point (the misfit is smooth in tau).
void best_shift(const Problem& p, const std::vector<double>& z, double* tau_out, double* res_out) {
  const double T = p.scene.time.t_end;
  const std::size_t n = z.size();
  std::vector<double> zr(n), vz(n);
  auto misfit = [&](double tau) {
    p.exact->state_at(T - tau, zr.data(), vz.data());
    return rel_l2(z, zr);
  };
  const double h = 0.02;
  double best = 0, fb = misfit(0);
  for (double tau = -2; tau <= 2 + 1e-12; tau += h) {
    const double f = misfit(tau);
    if (f < fb) fb = f, best = tau;
  }
  double a = best - h, b = best + h;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double c = b - g * (b - a), d = a + g * (b - a), fc = misfit(c), fd = misfit(d);
  for (int it = 0; it < 60; ++it) {
    if (fc < fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = misfit(c);
    else a = c, c = d, fc = fd, d = a + g * (b - a), fd = misfit(d);
  }
  *tau_out = 0.5 * (a + b);
  *res_out = misfit(*tau_out);
}

}  // namespace

CaseResult run_case(const Problem& p, const std::string& integrator, const CaseConfig& c) {
  CaseResult r;
  Scene sc = p.scene;
  sc.time.integrator = integrator;
  IntegratorConfig cfg;
  cfg.dt = c.dt;
  cfg.rtol = c.rtol;
  cfg.atol = c.atol;
  cfg.max_steps = c.max_steps;
  cfg.options = sc.integrator_options;  // the scene's [integrator] keys
  std::vector<double> walls;
  SnapshotHeights<double> snaps;
  for (int rep = 0; rep < c.max_reps; ++rep) {
    try {
      auto model = make_model<double>(sc);
      auto in = make_integrator<double>(integrator);
      snaps.times.clear();
      snaps.heights.clear();
      const RunReport rr = run_observed<double>(sc, *model, *in, cfg, &snaps);
      if (rr.status != RunStatus::completed) {
        r.status = rr.status == RunStatus::unstable ? "unstable" : "failed";
        r.message = rr.message;
      }
      r.steps = rr.stats.steps;
      r.rhs = rr.stats.rhs_evals;
      r.jac = rr.stats.jac_evals;
      r.jv = rr.stats.jv_evals;
      r.rejected = rr.stats.rejected;
      walls.push_back(rr.wall_step_s);
      if (r.status != "ok" || rr.wall_step_s > c.reps_below_s) break;
    } catch (const std::exception& e) {
      r.status = "failed";
      r.message = e.what();
      break;
    }
  }
  r.reps = static_cast<int>(walls.size());
  if (!walls.empty()) {
    std::sort(walls.begin(), walls.end());
    r.wall_min = walls.front();
    r.wall_max = walls.back();
    r.wall_med = walls[walls.size() / 2];
  }
  if (r.status != "ok") return r;
  if (snaps.heights.size() != p.ref_z.size()) {
    r.status = "failed";
    r.message = "got " + std::to_string(snaps.heights.size()) + " snapshots, expected " + std::to_string(p.ref_z.size());
    return r;
  }
  r.err_final_l2 = rel_l2(snaps.heights.back(), p.ref_z.back());
  r.err_final_max = rel_max(snaps.heights.back(), p.ref_z.back());
  for (std::size_t k = 0; k < snaps.heights.size(); ++k) r.err_time_max = std::max(r.err_time_max, rel_l2(snaps.heights[k], p.ref_z[k]));
  if (!std::isfinite(r.err_final_l2) || !std::isfinite(r.err_time_max)) {
    r.status = "unstable";
    r.message = "non-finite heights at a snapshot";
    return r;
  }
  if (p.exact) best_shift(p, snaps.heights.back(), &r.phase_lag_t, &r.residual_after_shift);
  else r.phase_lag_t = r.residual_after_shift = NAN;
  return r;
}

}  // namespace wavetank::wp
