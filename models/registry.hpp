// One explicit table of every model: name -> what it supports, its [model]
// keys, its factories. `model.kind` in a scene is a name from this table; a
// scene asking a model for a feature it lacks is refused before any work,
// naming the key (check_model_features). Adding a model is its file (which
// returns its ModelInfo) and one line in registry.cpp.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "models/keys.hpp"
#include "models/model.hpp"

namespace wavetank {

// The scene features a model can run. Anything else in a scene is refused.
struct ModelFeatures {
  std::vector<EdgeKind> edges;                // boundary kinds it implements
  bool fixed_constraints = true;              // [[constraint]] kind = "fixed" (islands)
  bool vertical_constraints = true;           // [[constraint]] kind = "vertical"
  bool wall_constraints = false;              // [[constraint]] kind = "wall" (reflecting islands)
  bool objects = true;                        // [[object]] (rigid bodies on a path)
  std::vector<DisturbanceKind> disturbances;  // [[disturbance]] kinds
  bool in_plane_disturbances = true;          // disturbance directions with x, y parts
  bool bathymetry = false;                    // uses a [bathymetry] other than flat
  bool wavemakers = false;                    // [[wavemaker]] edges
  bool float32 = true, float64 = true;        // model.precision
};

struct ModelInfo {
  std::string name;
  std::string summary;
  bool second_order = true;  // y = [x; v] (SecondOrderModel); false: first-order y' = F(t, y)
  ModelFeatures features;
  // The [model] keys it reads besides kind and precision (read in this order).
  std::vector<Key<Scene>> keys;
  // Consistency checks of a whole scene beyond the features (throw SceneError).
  std::function<void(const Scene&)> check;
  // Its linear dispersion relation omega(kx, ky) for the scene's parameters
  // (per time unit; NaN where it has no linear waves), for the wave maker's
  // wavenumber and for predicting a model's dispersion error without running.
  std::function<double(const Scene&, double kx, double ky)> omega;
  // The linear damping rate g of its surface for the scene's parameters: each
  // linear mode obeys c'' + g c' + omega^2 c = 0 (away from sponges). The
  // references damp every mode at it and compare checks it, so a reference and
  // a run of the model are damped alike without the reference knowing which
  // parameter of which model damps.
  std::function<double(const Scene&)> damping;
  // The key that sets `damping` ("model.gamma"), named when a comparison
  // finds two rates; empty where nothing damps the model.
  std::string damping_key;
  std::function<std::unique_ptr<Model<double>>(const Scene&)> make_double;
  std::function<std::unique_ptr<Model<float>>(const Scene&)> make_float;  // empty: double only
};

// The features of a linear height field on the mechanical base
// (wave_equation, iwave): fixed, vertical, periodic, half-cell and absorbing
// edges, vertical disturbances of each kind, bathymetry and wave makers.
ModelFeatures height_field_features();

// The start of every model's row: its name, its summary and its factories,
// M<double> and M<float> built from the scene (a double-only model clears
// make_float).
template <template <class> class M>
ModelInfo model_row(std::string name, std::string summary) {
  ModelInfo m;
  m.name = std::move(name);
  m.summary = std::move(summary);
  m.make_double = [](const Scene& s) { return std::unique_ptr<Model<double>>(new M<double>(s)); };
  m.make_float = [](const Scene& s) { return std::unique_ptr<Model<float>>(new M<float>(s)); };
  return m;
}

// A [model] key of a row: stored by name in the scene's model_options, where
// the model reads it back (model_number, model_integer, model_text: models/water.hpp).
inline Key<Scene> model_key(std::string name, KeyType type, KeyValue def, KeyRange range, std::string doc,
                            std::vector<std::string> choices = {}) {
  return option_key<Scene>(
      std::move(name), type, [](Scene& s) -> Options& { return s.model_options; }, std::move(def), range,
      std::move(doc), std::move(choices));
}

const std::vector<ModelInfo>& model_registry();
const ModelInfo* find_model(const std::string& name);  // nullptr when unknown
std::string model_names();                             // comma-separated
// The row of scene.model, or SceneError("model.kind", ...).
const ModelInfo& require_model(const Scene& scene);
// Refuses (SceneError naming the key) a scene that asks `info` for a feature
// it lacks; then runs info.check.
void check_model_features(const Scene& scene, const ModelInfo& info);
// The wavenumber along x of angular frequency omega by the model's own
// dispersion relation (info.omega, bisection on [0, pi / h], where it
// increases); NaN when the model has no linear waves of that frequency on
// this grid. The wave makers' phase along an oblique edge uses it.
double k_of_omega(const Scene& sc, const ModelInfo& info, double omega);

}  // namespace wavetank
