// Part of the stability experiment: why the long undamped run just below the
// linear bound can still blow up. The bound (reference/stability_bound) is
// exact for the lattice linearised about REST; a moving state is not at rest,
// so the top mode's stiffness about it is modulated, by a relative eps that
// grows with the amplitude. At dt = f x the bound the top mode sits at
// theta^2 = 4 f^2, and its step map x_{n+1} - 2 x_n + x_{n-1} = -theta^2 (1 +
// eps_n) x_n, written x_n = (-1)^n y_n, is a SLOW oscillator
//   y_{n+1} - 2 y_n + y_{n-1} = -(4 - theta^2 (1 + eps_n)) y_n
// whose stiffness is the margin 4 - theta^2 (relative margin 1/f^2 - 1 in
// omega^2) and whose modulation is eps amplified by theta^2 / (4 - theta^2):
// near the limit even an eps far below the margin drives a parametric
// resonance, at a rate that grows with eps and with the closeness to the
// limit (docs/theory.md s.4). Measured per noise amplitude along the run:
// the top rest mode's Rayleigh quotient about the current state (its relative
// stiffness shift eps: mean, extremes, and its swing over the margin), the
// exact omega_max^2 of the lattice linearised about sampled states (dense
// solve), and the run's outcome: near_limit_cause.csv.
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "experiments/stability/sections.hpp"
#include "integrators/registry.hpp"
#include "reference/stability_bound.hpp"
#include "run/driver.hpp"

namespace wavetank::stability {

namespace {

using exp::fmt;

}  // namespace

void near_limit_cause(const exp::Args& a, exp::Output& out, exp::Checks& check, nlohmann::json& meta) {
  exp::progress(kName, "why a long undamped run just below the bound blows up: stiffness about the moving state");
  const long steps = 20000;  // the full run's horizon, where the blow-up was seen (cheap on 16 x 16)
  const long kEarly = 1000;
  const long first_dense = 250, last_dense = a.quick ? 4000 : steps;  // dense solves at 250, 500, 1000, ...
  const Scene base = exp::own_scene(a, "probe.toml", {{"model.gamma", 0.0}, {"model.s", 0.9}});
  auto model = make_second_order_model<double>(base);
  const double w2 = omega_max_squared(*model);
  const double bound = symplectic_euler_dt_bound(w2, 0.0);
  const std::vector<double> u = top_rest_mode(*model);
  const std::size_t nd = model->ndof();
  exp::Table t({"amplitude", "dt_over_bound", "margin_omega2", "status", "steps", "message", "samples",
                "top_mode_shift_mean", "top_mode_shift_min_early", "top_mode_shift_max_early", "swing_over_margin",
                "omega2_max_shift", "dense_samples"});
  struct Row {
    double amp, f, swing_over_margin;
    bool completed;
  };
  std::vector<Row> rows;
  for (const double f : {0.999, 0.99, 0.95})
    for (const double amp : {0.01, 0.003, 0.001, 0.0001}) {
      if (f < 0.999 && amp < 0.01) continue;  // the lower steps: the largest amplitude only
      Scene sc = base;
      sc.disturbances.at(0).amplitude = amp;
      sc.time.dt = f * bound;
      sc.time.t_end = sc.time.dt * steps;
      sc.record.series_dt = 10 * sc.time.dt;
      auto m = make_second_order_model<double>(sc);
      auto in = make_integrator<double>("symplectic_euler");
      AlignedVector<double> ju(nd);
      double sum = 0, mx = -INFINITY, mn = INFINITY, dense_max = -INFINITY;
      long n = 0, nd_samples = 0, next_dense = first_dense;
      CallbackObserver<double> obs([&](const Sample<double>& s) {
        // the top rest mode's stiffness about the current state: -u . (d a / d x) u
        m->accel_jac_vec(s.y, u.data(), ju.data());
        double q = 0;
        for (std::size_t d = 0; d < nd; ++d) q -= u[d] * ju[d];
        const double shift = q / w2 - 1;
        sum += shift;
        // the extremes over the first kEarly steps: the modulation the start
        // imposes, before any growing mode adds its own
        if (s.step <= kEarly) mx = std::max(mx, shift), mn = std::min(mn, shift);
        ++n;
        if (s.step >= next_dense && s.step <= last_dense) {
          dense_max = std::max(dense_max, omega_max_squared(*m, s.y) / w2 - 1);
          ++nd_samples;
          next_dense *= 2;
        }
        return true;
      });
      const RunReport rep = run_observed<double>(sc, *m, *in, integrator_config(sc), &obs);
      const double mean = n > 0 ? sum / n : NAN, margin = 1 / (f * f) - 1;
      const double swing = std::max(std::abs(mx), std::abs(mn)) / margin;
      const bool done = rep.status == RunStatus::completed;
      t.row().add(amp).add(f).add(margin).add(to_string(rep.status)).add(rep.steps).add(rep.message).add(n)
          .add(mean).add(mn).add(mx).add(swing).add(nd_samples > 0 ? dense_max : NAN).add(nd_samples);
      rows.push_back({amp, f, swing, done});
      exp::progress(kName, "  amplitude " + fmt(amp) + " at " + fmt(f) + " x bound: " + to_string(rep.status) +
                               " after " + std::to_string(rep.steps) + " steps, top-mode stiffness shift mean " +
                               fmt(mean) + " range [" + fmt(mn) + ", " + fmt(mx) + "], over the margin " + fmt(swing) +
                               ", omega_max^2 shift max " +
                               fmt(nd_samples > 0 ? dense_max : NAN) + " (margin " + fmt(1 / (f * f) - 1) + ")");
    }
  t.write(out.path("near_limit_cause.csv"));
  meta["near_limit_cause"] = "near_limit_cause.csv: noise amplitude against the top rest mode's stiffness about the "
                             "moving state (shift relative to the rest omega_max^2), against the margin 1/f^2 - 1";
  // The findings the README states: the modulation grows with the amplitude,
  // and the smallest amplitude's run, whose modulation is a small fraction of
  // the margin, completes at 0.999 of the bound.
  const Row& big = rows.front();
  const Row* small = nullptr;
  for (const Row& r : rows)
    if (r.f == 0.999) small = &r;
  check(small && small->completed, "undamped, pre-tensioned, noise amplitude " + fmt(small ? small->amp : NAN) +
                                       ": 0.999 of the bound completes " + std::to_string(steps) + " steps");
  check(small && small->swing_over_margin < big.swing_over_margin,
        "the top mode's stiffness modulation about the moving state shrinks with the amplitude");
}

}  // namespace wavetank::stability
