// models: which surface model reaches which error at what cost, per water
// scene, against exact references. Every model of the registry, configured
// by one setup table (reference/model_advice.cpp: its keys, the integrator
// that suits it, its step rule), runs each scene at three grid steps through
// the one driver:
//   open_water    Cauchy-Poisson hump in finite depth, periodic tank; exact
//                 linear water by Fourier synthesis of the sampled initial
//                 surface (reference/linear_reference, kind water), checked
//                 against the Hankel-transform solution (reference/
//                 cauchy_poisson) at the centre;
//   basin         a hump in a closed shallow basin: the same synthesis over
//                 the seiche modes (cosine transform, walls through the edge
//                 nodes);
//   shoaling      a wave train up a slope: amplitude by harmonic fit against
//                 the linear shoaling coefficient (shoaling.hpp);
//   diffraction_* a wave train on a reflecting cylinder (k a near 1 and 2):
//                 amplitude by harmonic fit around and behind it against
//                 MacCamy-Fuchs (diffraction.hpp);
//   dam_break_*   Stoker (wet) and Ritter (dry) dam breaks: the relative L1
//                 depth error (reference/dam_break).
// Linear-water errors (metres and relative), the largest over t = k t_end/4:
// the trapezoid-rule l2 error over the reference's l2 norm, the RMS error,
// the largest error at the probes; beside them the error advise predicts.
// Cost: wall seconds of the run (stepping and the driver, not the reference
// or the measurement; the fastest of three runs) per simulated second and per
// node-step; double precision, one thread. The findings from every run's
// error and cost (invariants, the cheapest model per error level against
// advise's pick) are findings.cpp.
#include <omp.h>

#include <array>
#include <chrono>
#include <cmath>
#include <algorithm>
#include <functional>
#include <map>

#include "experiments/common/experiment.hpp"
#include "experiments/common/field_run.hpp"
#include "experiments/models/diffraction.hpp"
#include "experiments/models/findings.hpp"
#include "experiments/models/shoaling.hpp"
#include "experiments/models/sponge.hpp"
#include "models/registry.hpp"
#include "models/water.hpp"
#include "reference/cauchy_poisson.hpp"
#include "reference/dam_break.hpp"
#include "reference/linear_reference.hpp"
#include "reference/model_advice.hpp"
#include "run/check.hpp"
#include "run/sweep_plan.hpp"

using namespace wavetank;

namespace {

const char* kName = "models";
using exp::fmt;

struct SceneCase {
  std::string file;
  std::vector<double> h, h_quick;  // grid steps (metres)
  double t_quick;                  // t_end of --quick
  std::vector<std::array<double, 2>> probes;  // metres (nodes on every grid)
  // how it is measured: against exact linear water (linear_reference), by
  // its amplitude profile (shoaling.hpp), or against a dam-break solution
  enum class Measure { linear_water, shoaling, dam_break, diffraction } measure = Measure::linear_water;
};
using Measure = SceneCase::Measure;

const std::vector<SceneCase>& cases() {
  static const std::vector<SceneCase> c = {
      {"open_water.toml", {0.25, 0.125, 0.0625}, {0.25, 0.125}, 0.6, {{8.0, 8.0}, {9.5, 8.0}, {10.0, 10.0}}},
      {"basin.toml", {0.25, 0.125, 0.0625}, {0.25, 0.125}, 4.0, {{3.0, 4.0}, {6.0, 4.0}, {8.0, 8.0}}},
      {"shoaling.toml", {0.1, 0.05, 0.025}, {0.1}, 36.0, {}, Measure::shoaling},
      // the fit needs the whole (time-gated) run: --quick only drops the fine
      // grids; h = lambda / 11.5 .. lambda / 23 keeps the shallow-water runs
      // (3 RK stages of finite volumes) within the full run's minutes
      {"diffraction_ka1.toml", {0.125, 1.0 / 12, 0.0625}, {0.125}, 13.5, {}, Measure::diffraction},
      {"diffraction_ka2.toml", {0.125, 1.0 / 12, 0.0625}, {0.125}, 13.5, {}, Measure::diffraction},
      {"dam_break_wet.toml", {0.05, 0.025, 0.0125}, {0.05, 0.025}, 0.6, {{6.0, 0.0}}, Measure::dam_break},
      {"dam_break_dry.toml", {0.05, 0.025, 0.0125}, {0.05, 0.025}, 0.6, {{6.0, 0.0}}, Measure::dam_break},
  };
  return c;
}

// A run through the one driver with a sampling callback (the measurement),
// then `reps - 1` more runs of the same steps without it; the wall time is
// the fastest, each excluding the callback's own time.
struct Timed {
  exp::FieldRunResult r;
  double wall = 0;
};
int g_reps = 1;  // --quick: 1, default: 3 (set in run)
Timed timed_run(const Scene& sc, double sample_dt, double t_end,
                const std::function<void(double, const Model<double>&, const double*)>& fn) {
  Timed out;
  out.wall = INFINITY;
  for (int rep = 0; rep < g_reps; ++rep) {
    double cb_s = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = exp::run_fields<double>(sc, sample_dt, t_end, [&](double t, const Model<double>& m, const double* y) {
      if (rep > 0) return true;
      const auto c0 = std::chrono::steady_clock::now();
      fn(t, m, y);
      cb_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
      return true;
    });
    out.wall = std::min(out.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - cb_s);
    if (rep == 0) out.r = r;
    if (r.status != "completed") break;  // an unstable run is not timed again
  }
  return out;
}

struct Errors {
  double rel_l2 = 0, rms = 0, probe = 0;
};

int run(int argc, char** argv) {
  const auto a = exp::parse_args(argc, argv, kName,
                                 "every model on each water scene at several resolutions: error against exact "
                                 "water against cost, and the cheapest model per error level");
  exp::Output out(a);
  exp::Checks check(kName);
  omp_set_num_threads(1);
  g_reps = a.quick ? 1 : 3;
  exp::Table tab({"scene", "variant", "model", "integrator", "precision", "h", "nx", "ny", "nodes", "dt", "step_rule",
                  "t_end", "steps", "wall_s", "cost_s_per_sim_s", "ns_per_node_step", "err_rel_l2", "err_rms_m",
                  "err_probe_max_m", "amplitude_m", "predicted_err_rel_l2", "error_against", "status", "reason"});
  exp::Table prof({"scene", "variant", "h", "x", "amplitude_m", "amplitude_over_incident", "shoaling_coefficient"});
  exp::Table diff({"scene", "variant", "h", "ka", "where", "coord", "amplitude_over_incident", "maccamy_fuchs"});
  exp::Table refchk({"scene", "h", "t", "linear_water_centre_m", "cauchy_poisson_centre_m", "abs_diff_m"});
  models_exp::ErrorsByH err_by_h;  // (scene, variant) -> errors by h, for the checks
  std::vector<models_exp::Ran> ran;

  for (const auto& cs : cases()) {
    const Scene base = exp::own_scene(a, cs.file);  // listed in meta.json; each setup reloads it
    const std::string path = a.root + "/experiments/" + kName + "/scenes/" + cs.file;
    const double t_end = a.quick ? cs.t_quick : base.time.t_end;
    const bool harmonic = cs.measure == Measure::shoaling || cs.measure == Measure::diffraction;
    const double t_sample = harmonic ? base.wavemakers.at(0).period / 16 : t_end / 4;
    // the plan, expanded by the sweep engine: grid step x setup (a row of
    // reference/model_advice's water_setups(), named by its label); the
    // experiment builds each run's scene with setup_scene and measures it
    std::vector<std::string> labels;
    for (const auto& w : water_setups()) labels.push_back(w.label);
    const auto plan = sweep::expand(
        {}, {sweep::Axis::of("grid.h", a.quick ? cs.h_quick : cs.h), sweep::Axis::of("setup", labels)},
        std::string(kName) + " " + cs.file);
    for (const auto& plan_run : plan) {
      const double h = plan_run.number("grid.h");
      const WaterSetup& v = water_setup(plan_run.text("setup"));
      exp::progress(kName, base.name + ": " + v.label + ", h = " + fmt(h) + " m");
      auto& row = tab.row();
      row.add(base.name).add(v.label).add(v.model).add(v.integrator).add("double").add(h);
      auto refuse = [&](const std::string& status, const std::string& why) {
        const double nan = std::nan("");
        row.add(nan).add(nan).add(nan).add(nan).add("").add(t_end).add(0L).add(nan).add(nan).add(nan).add(nan)
            .add(nan).add(nan).add(nan).add(nan).add("").add(status).add(why);
        exp::progress(kName, "  " + status + ": " + why);
      };
      if (!find_model(v.model)) {
        refuse("not_built", "model '" + v.model + "' is not in this build's registry");
        continue;
      }
      Scene sc;
      std::string rule;
      double dt = 0;
      try {
        Overrides extra = {{"time.t_end", t_end}};
        if (cs.measure == Measure::dam_break)  // the dam on a cell face of this grid
          extra.push_back({"disturbance.0.center", std::vector<double>{5.0 - 0.5 * h, 0.0}});
        sc = setup_scene(path, v, h, extra, a.set);
        check_runnable(sc);
        dt = stable_dt(sc, v, t_sample, &rule);
        use_step(sc, dt);  // the wave makers at this model's own steps too
      } catch (const SceneError& e) {
        refuse("cannot_run", e.what());
        continue;
      }
      const int nx = sc.params.nx, ny = sc.params.ny;
      row.add(nx).add(ny).add(long(nx) * ny);
      const ErrorPrediction pred = predict_error(sc, v, dt);
      // the rest of the row, the run's entry for the tables and checks, its progress line
      auto record = [&](const Timed& t, const Errors& err, double amplitude, const std::string& against,
                        const std::string& what) {
        const auto& r = t.r;
        const bool ok = r.status == "completed";
        const double nan = std::nan("");
        row.add(dt).add(rule).add(t_end).add(r.steps).add(t.wall).add(t.wall / t_end)
            .add(r.steps > 0 ? t.wall / (double(r.steps) * sc.params.nodes()) * 1e9 : nan)
            .add(ok ? err.rel_l2 : nan).add(ok ? err.rms : nan).add(ok ? err.probe : nan).add(amplitude)
            .add(pred.err_rel_l2).add(against).add(r.status).add(r.message);
        if (ok) {
          err_by_h[{base.name, v.label}].push_back(err.rel_l2);
          ran.push_back({base.name, v.label, h, err.rel_l2, pred.err_rel_l2, t.wall / t_end});
        }
        check(ok || r.status == "unstable", base.name + " " + v.label + " h " + fmt(h) + " ran (" + r.status +
                                                ": " + r.message + ")");
        exp::progress(kName, "  dt " + fmt(dt) + ", " + std::to_string(r.steps) + " steps, " + fmt(t.wall) +
                                 " s, " + what + " " + fmt(err.rel_l2));
        return ok;
      };
      if (cs.measure == Measure::dam_break) {
        const auto& d = sc.disturbances.at(0);
        DamBreak db;
        db.g = sc.water.g;
        db.h_left = sc.bathymetry.depth;
        db.h_right = sc.bathymetry.depth + d.amplitude;
        db.x0 = d.center[0];
        std::vector<double> z(sc.params.nodes());
        Errors err;
        const Timed run = timed_run(sc, t_sample, t_end, [&](double t, const Model<double>& m, const double* y) {
          if (t <= 0) return;
          m.heights(y, z.data());
          double e1 = 0, r1 = 0, e2 = 0;
          for (int i = 0; i < nx; ++i) {
            const double x = i * h, hm = db.h_left + z[i], hr = db.at(x, t).h;
            e1 += std::abs(hm - hr);
            e2 += (hm - hr) * (hm - hr);
            r1 += std::abs(hr);
            if (std::abs(x - cs.probes[0][0]) < 0.5 * h) err.probe = std::max(err.probe, std::abs(hm - hr));
          }
          err.rel_l2 = std::max(err.rel_l2, e1 / r1);
          err.rms = std::max(err.rms, std::sqrt(e2 / nx));
        });
        record(run, err, db.h_left,
               std::string(db.h_right > 0 ? "Stoker" : "Ritter") +
                   " dam break (reference/dam_break): relative L1 error of the depth h along the channel, the "
                   "larger at t_end/4 .. t_end",
               "L1 depth error");
        continue;
      }
      if (cs.measure == Measure::shoaling) {
        models_exp::ShoalingProbe probe(sc);
        const Timed run = timed_run(sc, probe.sample_dt(), t_end, [&](double t, const Model<double>& m,
                                                                   const double* y) { probe.sample(t, m, y); });
        const auto res = probe.result();
        const bool ok =
            record(run, {res.err_rel, res.err_rms, res.err_shelf_m}, res.a_inc,
                   "linear shoaling coefficient K_s(d(x)) (reference/water_waves): max |A/A_inc - K_s|/K_s over "
                   "the slope and shelf, A by a harmonic fit over the last two periods",
                   "amplitude error");
        if (ok)
          for (std::size_t i = 0; i < res.x.size(); ++i)
            prof.row().add(base.name).add(v.label).add(h).add(res.x[i]).add(res.amplitude[i])
                .add(res.amplitude[i] / res.a_inc).add(res.ks[i]);
        continue;
      }
      if (cs.measure == Measure::diffraction) {
        models_exp::DiffractionProbe probe(sc);
        const Timed run = timed_run(sc, probe.sample_dt(), t_end, [&](double t, const Model<double>& m,
                                                                   const double* y) { probe.sample(t, m, y); });
        const auto res = probe.result();
        const bool ok = record(
            run, {res.err_max, res.err_rms_m, res.err_front_m}, res.a0,
            "MacCamy-Fuchs (reference/maccamy_fuchs, water's k, k a = " + fmt(res.ka) +
                "): max |A - A_0 |eta_MF|| / A_0 on a ring of radius a + lambda/4 and the line behind the "
                "cylinder to lambda, A by a harmonic fit over the last two periods, A_0 the wave maker's amplitude",
            "amplitude error");
        if (ok)
          for (const auto& p : res.points)
            diff.row().add(base.name).add(v.label).add(h).add(res.ka).add(p.where).add(p.coord).add(p.amplitude)
                .add(p.exact);
        continue;
      }
      WaterMapping wm;
      wm.metres_per_h = h;  // the scene is in metres: one length unit per metre
      wm.seconds_per_unit = 1.0;
      wm.depth_m = base.bathymetry.depth;
      wm.water.g = sc.water.g;
      wm.water.sigma = sc.water.sigma_over_rho * wm.water.rho;
      LinearReference ref(sc, ReferenceKind::water, wm);
      std::vector<double> z(sc.params.nodes()), zr(z.size()), vr(z.size());
      // the L2 norm over the tank in the inner product the tank's modes are
      // orthogonal in: the trapezoid rule (edge nodes count half) for walls
      // through the edge nodes (half_cell, DCT-I; a plain node sum would
      // weight the walls by O(h) more), the plain sum for walls half a cell
      // beyond them (vertical, DCT-II: the nodes are cell centres)
      std::vector<double> weight(z.size(), 1.0);
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          double w = 1;
          if (sc.params.edges[0] == EdgeKind::half_cell && (i == 0 || i == nx - 1)) w *= 0.5;
          if (sc.params.edges[2] == EdgeKind::half_cell && (j == 0 || j == ny - 1)) w *= 0.5;
          weight[static_cast<std::size_t>(j) * nx + i] = w;
        }
      std::vector<std::size_t> probe_idx;
      for (const auto& p : cs.probes)
        probe_idx.push_back(static_cast<std::size_t>(std::lround(p[1] / h)) * nx +
                            static_cast<std::size_t>(std::lround(p[0] / h)));
      Errors err;
      double amplitude = 0;
      const Timed run = timed_run(sc, t_sample, t_end, [&](double t, const Model<double>& m, const double* y) {
        m.heights(y, z.data());
        ref.state_at(t, zr.data(), vr.data());
        double e2 = 0, r2 = 0, wsum = 0;
        for (std::size_t k = 0; k < z.size(); ++k) {
          const double w = weight[k];
          e2 += w * (z[k] - zr[k]) * (z[k] - zr[k]);
          r2 += w * zr[k] * zr[k];
          wsum += w;
          amplitude = std::max(amplitude, std::abs(zr[k]));
        }
        if (t > 0) {
          err.rel_l2 = std::max(err.rel_l2, std::sqrt(e2 / r2));
          err.rms = std::max(err.rms, std::sqrt(e2 / wsum));
          for (auto q : probe_idx) err.probe = std::max(err.probe, std::abs(z[q] - zr[q]));
        }
      });
      const bool ok = record(run, err, amplitude,
                             "exact linear water (Fourier synthesis over the tank's modes) at t = k t_end/4, k = 1..4",
                             "rel l2 error");
      check(!ok || std::isfinite(err.rel_l2), base.name + " " + v.label + " h " + fmt(h) + ": a finite error");
      // the synthesis against the Hankel-transform solution at the hump's
      // centre (open water): aliasing of the sampled hump is below
      // exp(-pi^2 R^2 / (2 h^2)) and the periodic images have not arrived
      if (cs.file == "open_water.toml" && v.label == water_setups().front().label) {
        const auto& d = base.disturbances.at(0);
        const std::size_t c = static_cast<std::size_t>(std::lround(d.center[1] / h)) * nx +
                              static_cast<std::size_t>(std::lround(d.center[0] / h));
        ref.state_at(t_end, zr.data(), vr.data());
        const double cp = cauchy_poisson_gaussian(0.0, t_end, d.amplitude, d.radius, base.bathymetry.depth, wm.water);
        refchk.row().add(base.name).add(h).add(t_end).add(zr[c]).add(cp).add(std::abs(zr[c] - cp));
        check(std::abs(zr[c] - cp) < 1e-4 * d.amplitude,
              "linear water synthesis equals Cauchy-Poisson at the centre, h " + fmt(h) + " (diff " +
                  fmt(std::abs(zr[c] - cp)) + " m)");
      }
    }
  }

  // how much each model's absorbing edge reflects, against the layer's width (sponge.hpp)
  exp::Table sponge(models_exp::sponge_columns());
  for (const double h : a.quick ? std::vector<double>{0.1} : std::vector<double>{0.1, 0.05})
    models_exp::measure_sponges(a, a.root + "/experiments/" + kName + "/scenes/sponge.toml", h,
                                a.quick ? std::vector<double>{0.25, 1.0} : std::vector<double>{0.125, 0.25, 0.5, 1.0, 2.0},
                                sponge, check);
  sponge.write(out.path("sponge.csv"));

  models_exp::check_invariants(err_by_h, ran, check);
  std::vector<std::string> scenes;  // in the order of cases()
  for (const auto& cs : cases()) scenes.push_back(cs.file.substr(0, cs.file.find('.')));
  models_exp::write_cheapest(scenes, ran, out, check);
  tab.write(out.path("models.csv"));
  refchk.write(out.path("reference_check.csv"));
  prof.write(out.path("shoaling_profile.csv"));
  diff.write(out.path("diffraction_profile.csv"));
  exp::write_meta(a, out,
                  {{"checks", check.json()},
                   {"threads", 1},
                   {"precision", "double"},
                   {"error_definition",
                    "max over t = k t_end/4 (k = 1..4) of ||eta - eta_ref||_2 / ||eta_ref||_2, the l2 norm the "
                    "trapezoid rule over the tank (edge nodes of a half_cell axis weigh 1/2, a vertical axis's nodes are "
                    "cell centres and weigh 1); RMS in metres with the "
                    "same weights; probes: max |eta - eta_ref| at the scene's probes"},
                   {"cost_definition", "wall seconds of the run without the reference's evaluation, the fastest "
                                       "of " + std::to_string(g_reps) + " runs, per simulated second; one thread, "
                                       "double"}});
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main(kName, argc, argv, run); }
