// `wavetank advise SCENE [--error E]`: model only what a scene needs. For
// every model setup of reference/model_advice (the same ones the models
// experiment measures): whether the model supports the scene's features (and
// why not), its step on this grid, its predicted relative l2 error against
// exact linear water from its dispersion relation (no run), its measured cost
// per node-step (the timing or models experiment's results), the predicted
// cost per simulated second, and the cheapest setup predicted to meet E.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.hpp"
#include "io/build_info.hpp"
#include "io/scene_io.hpp"
#include "models/registry.hpp"
#include "reference/linear_reference.hpp"
#include "reference/model_advice.hpp"
#include "run/check.hpp"

namespace wavetank {

namespace {

// The scene's water (water.g, water.sigma_over_rho, bathymetry.depth, metres
// and seconds) and its gravity-capillary minimum phase speed, the slowest
// linear wave such water carries (docs/theory.md s.6). None without surface
// tension (gravity waves slow down without bound as k grows) or where the
// minimum is not interior to the search bracket (shallow enough water: the
// phase speed only rises from sqrt(g d)).
nlohmann::json water_summary(const Scene& sc) {
  const WaterConstants w = water_constants(sc);
  nlohmann::json j = {{"g", w.g}, {"sigma_over_rho", sc.water.sigma_over_rho}, {"depth_m", sc.bathymetry.depth},
                      {"min_phase_speed", nullptr}};
  const double kmin = 1.0, kmax = 1e5;  // rad/m: water_min_phase_speed's default bracket
  if (!(sc.water.sigma_over_rho > 0)) {
    j["min_phase_speed_note"] = "water.sigma_over_rho = 0: gravity waves only, the phase speed falls with k";
    return j;
  }
  const SpeedMinimum mn = water_min_phase_speed(sc.bathymetry.depth, w, kmin, kmax);
  if (!(mn.k > kmin * 1.01 && mn.k < kmax / 1.01)) {
    j["min_phase_speed_note"] = "no minimum of the phase speed inside k = 1 .. 1e5 rad/m";
    return j;
  }
  j["min_phase_speed"] = {{"c_m_per_s", mn.c}, {"k_rad_per_m", mn.k}, {"wavelength_m", 2 * M_PI / mn.k}};
  return j;
}

}  // namespace

int cmd_advise(const AdviseArgs& a) {
  return run_guarded([&]() -> int {
    if (!(a.error > 0) || !std::isfinite(a.error)) {
      std::cerr << "wavetank advise: --error must be a positive number (a relative l2 error), got " << a.error
                << "\n";
      return 2;
    }
    std::string repo = a.results_root;
    if (repo.empty()) {
      const char* env = std::getenv("WAVETANK_SOURCE");
      repo = env && *env ? env : build_info().source_dir;
    }
    const Scene scene = load_scene(a.scene, a.set);  // the scene as written must be valid first (throws naming the key)
    const nlohmann::json water = water_summary(scene);
    nlohmann::json rows = nlohmann::json::array();
    const nlohmann::json* best = nullptr;
    for (const auto& s : water_setups()) {
      nlohmann::json r = {{"setup", s.label}, {"model", s.model}, {"integrator", s.integrator}, {"note", s.note}};
      try {
        if (!find_model(s.model)) throw SceneError("model.kind", "'" + s.model + "' is not in this build");
        Scene sc = setup_scene(a.scene, s, 0.0, {}, a.set);
        check_runnable(sc);
        std::string rule;
        const double dt = stable_dt(sc, s, sc.time.t_end / 4, &rule);
        use_step(sc, dt);
        const ErrorPrediction p = predict_error(sc, s, dt);
        const CostMeasurement c = measured_cost(repo, s.model, s.integrator, double(sc.params.nodes()));
        const double per_sim_s = c.ns_per_node_step * 1e-9 * double(sc.params.nodes()) / dt;
        r["supported"] = true;
        r["dt"] = dt;
        r["step_rule"] = rule;
        r["predicted_err_rel_l2"] = std::isfinite(p.err_rel_l2) ? nlohmann::json(p.err_rel_l2) : nlohmann::json();
        r["prediction"] = p.note;
        r["ns_per_node_step"] =
            std::isfinite(c.ns_per_node_step) ? nlohmann::json(c.ns_per_node_step) : nlohmann::json();
        r["cost_source"] = c.source;
        r["cost_s_per_sim_s"] = std::isfinite(per_sim_s) ? nlohmann::json(per_sim_s) : nlohmann::json();
        r["meets"] = std::isfinite(p.err_rel_l2) && p.err_rel_l2 <= a.error;
      } catch (const SceneError& e) {
        r["supported"] = false;
        r["reason"] = e.what();
      }
      rows.push_back(r);
    }
    // the cheapest that meets E: by measured cost where measured, else by the
    // number of nodes over dt (work per simulated second, uncalibrated)
    for (const auto& r : rows) {
      if (!r.value("meets", false)) continue;
      auto cost = [](const nlohmann::json& x) {
        return x["cost_s_per_sim_s"].is_number() ? x["cost_s_per_sim_s"].get<double>() : INFINITY;
      };
      if (!best || cost(r) < cost(*best)) best = &r;
    }
    const std::string choice = best ? (*best)["setup"].get<std::string>() : "";
    if (a.json) {
      std::cout << nlohmann::json{{"scene", a.scene},
                                  {"error", a.error},
                                  {"error_definition", "relative l2 against exact linear water, the largest at "
                                                       "t = k t_end/4, k = 1..4"},
                                  {"water", water},
                                  {"setups", rows},
                                  {"choice", best ? nlohmann::json(choice) : nlohmann::json()}}
                       .dump(2)
                << "\n";
      return 0;
    }
    std::printf("%-26s %-17s %-10s %-12s %-12s %-12s %s\n", "setup", "integrator", "dt", "pred_err", "ns/node-step",
                "s/sim-s", "");
    for (const auto& r : rows) {
      if (!r["supported"].get<bool>()) {
        std::printf("%-26s %-17s cannot run: %s\n", r["setup"].get<std::string>().c_str(),
                    r["integrator"].get<std::string>().c_str(), r["reason"].get<std::string>().c_str());
        continue;
      }
      auto num = [](const nlohmann::json& x) { return x.is_number() ? x.get<double>() : std::nan(""); };
      std::printf("%-26s %-17s %-10.4g %-12.3g %-12.3g %-12.3g %s\n", r["setup"].get<std::string>().c_str(),
                  r["integrator"].get<std::string>().c_str(), num(r["dt"]), num(r["predicted_err_rel_l2"]),
                  num(r["ns_per_node_step"]), num(r["cost_s_per_sim_s"]), r["meets"].get<bool>() ? "meets E" : "");
    }
    std::printf("error: relative l2 against exact linear water (largest at t = k t_end/4), predicted from each "
                "model's dispersion relation; cost: measured ns per node-step (results/timing or results/models)\n");
    std::printf("water: water.g = %g m/s^2, water.sigma_over_rho = %g m^3/s^2, bathymetry.depth = %g m; ",
                water["g"].get<double>(), water["sigma_over_rho"].get<double>(), water["depth_m"].get<double>());
    if (water["min_phase_speed"].is_null())
      std::printf("no minimum phase speed (%s)\n", water["min_phase_speed_note"].get<std::string>().c_str());
    else
      std::printf("minimum phase speed %.6g m/s at wavelength %.6g m\n",
                  water["min_phase_speed"]["c_m_per_s"].get<double>(),
                  water["min_phase_speed"]["wavelength_m"].get<double>());
    if (best) std::printf("cheapest meeting E = %g: %s\n", a.error, choice.c_str());
    else std::printf("no setup is predicted to meet E = %g on this grid\n", a.error);
    return 0;
  });
}

}  // namespace wavetank
