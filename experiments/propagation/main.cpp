// propagation: circular waves from a central Gaussian velocity kick.
// Front (outermost node above 10% of the grid's max |height|, front.hpp)
// along an axis and a diagonal against time; its speed (least-squares slope
// over radii [r_lo, r_stop], the run stops when the front reaches r_stop,
// before any wall). Groups of cases:
//   isotropy   axis vs diagonal, diagonals on/off, s = 1 and s = 0.9;
//   amplitude  s = 1 (no linear vertical stiffness, docs/theory.md s.1): speed
//              against amplitude, with Table 1 damping and without; a
//              velocity kick A scales u ~ sqrt(A), t ~ 1/sqrt(A) in the
//              cubic limit, so undamped speed ~ A^(1/2);
//   pretension s < 1, tiny amplitude, beside c0 = h sqrt(3 c (1-s) / m) and
//              the max group velocity (reference/dispersion.hpp);
//   inv_sqrt   s = 1, tiny amplitude: exact 1/l against the paper's fast 1/l
//              with the paper's stretch c (1 - L/l) (hidden pre-tension).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "experiments/common/session.hpp"
#include "experiments/common/fit.hpp"
#include "experiments/propagation/fronts.hpp"
#include "io/npy.hpp"
#include "reference/dispersion.hpp"

using namespace wavetank;
using namespace wavetank::propagation;

namespace {

const char* kAbout = "front speed of circular waves: isotropy, amplitude (s = 1), pre-tension (s < 1) beside linear "
                     "theory, exact vs fast 1/l; symplectic Euler, dt = 0.4";  // --help

std::vector<Case> make_cases(bool quick) {
  std::vector<Case> cs;
  // isotropy: axis vs diagonal, with and without diagonal springs
  for (bool d : {true, false}) {
    const std::string tag = d ? "diag_on" : "diag_off";
    cs.push_back({"isotropy", "s1_a1_" + tag, 1.0, 1.0, 0.05, d, "exact", "stable", "double", 300, d});
    cs.push_back({"isotropy", "s0.9_" + tag, 0.9, 1e-3, 0.05, d, "exact", "stable", "double", 300, d});
  }
  // s = 1: speed against amplitude, Table 1 damping and undamped
  const std::vector<double> amps = quick ? std::vector<double>{0.5, 1, 2} : std::vector<double>{0.1, 0.2, 0.5, 1, 2, 4};
  for (double g : {0.05, 0.0})
    for (double a : amps) {
      std::ostringstream nm;
      nm << "s1_g" << g << "_a" << a;
      cs.push_back({"amplitude", nm.str(), 1.0, a, g, true, "exact", "stable", "double", quick ? 120.0 : 600.0});
    }
  // s < 1: speed against pre-tension at tiny amplitude
  const std::vector<double> ss =
      quick ? std::vector<double>{0.9, 0.7} : std::vector<double>{0.99, 0.97, 0.95, 0.9, 0.8, 0.7, 0.5};
  for (double s : ss) {
    std::ostringstream nm;
    nm << "s" << s;
    cs.push_back({"pretension", nm.str(), s, 1e-3, 0.05, true, "exact", "stable", "double", 400});
  }
  // 1/l: exact against the paper's fast inverse square root, s = 1, tiny amplitude
  // (undamped, so the hidden c0 is measured without the damping's slowing of the
  // slow long waves, gamma / 2m = 0.006 against omega ~ 0.03; the Table 1 damping as one more row)
  const double tm = quick ? 300 : 500;
  cs.push_back({"inv_sqrt", "exact_stable", 1.0, 1e-3, 0.0, true, "exact", "stable", "double", tm});
  cs.push_back({"inv_sqrt", "fast_paper_double", 1.0, 1e-3, 0.0, true, "fast", "paper", "double", tm, true});
  if (!quick) {
    cs.push_back({"inv_sqrt", "exact_paper", 1.0, 1e-3, 0.0, true, "exact", "paper", "double", tm});
    cs.push_back({"inv_sqrt", "fast_stable_double", 1.0, 1e-3, 0.0, true, "fast", "stable", "double", tm});
    cs.push_back({"inv_sqrt", "fast_paper_float", 1.0, 1e-3, 0.0, true, "fast", "paper", "float", tm});
    cs.push_back({"inv_sqrt", "fast_paper_double_g0.05", 1.0, 1e-3, 0.05, true, "fast", "paper", "double", tm});
  }
  return cs;
}

int run(int argc, char** argv) {
  exp::Session session(argc, argv, kName, kAbout, /*print_passes=*/true);
  auto& [a, out, check] = session;
  const Setup S = a.quick ? Setup{.n = 61, .r_lo = 8, .r_stop = 22} : Setup{};
  const auto cases = make_cases(a.quick);
  exp::Table fronts({"case", "t", "r_axis", "r_diag", "max_abs_height", "r_axis_thr0.05", "r_axis_thr0.2",
                     "r_axis_thr0.5", "r_crest_axis", "min_height"});
  // every front measure's speed over the same fit band (threshold sensitivity, the crest)
  exp::Table measures({"group", "case", "s", "amplitude", "gamma", "measure", "threshold_of_max", "n_fit",
                       "speed_axis", "speed_axis_se", "c0_theory", "speed_over_c0"});
  exp::Table summary({"group", "case", "s", "diagonals", "amplitude", "gamma", "inv_sqrt", "stretch", "precision",
                      "integrator", "dt", "grid", "status", "message", "t_stop", "steps", "n_fit_axis",
                      "speed_axis", "speed_axis_se", "intercept_axis", "rms_axis", "n_fit_diag", "speed_diag",
                      "speed_diag_se", "intercept_diag", "rms_diag", "final_r_axis", "s_eff_side", "s_eff_diag",
                      "c0_theory", "vg_max_axis_theory", "vg_max_diag_theory", "vg_max_theory",
                      "vg_band_axis_theory", "s_equivalent_measured", "speed_axis_exact", "speed_diag_exact",
                      "speed_axis_rel_diff_exact", "rms_front_diff_axis_exact", "se_group_speed_shift"});
  exp::Table fronts_exact({"case", "t", "r_axis", "r_diag", "max_abs_height"});
  exp::Table snaps({"case", "frame", "t"});
  struct Row {
    Case c;
    CaseResult r;
    LatticeDispersion L;
  };
  std::vector<Row> rows;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    exp::progress(kName, "case " + std::to_string(k + 1) + "/" + std::to_string(cases.size()) + ": " + c.group +
                             " " + c.name);
    const Scene sc = case_scene(a, S, c);
    CaseResult r = run_case(sc, S, c);
    const LatticeDispersion L = !sc.params.paper_stretch ? lattice_dispersion(sc.params)
                              : c.precision == "float" ? lattice_dispersion_paper_stretch<float>(sc.params)
                                                       : lattice_dispersion_paper_stretch<double>(sc.params);
    const double seff_side = sc.params.paper_stretch ? (c.precision == "float"
                                                            ? effective_s<float>(sc.params, 1.0)
                                                            : effective_s<double>(sc.params, 1.0))
                                                     : c.s;
    const double seff_diag = sc.params.paper_stretch
                                 ? (c.precision == "float" ? effective_s<float>(sc.params, std::sqrt(2.0))
                                                           : effective_s<double>(sc.params, std::sqrt(2.0)))
                                 : c.s;
    for (const auto& q : r.samples) {
      auto& fr = fronts.row().add(c.name).add(q.t).add(q.r_axis).add(q.r_diag).add(q.max_abs);
      for (double v : q.r_axis_thr) fr.add(v);
      fr.add(q.r_crest).add(q.min_z);
    }
    const double c0 = L.c0();
    for (int mk = -1; mk <= static_cast<int>(kOtherThresholds.size()); ++mk) {
      const auto f = fit_measure(r.samples, mk, S);
      const bool crest = mk == static_cast<int>(kOtherThresholds.size());
      const double thr_of = mk == -1 ? S.threshold : crest ? NAN : kOtherThresholds[mk];
      measures.row().add(c.group).add(c.name).add(c.s).add(c.amp).add(c.gamma)
          .add(crest ? "crest" : "threshold").add(thr_of).add(static_cast<long>(f.n))
          .add(f.ok() ? f.slope : NAN).add(f.ok() ? f.slope_se : NAN).add(c0)
          .add(f.ok() && c0 > 0 ? f.slope / c0 : NAN);
    }
    // group speed at k sigma = 2 along the axis: the e^-2 point of the kick's spectrum
    double vbx = 0, vby = 0;
    L.group_velocity(2.0 / S.sigma, 0.0, vbx, vby);
    std::string status = r.run.status, msg = r.run.message;
    if (status == "completed" && !r.axis.ok()) {
      status = "front_not_resolved";
      std::ostringstream m;
      m << "fewer than 3 samples with front radius in [" << S.r_lo << ", " << S.r_stop << "] by t = " << r.run.t_stop;
      msg = m.str();
    }
    const double final_r = r.samples.empty() ? NAN : r.samples.back().r_axis;
    // pre-tensioned cases: the exact linear lattice's front at the same times, fitted the same way
    exp::LineFit ex_axis, ex_diag;
    double rms_diff = NAN, se_shift = NAN;
    if (c.group == "pretension" && status == "completed") {
      const auto ex = reference_fronts(sc, S, r.samples);
      for (const auto& q : ex) fronts_exact.row().add(c.name).add(q.t).add(q.r_axis).add(q.r_diag).add(q.max_abs);
      ex_axis = fit_front(ex, false, S);
      ex_diag = fit_front(ex, true, S);
      double ss = 0;
      long m = 0;
      for (std::size_t i = 0; i < ex.size(); ++i)
        if (std::isfinite(ex[i].r_axis) && std::isfinite(r.samples[i].r_axis) && ex[i].r_axis >= S.r_lo) {
          ss += std::pow(r.samples[i].r_axis - ex[i].r_axis, 2);
          ++m;
        }
      rms_diff = m > 0 ? std::sqrt(ss / m) : NAN;
      // symplectic Euler's Omega = 2 asin(omega dt/2)/dt has dOmega/domega = 1/sqrt(1 - (omega dt/2)^2):
      // its group speed runs that much fast, evaluated at the kick's band edge k sigma = 2 on the axis
      const double wb = L.omega(2.0 / S.sigma, 0.0) * sc.time.dt;
      se_shift = 1 / std::sqrt(1 - 0.25 * wb * wb) - 1;
    }
    summary.row()
        .add(c.group).add(c.name).add(c.s).add(c.diag ? "on" : "off").add(c.amp).add(c.gamma).add(c.inv_sqrt)
        .add(c.stretch).add(c.precision).add(sc.time.integrator).add(sc.time.dt)
        .add(std::to_string(S.n) + "x" + std::to_string(S.n)).add(status).add(msg).add(r.run.t_stop)
        .add(r.run.steps).add(static_cast<long>(r.axis.n)).add(r.axis.slope).add(r.axis.slope_se)
        .add(r.axis.intercept).add(r.axis.rms).add(static_cast<long>(r.diag.n)).add(r.diag.slope)
        .add(r.diag.slope_se).add(r.diag.intercept).add(r.diag.rms).add(final_r).add(seff_side).add(seff_diag)
        .add(c0).add(L.max_group_speed_along(1, 0)).add(L.max_group_speed_along(M_SQRT1_2, M_SQRT1_2))
        .add(L.max_group_speed(a.quick ? 100 : 400)).add(std::hypot(vbx, vby))
        .add(r.axis.ok() ? equivalent_s(sc.params, r.axis.slope) : NAN).add(ex_axis.slope).add(ex_diag.slope)
        .add(r.axis.ok() && ex_axis.ok() ? r.axis.slope / ex_axis.slope - 1 : NAN).add(rms_diff).add(se_shift);
    if (c.group == "pretension") {
      // Same front definition and fit on both sides, so only the scheme differs (the A = 1e-3 cubic terms
      // are ~1e-6): the speeds agree within symplectic Euler's group-speed shift at the band edge, plus 1 %
      // for the fit through a front that moves by node-interpolated steps.
      const double dd = r.axis.ok() && ex_axis.ok() ? r.axis.slope / ex_axis.slope - 1 : NAN;
      std::ostringstream what;
      what << c.name << ": axis front speed vs exact linear lattice - 1 = " << dd << ", |.| < " << se_shift + 0.01;
      check(std::isfinite(dd) && std::abs(dd) < se_shift + 0.01, what.str());
    }
    if (!r.frames.empty()) {
      std::vector<double> flat;
      for (std::size_t f = 0; f < r.frames.size(); ++f) {
        flat.insert(flat.end(), r.frames[f].begin(), r.frames[f].end());
        snaps.row().add(c.name).add(static_cast<long>(f)).add(r.frame_t[f]);
      }
      write_npy(out.path("snapshots_" + c.name + ".npy"),
                {r.frames.size(), static_cast<std::size_t>(S.n), static_cast<std::size_t>(S.n)}, flat.data());
    }
    rows.push_back({c, std::move(r), L});
    rows.back().c.group = c.group;
    if (status != "completed") rows.back().r.axis = exp::LineFit{};  // never used as a speed
  }
  fronts.write(out.path("fronts.csv"));
  measures.write(out.path("front_measures.csv"));
  fronts_exact.write(out.path("fronts_exact.csv"));
  summary.write(out.path("summary.csv"));
  snaps.write(out.path("snapshots.csv"));

  // power law speed ~ A^p for s = 1 (log-log least squares over resolved amplitudes)
  exp::Table law({"gamma", "n_amplitudes", "exponent_p", "exponent_se", "prefactor", "rms_log"});
  nlohmann::json laws = nlohmann::json::object();
  for (double g : {0.05, 0.0}) {
    std::vector<double> la, lv;
    for (const auto& w : rows)
      if (w.c.group == "amplitude" && w.c.gamma == g && w.r.axis.ok() && w.r.axis.slope > 0) {
        la.push_back(std::log(w.c.amp));
        lv.push_back(std::log(w.r.axis.slope));
      }
    const auto f = exp::fit_line(la, lv);
    law.row().add(g).add(static_cast<long>(f.n)).add(f.slope).add(f.slope_se).add(std::exp(f.intercept)).add(f.rms);
    laws[g == 0 ? "undamped" : "table1"] = {{"p", f.slope}, {"n", f.n}};
    if (g == 0.0)  // cubic-limit scaling (header): p = 1/2; tolerance 0.1 covers the finite-amplitude
                   // corrections of the largest kicks (slopes ~ 1, the expansion's small parameter)
      check(f.ok() && std::abs(f.slope - 0.5) < 0.1, "undamped s = 1 front speed ~ A^p with p = 0.5 +- 0.1");
  }
  law.write(out.path("amplitude_law.csv"));

  // ---- invariants -----------------------------------------------------------
  for (double g : {0.05, 0.0}) {
    std::vector<double> v;
    bool all = true;
    for (const auto& w : rows)
      if (w.c.group == "amplitude" && w.c.gamma == g) {
        if (w.r.axis.ok()) v.push_back(w.r.axis.slope);
        else all = false;
      }
    bool incr = v.size() >= 2;
    for (std::size_t k = 1; k < v.size(); ++k) incr = incr && v[k] > v[k - 1];
    std::ostringstream what;
    what << "s = 1, gamma = " << g << ": front speed increases with amplitude (" << v.size() << " resolved"
         << (all ? "" : ", some unresolved") << ")";
    check(incr, what.str());
  }
  for (const auto& w : rows) {
    if (w.c.group == "pretension" ||
        (w.c.group == "inv_sqrt" && w.c.inv_sqrt == "fast" && w.c.stretch == "paper" && w.c.gamma == 0)) {
      // The 10% front is carried by the kick's wavenumbers, |k| sigma <~ 2 (spectrum exp(-k^2 sigma^2/2)
      // at e^-2): its speed lies between the group speed there and c0 (= max group speed), with a 3%
      // margin for the straight-line fit through the t^(1/3) Airy widening of the leading edge.
      double vbx, vby;
      w.L.group_velocity(2.0 / S.sigma, 0.0, vbx, vby);
      const double c0 = w.L.c0(), lo = std::hypot(vbx, vby) / c0 - 0.03, hi = 1.03, r = w.r.axis.slope / c0;
      std::ostringstream what;
      what << w.c.name << ": axis front speed / c0 = " << r << " in [" << lo << ", " << hi << "]";
      check(w.r.axis.ok() && r >= lo && r <= hi, what.str());
    }
    if (w.c.diag && w.c.s < 1 && (w.c.group == "isotropy" || w.c.group == "pretension") && w.r.axis.ok()) {
      // diagonals on, s < 1: long waves are isotropic (omega^2 ~ 3 c (1-s) |k|^2 / m); the band
      // |k| sigma <~ 2 of the kick differs by the lattice anisotropy, a few %: 5% allowed. (s = 1 has
      // no linear theory to promise isotropy: its anisotropy is measured and reported, not checked.)
      const double d = std::abs(w.r.diag.slope / w.r.axis.slope - 1);
      std::ostringstream what;
      what << w.c.name << ": diagonal / axis front speed - 1 = " << d << " < 0.05";
      check(w.r.diag.ok() && d < 0.05, what.str());
    }
  }
  {  // hidden pre-tension: at A = 1e-3 the s = 1 front barely leaves the kick (speed ~ 0.2 A^(1/2)
     // ~ 0.007, undamped law above) while the fast-1/l lattice carries it at c0 ~ 0.06: 9x the
     // distance predicted, at least 3x required
    double r_exact = NAN, r_fast = NAN;
    for (const auto& w : rows) {
      if (w.c.name == "exact_stable" && !w.r.samples.empty()) r_exact = w.r.samples.back().r_axis - S.sigma * 3;
      if (w.c.name == "fast_paper_double" && !w.r.samples.empty()) r_fast = w.r.samples.back().r_axis - S.sigma * 3;
    }
    std::ostringstream what;
    what << "A = 1e-3, s = 1: fast 1/l front travels " << r_fast << " h beyond the kick (3 sigma), exact "
         << r_exact << " h: at least 3x";
    check(std::isfinite(r_fast) && std::isfinite(r_exact) && r_fast > 3 * std::max(r_exact, 0.0) && r_fast > 0,
          what.str());
  }
  exp::write_meta(a, out,
                  {{"checks", check.json()},
                   {"setup",
                    {{"grid", S.n}, {"sigma", S.sigma}, {"r_fit_lo", S.r_lo}, {"r_stop", S.r_stop},
                     {"threshold_of_max", S.threshold}, {"sample_dt", S.sample_dt}, {"integrator", "symplectic_euler"},
                     {"dt", 0.4}, {"h", 1.0}, {"m", 4.0}, {"c", 7.0}, {"boundary", "fixed"},
                     {"disturbance", "Gaussian velocity kick at the centre node"}}},
                   {"amplitude_law", laws}});
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main(kName, argc, argv, run); }
