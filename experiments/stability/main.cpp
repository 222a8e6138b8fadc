// stability: the largest stable dt of every fixed-step integrator as a
// measured bracket, and of the paper's symplectic Euler against stiffness,
// mass and damping beside the analytic bound of docs/theory.md s.4
// (dt_max.cpp); stability maps over (dt, c) of the newer methods (map.cpp);
// hard cases (explosion, all nodes
// vertical-only, very stiff springs, float against double, fast against exact
// 1/l); a long undamped run with energy and modified-energy drift; and
// whether the explosion's folding persists as dt falls (physics, not a
// time-step artefact).
#include <cmath>
#include <map>
#include <sstream>

#include "experiments/common/experiment.hpp"
#include "experiments/stability/sections.hpp"
#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "run/modified_energy.hpp"
#include "models/folding.hpp"
#include "io/scene_io.hpp"
#include "run/sweep_plan.hpp"

using namespace wavetank;

namespace {

using stability::kName;

using exp::fmt;

int run(int argc, char** argv) {
  const auto a = exp::parse_args(argc, argv, kName,
                                 "largest stable dt against the analytic bound, hard cases, long-run energy drift");
  exp::Output out(a);
  exp::Checks check(kName);
  nlohmann::json meta = {{"model", "spring_mass, exact 1/l, stable stretch unless a row says otherwise"},
                         {"probe_scene", "experiments/stability/scenes/probe.toml"},
                         {"stability_criterion", "completed without a non-finite state and with the motion energy "
                                                 "(symplectic Euler, velocity Verlet: the modified one, and the plain "
                                                 "one below 1e6 x it) below 100 x its value after the kick (the "
                                                 "driver's detector)"}};

  // ---- 1. and 2. dt_max brackets (dt_max.cpp) ----------------------------------
  stability::bound_against_measurement(a, out, check, meta);
  stability::detector_lag(a, out, check, meta);
  stability::near_limit_cause(a, out, check, meta);
  stability::integrators_dt_max(a, out, check, meta);

  // ---- 3. hard cases at the paper's dt ----------------------------------------
  exp::progress(kName, "hard cases at dt = 0.4");
  exp::Table t3({"case", "integrator", "precision", "dt", "inv_sqrt", "stretch", "status", "message", "steps",
                 "energy_final_over_initial", "max_height", "max_height_diff_vs_baseline", "baseline"});
  {
    struct H {
      std::string name, file;
      Overrides ov;
      bool is_float;
      std::string baseline;
    };
    const Override T{"time.t_end", a.quick ? 8.0 : 40.0};
    const Override S{"record.snapshots", std::vector<double>{}};
    const Override fast{"model.inv_sqrt", std::string("fast")}, paper{"model.stretch", std::string("paper")};
    const std::vector<H> cases = {
        {"paper_fig4", "paper_fig4.toml", {T, S}, false, ""},
        {"explosion_amp8", "paper_fig5_explosion.toml", {T, S}, false, ""},
        {"explosion_amp20", "paper_fig5_explosion.toml", {T, S, {"disturbance.0.amplitude", 20.0}}, false, ""},
        {"all_vertical", "paper_fig6_crossing.toml", {T, S}, false, ""},
        {"stiff_c1000", "paper_fig4.toml", {T, S, {"model.c", 1000.0}}, false, ""},
        {"stiff_c1000_dt0.02", "paper_fig4.toml", {T, S, {"model.c", 1000.0}, {"time.dt", 0.02}}, false, ""},
        {"float", "paper_fig4.toml", {T, S}, true, "paper_fig4"},
        {"fast_inv_sqrt_stable_form", "paper_fig4.toml", {T, S, fast}, false, "paper_fig4"},
        {"fast_inv_sqrt_paper_form", "paper_fig4.toml", {T, S, fast, paper}, false, "paper_fig4"},
        {"fast_inv_sqrt_paper_form_float", "paper_fig4.toml", {T, S, fast, paper}, true, "paper_fig4"},
    };
    std::map<std::string, std::vector<double>> finals;
    for (const auto& h : cases) {
      const Scene sc = exp::shared_scene(a, h.file, h.ov);
      RunReport rep;
      std::vector<double> z(static_cast<std::size_t>(sc.params.nodes()));
      double e0 = NAN, e1 = NAN;
      auto go = [&](auto tag) {
        using T2 = decltype(tag);
        auto model = make_model<T2>(sc);
        auto in = make_integrator<T2>(sc.time.integrator);
        CallbackObserver<T2> energies([&](const Sample<T2>& smp) {  // the series rows' energies
          if (smp.what & (kSeries | kEnd)) {
            if (std::isnan(e0)) e0 = smp.energy.total();
            e1 = smp.energy.total();
          }
          return true;
        });
        AlignedVector<T2> y;
        rep = run_observed<T2>(sc, *model, *in, integrator_config(sc), &energies, &y);
        model->heights(y.data(), z.data());
      };
      if (h.is_float) go(float{});
      else go(double{});
      finals[h.name] = z;
      double zmax = 0, diff = NAN;
      for (double v : z) zmax = std::max(zmax, std::abs(v));
      if (!h.baseline.empty() && rep.status == RunStatus::completed) {
        diff = 0;
        const auto& b = finals.at(h.baseline);
        for (std::size_t k = 0; k < z.size(); ++k) diff = std::max(diff, std::abs(z[k] - b[k]));
      }
      const bool done = rep.status == RunStatus::completed;
      t3.row().add(h.name).add(sc.time.integrator).add(h.is_float ? "float" : "double").add(sc.time.dt)
          .add(to_string(sc.params.inv_sqrt)).add(sc.params.paper_stretch ? "paper" : "stable")
          .add(to_string(rep.status)).add(rep.message).add(rep.steps).add(done ? e1 / e0 : NAN)
          .add(done ? zmax : NAN).add(diff).add(h.baseline);
      exp::progress(kName, "  " + h.name + ": " + to_string(rep.status) + " " + rep.message);
      if (h.name == "stiff_c1000") check(rep.status == RunStatus::unstable, "c = 1000 at dt = 0.4 is detected as unstable");
      if (h.name == "stiff_c1000_dt0.02") check(done, "c = 1000 is stable at dt = 0.02 (below its bound ~0.045)");
      if (h.name == "paper_fig4" || h.name == "all_vertical" || h.name == "explosion_amp8")
        check(done, h.name + " is stable at the paper's dt");
    }
  }
  t3.write(out.path("hard_cases.csv"));

  // ---- 4. long undamped run: energy and modified energy ----------------------
  // Symplectic Euler (kick, then drift) conserves H~ = H + (dt/2) v . f(x)
  // to O(dt^2) (backward error analysis; exact for a harmonic oscillator);
  // the plain energy oscillates by O(dt) without drift. Forward Euler gains
  // energy every step on an undamped oscillator and blows up.
  const long long_steps = a.quick ? 10000 : 200000;
  exp::progress(kName, "long undamped run: " + std::to_string(long_steps) + " steps");
  exp::Table t4({"integrator", "step", "t", "energy", "modified_energy", "energy_rel_dev", "modified_energy_rel_dev",
                 "status"});
  double se_plain_dev = 0, se_mod_dev = 0;
  std::string fe_status;
  std::vector<std::string> long_methods;  // the axis: those of the two this build has
  for (const std::string integ : {"symplectic_euler", "forward_euler"})
    if (find_integrator(integ)) long_methods.push_back(integ);
  for (const auto& run : sweep::expand({}, {sweep::Axis::of("time.integrator", long_methods)},
                                       std::string(kName) + " long_run")) {
    const std::string integ = run.text("time.integrator");
    Scene sc = exp::own_scene(a, "long_run.toml");
    sc.time.t_end = long_steps * sc.time.dt;
    sc.record.series_dt = sc.time.dt;  // the observer sees every step
    auto model = make_second_order_model<double>(sc);
    auto in = make_integrator<double>(integ);
    // symplectic Euler's form for both rows (forward Euler has none of its
    // own: its row shows the same quantity failing to stay put)
    ModifiedEnergy<double> modified(*model, ModifiedEnergyForm::kick_drift, sc.time.dt);
    auto energies = [&](const double* y, double& e, double& em) {
      e = model->energy(y).total();
      em = modified(y, e);
    };
    double e0 = NAN, em0 = NAN;
    const long every = long_steps / 200;
    std::string status = "completed";
    auto row = [&](long k, double e, double em, bool blown) {
      t4.row().add(integ).add(k).add(k * sc.time.dt).add(e).add(em).add(std::abs(e / e0 - 1))
          .add(std::abs(em / em0 - 1)).add(blown ? "unstable" : "ok");
      if (integ == "symplectic_euler") {
        se_plain_dev = std::max(se_plain_dev, std::abs(e / e0 - 1));
        se_mod_dev = std::max(se_mod_dev, std::abs(em / em0 - 1));
      }
    };
    CallbackObserver<double> obs([&](const Sample<double>& smp) {
      const long k = smp.step;
      double e, em;
      energies(smp.y, e, em);
      if (k == 0) {
        e0 = e;
        em0 = em;
        return true;
      }
      const bool blown = e > 100 * e0;
      if (k % every == 0 || blown) row(k, e, em, blown);
      if (blown) status = "unstable at step " + std::to_string(k);
      return !blown;
    });
    const RunReport rep = run_observed<double>(sc, *model, *in, integrator_config(sc), &obs);
    if (rep.status != RunStatus::completed) {  // the driver stopped it first (non-finite or its energy bound)
      const long k = rep.steps;
      row(k, NAN, NAN, true);
      status = "unstable at step " + std::to_string(k);
    }
    if (integ == "forward_euler") fe_status = status;
    exp::progress(kName, "  " + integ + ": " + status);
  }
  t4.write(out.path("long_run.csv"));
  check(se_mod_dev < se_plain_dev, "modified energy drifts less than the plain energy (" + fmt(se_mod_dev) + " vs " +
                                       fmt(se_plain_dev) + ")");
  check(se_plain_dev < 0.2, "symplectic Euler's energy stays within 20% over the long run");
  if (find_integrator("forward_euler")) check(fe_status != "completed", "forward Euler blows up on the undamped run");

  // ---- 5. folding against dt ---------------------------------------------------
  exp::progress(kName, "folding of the explosion against dt");
  exp::Table t5({"dt", "integrator", "precision", "status", "max_folded_triangles", "first_fold_t"});
  std::vector<long> folds;
  const std::vector<double> fold_dts = a.quick ? std::vector<double>{0.4, 0.2, 0.1} : std::vector<double>{0.4, 0.2, 0.1, 0.05};
  for (const auto& run : sweep::expand({{"time.t_end", 16.0},
                                        {"record.snapshots", std::vector<double>{2, 4, 6, 8, 10, 12, 14, 16}}},
                                       {sweep::Axis::of("time.dt", fold_dts)}, std::string(kName) + " folding_vs_dt")) {
    const double dt = run.number("time.dt");
    const Scene sc = exp::shared_scene(a, "paper_fig5_explosion.toml", run.set);
    auto model = make_second_order_model<double>(sc);
    auto in = make_integrator<double>("symplectic_euler");
    struct {
      long max_f = 0;
      double first = -1;
    } fs;
    std::vector<double> pos;
    CallbackObserver<double> folding([&](const Sample<double>& smp) {  // folded triangles at every snapshot
      if (!(smp.what & kSnapshot)) return true;
      pos.resize(3 * smp.model.nodes());
      smp.model.positions(smp.y, pos.data());
      const long f = count_folded_triangles(sc.params, pos.data());
      if (f > 0 && fs.first < 0) fs.first = smp.t;
      fs.max_f = std::max(fs.max_f, f);
      return true;
    });
    const auto rep = run_observed<double>(sc, *model, *in, integrator_config(sc), &folding);
    folds.push_back(fs.max_f);
    t5.row().add(dt).add("symplectic_euler").add("double").add(to_string(rep.status)).add(fs.max_f).add(fs.first);
    exp::progress(kName, "  dt " + fmt(dt) + ": " + std::to_string(fs.max_f) + " folded triangles");
  }
  t5.write(out.path("folding_vs_dt.csv"));
  bool persists = true;
  for (long f : folds) persists = persists && f > 0;
  check(persists, "the explosion folds at every dt (physics, not a time-step artefact)");

  // ---- 6. stability maps over (dt, c) (map.cpp) --------------------------------
  stability::stability_maps(a, out, check, meta);

  meta["checks"] = check.json();
  exp::write_meta(a, out, meta);
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main(kName, argc, argv, run); }
