// Part of the stability experiment: how far past the bound a damped trial
// still looks stable (docs/theory.md s.4, "How far past the limit a step still
// looks stable"). Past the bound only the modes beyond their own limit grow,
// the top one fastest; the driver trips when their modified energy reaches
// 100 x the start's (with damping the growing mode's H~ is positive and grows
// with it), at a recording event. reference/detector_lag.hpp predicts the
// first dt that trips within a trial's steps from the dense eigen-solve of
// the rest operator, every mode stepped by its exact 2 x 2 map (and, the
// closed form of the explanation, from the top mode alone). Per damped gamma
// of the sweep, three starts: the sweep's own (noise on every component), the
// same noise without its vertical component, and that at a tenth of the
// amplitude; the measured bracket against the prediction: detector_lag.csv.
#include <cmath>
#include <string>
#include <vector>

#include "experiments/stability/bracket.hpp"
#include "experiments/stability/sections.hpp"
#include "experiments/stability/trials.hpp"
#include "reference/detector_lag.hpp"
#include "reference/stability_bound.hpp"

namespace wavetank::stability {

namespace {

using exp::fmt;

struct Start {
  std::string name;
  Overrides set;
  // the derivation is for the linear lattice: without vertical motion the
  // un-pretensioned lattice's top (in-plane) mode is linear but for the
  // nonlinearity the tolerance bounds; with it, see below
  bool checked;
};

}  // namespace

void detector_lag(const exp::Args& a, exp::Output& out, exp::Checks& check, nlohmann::json& meta) {
  exp::progress(kName, "the detector's lag past the bound on damped rows: measured bracket against the prediction");
  const long steps = a.quick ? 800 : 1500;  // the sweep's trial (dt_max.cpp)
  // both brackets far narrower than any lag, so the comparison is the
  // prediction's, not the bisection's
  const double rel = 1e-7;
  const std::vector<double> gs = a.quick ? std::vector<double>{0.5, 2, 8} : std::vector<double>{0.05, 0.5, 2, 8};
  const std::vector<double> in_plane{1, 1, 0};
  const std::vector<Start> starts = {
      {"noise", {}, false},
      {"noise_in_plane", {{"disturbance.0.direction", in_plane}}, true},
      {"noise_in_plane_small", {{"disturbance.0.direction", in_plane}, {"disturbance.0.amplitude", 0.001}}, true}};
  exp::Table t({"start", "c", "m", "gamma", "beta", "steps_per_trial", "recording_every", "dt_bound_analytic",
                "dt_lo_stable", "dt_hi_not_stable", "lag_measured", "lag_predicted_modes", "lag_predicted_top",
                "top_radius_at_prediction", "top_share_modified", "trip_by", "trip_amplitude",
                "secant_shift_at_trip", "tolerance", "top_energy_end_at_lo", "measured_over_predicted", "checked", "within_tolerance"});
  bool all_within = true;
  double worst_excess = 0;  // the sweep's own start: the largest measured lag over the linear prediction
  for (const double gamma : gs)
    for (const Start& st : starts) {
      Overrides ov = {{"model.c", 7.0}, {"model.m", 4.0}, {"model.gamma", gamma}};
      ov.insert(ov.end(), st.set.begin(), st.set.end());
      const Scene sc = exp::own_scene(a, "probe.toml", ov);
      auto model = make_second_order_model<double>(sc);
      // the start as the driver sees it right after the disturbances
      AlignedVector<double> y(model->state_size(), 0.0);
      for (std::size_t q = 0; q < model->forcing().impulses.size(); ++q) model->apply_impulse(q, y.data());
      model->project(0.0, y.data());
      const TopModeStart top = top_mode_start(*model, y.data());
      const ModalStart modes = modal_start(*model, y.data());
      const double g = gamma / sc.params.m, bound = symplectic_euler_dt_bound(top.omega2, g);
      // the trial's recording interval (trials.cpp: ten series rows a trial)
      const Scene ts = trial_scene(sc, "symplectic_euler", bound, steps);
      const long every = std::lround(ts.record.series_dt / ts.time.dt);
      const double pred = predicted_trip_dt_modes(modes, g, every, steps, rel);
      const double pred_top = predicted_trip_dt(top, g, every, steps, rel);
      const TripPrediction tp = predict_trip(top, g, pred, every, steps);
      // the lattice's nonlinearity along the top mode at the largest
      // amplitude it reaches before the trip: an upper bound on how far it
      // moves the limit the growing mode sees (the mode is smaller before)
      const double amp = trip_amplitude(top, tp, pred);
      const double sigma = top_mode_secant_shift(*model, top, amp);
      // the two brackets (measured, predicted) are each rel wide
      const double tol = std::abs(limit_shift(sigma, top.omega2, g, pred)) + 2 * rel;
      const Bracket b = find_bracket([&](double dt) { return run_trial(sc, "symplectic_euler", dt, steps); },
                                     bound * (1 - 1e-3), bound * 1.1, 1.0 + 1e-3, rel);
      // the top mode's energy at the end of the trial at the stable end, over
      // the reference: grown (above its start share) yet below the trip
      AlignedVector<double> yl;
      double top_end = NAN;
      if (b.lo > 0 && run_trial(sc, "symplectic_euler", b.lo, steps, &yl).stable() && !yl.empty()) {
        const std::size_t nd = model->ndof();
        double q = 0, v = 0;
        for (std::size_t d = 0; d < nd; ++d) q += top.u[d] * yl[d], v += top.u[d] * yl[nd + d];
        top_end = 0.5 * top.mass * (v * v + top.omega2 * q * q) / top.e_ref;
      }
      const bool within = std::isfinite(pred) && b.lo > 0 && std::abs(b.lo / pred - 1) <= tol;
      if (st.checked) {
        all_within = all_within && within;
        check(within, "gamma " + fmt(gamma) + ", start " + st.name + ": the bracket's stable end " + fmt(b.lo) +
                          " lies within " + fmt(tol) + " (the top mode's nonlinearity at its trip amplitude) of the "
                          "predicted " + fmt(pred) + " (lag " + fmt(b.lo / bound - 1) + " against " +
                          fmt(pred / bound - 1) + ")");
      } else if (std::isfinite(pred)) {
        worst_excess = std::max(worst_excess, (b.lo / bound - 1) / (pred / bound - 1));
      }
      t.row().add(st.name).add(7.0).add(4.0).add(gamma).add(g * bound).add(steps).add(every).add(bound).add(b.lo)
          .add(b.hi).add(b.lo / bound - 1).add(pred / bound - 1).add(pred_top / bound - 1).add(tp.growth.radius)
          .add(tp.share_modified).add(tp.by_modified ? "modified_energy" : "plain_energy").add(amp).add(sigma)
          .add(tol).add(top_end).add((b.lo / bound - 1) / (pred / bound - 1)).add(st.checked ? "yes" : "no")
          .add(within ? "yes" : "no");
      exp::progress(kName, "  gamma " + fmt(gamma) + ", " + st.name + ": lag " + fmt(b.lo / bound - 1) +
                               ", predicted " + fmt(pred / bound - 1) + " (top mode alone " +
                               fmt(pred_top / bound - 1) + ")");
    }
  t.write(out.path("detector_lag.csv"));
  meta["detector_lag"] = {
      {"linear_starts_within_tolerance", all_within},
      {"noise_start_largest_lag_over_prediction", worst_excess},
      {"what_is_unexplained",
       "with the vertical noise on the un-pretensioned lattice the top mode stops growing at a finite amplitude "
       "below the detector's factor (its cause is identified: it needs the vertical motion; its size is not "
       "derived), so the sweep's own start lags past the linear prediction; without the vertical component the "
       "prediction holds (docs/theory.md s.4)"}};
}

}  // namespace wavetank::stability
