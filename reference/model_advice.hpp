// Which model a water scene needs, before running it (`wavetank advise`) and
// beside the measurement (the models experiment):
//   water_setups()   every model of the registry as a user would configure it
//                    for a scene in metres and seconds, with the integrator
//                    that suits it and its step rule (the spring-mass lattice
//                    through the water mapping below);
//   setup_scene      the scene file run by one setup (load_scene_for_model);
//   stable_dt        the setup's step: a fraction of its linear stability
//                    limit, shortened so that every sample time is a step end;
//   predict_error    the setup's relative l2 error against exact linear water
//                    from its dispersion relation alone (no run): the scene's
//                    initial surface in the tank's modes (Fourier for periodic
//                    axes, cosine for walls), each mode carried with the
//                    model's omega through the integrator's per-mode map, at
//                    t = k t_end / 4 (k = 1..4), the largest of the four;
//   measured_cost    ns per node-step of (model, integrator) measured by the
//                    timing experiment or the models experiment.
// What the prediction leaves out is said where it is used: nonlinearity (the
// scene amplitudes are small), a first-order model's numerical dissipation
// beyond its omega, and the splitting methods' O(dt) start-up phase.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "models/keys.hpp"
#include "models/scene.hpp"

namespace wavetank {

struct WaterSetup {
  std::string label;       // legend and table name
  std::string model;       // registry name
  std::string integrator;  // registry name
  std::string note;        // what the configuration means
  // Overrides for a scene whose grid step is h (metres): the model's keys.
  std::function<Overrides(const Scene& base, double h)> overrides;
  // Fraction of the limit it steps at (second-order models: the linear
  // stability limit 2 / omega_max of the assembled operator; first-order
  // finite volumes: the positivity bound h / (4 s_max), s_max the fastest
  // signal speed of the scene).
  double step_fraction = 0.5;
};
const std::vector<WaterSetup>& water_setups();
// The row of water_setups() with this label (a sweep plan's value: every
// label comes from the same table); std::logic_error for any other.
const WaterSetup& water_setup(const std::string& label);

// The spring-mass water mapping: the pre-tensioned lattice (s < 1, diagonals)
// carries long vertical waves at c0 = h sqrt(3 c (1 - s) / m); this is the
// spring constant that makes c0 the shallow-water speed sqrt(g d).
double spring_constant_for_water(double h, double m, double s, double g, double depth);

// The scene of `path` as `setup` runs it: its grid replaced by step h over the
// same domain (h <= 0: the file's grid), then `extra` and the text overrides.
// Throws SceneError when the scene has a feature the model lacks.
Scene setup_scene(const std::string& path, const WaterSetup& setup, double h, const Overrides& extra = {},
                  const std::vector<std::string>& set = {});

// dt for the setup on this scene; `rule` says how it was chosen.
double stable_dt(const Scene& sc, const WaterSetup& setup, double t_sample, std::string* rule);
// Steps sc at dt, its moving constraints (wave makers) at the same steps: a
// scene file's constraint_dt follows its own time.dt when it is read, and
// left there it would cut every longer step of the setup to it.
void use_step(Scene& sc, double dt);

struct ErrorPrediction {
  double err_rel_l2 = 0;  // NaN when the scene's initial state is not one the prediction covers
  std::string note;
};
ErrorPrediction predict_error(const Scene& sc, const WaterSetup& setup, double dt);

struct CostMeasurement {
  double ns_per_node_step = 0;  // NaN: not measured
  std::string source;           // the file and row it comes from
};
// From REPO/results/timing/steps.csv (model, integrator, double, 1 thread,
// the grid nearest in nodes) or else REPO/results/models/models.csv.
CostMeasurement measured_cost(const std::string& repo, const std::string& model, const std::string& integrator,
                              double nodes);

}  // namespace wavetank
