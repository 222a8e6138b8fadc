// The model registry: every model the testbed knows, one row each.
#include "models/registry.hpp"

#include <algorithm>

#include "models/iwave.hpp"
#include "models/shallow_water.hpp"
#include "models/spring_mass.hpp"
#include "models/wave_equation.hpp"

namespace wavetank {

namespace {

std::vector<ModelInfo> build_table() {
  return {
      spring_mass_model_info(),
      height_model_info(),
      wave_equation_model_info(),
      iwave_model_info(),
      shallow_water_model_info(),
  };
}

const char* to_string(DisturbanceKind k) {
  switch (k) {
    case DisturbanceKind::velocity: return "velocity";
    case DisturbanceKind::position: return "position";
    case DisturbanceKind::force: return "force";
    case DisturbanceKind::step: return "step";
    case DisturbanceKind::noise: return "noise";
  }
  return "?";
}

template <class E, class Name>
std::string list(const std::vector<E>& v, Name name) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : ", ") + std::string(name(e));
  return s.empty() ? "none" : s;
}

}  // namespace

ModelFeatures height_field_features() {
  return {.edges = {EdgeKind::fixed, EdgeKind::vertical, EdgeKind::periodic, EdgeKind::half_cell, EdgeKind::absorbing},
          .disturbances = {DisturbanceKind::velocity, DisturbanceKind::position, DisturbanceKind::force},
          .in_plane_disturbances = false,
          .bathymetry = true,
          .wavemakers = true};
}

const std::vector<ModelInfo>& model_registry() {
  static const std::vector<ModelInfo> table = build_table();
  return table;
}

const ModelInfo* find_model(const std::string& name) {
  for (const auto& m : model_registry())
    if (m.name == name) return &m;
  return nullptr;
}

std::string model_names() {
  std::string s;
  for (const auto& m : model_registry()) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

const ModelInfo& require_model(const Scene& scene) {
  const ModelInfo* info = find_model(scene.model);
  if (!info) throw SceneError("model.kind", "'" + scene.model + "' is not one of: " + model_names());
  return *info;
}

void check_model_features(const Scene& sc, const ModelInfo& info) {
  const ModelFeatures& f = info.features;
  const std::string who = "model '" + info.name + "'";
  const char* sides[4] = {"west", "east", "south", "north"};
  for (int q = 0; q < 4; ++q) {
    const EdgeKind e = sc.params.edges[static_cast<std::size_t>(q)];
    if (std::find(f.edges.begin(), f.edges.end(), e) == f.edges.end())
      throw SceneError(std::string("boundary.") + sides[q],
                       who + " does not support '" + to_string(e) + "' edges (it supports: " +
                           list(f.edges, [](EdgeKind k) { return to_string(k); }) + ")");
  }
  for (std::size_t q = 0; q < sc.constraints.size(); ++q) {
    const auto& c = sc.constraints[q];
    const bool ok = c.kind == ConstraintKind::fixed      ? f.fixed_constraints
                    : c.kind == ConstraintKind::vertical ? f.vertical_constraints
                                                         : f.wall_constraints;
    if (!ok)
      throw SceneError("constraint[" + std::to_string(q) + "].kind",
                       who + " does not support " +
                           (c.kind == ConstraintKind::fixed      ? "fixed"
                            : c.kind == ConstraintKind::vertical ? "vertical"
                                                                 : "wall (reflecting island)") +
                           " constraints" +
                           (c.kind == ConstraintKind::wall ? " (models with walls: wave_equation, shallow_water)" : ""));
  }
  if (!sc.objects.empty() && !f.objects) throw SceneError("object[0]", who + " does not support rigid objects");
  for (std::size_t q = 0; q < sc.disturbances.size(); ++q) {
    const auto& d = sc.disturbances[q];
    const std::string key = "disturbance[" + std::to_string(q) + "]";
    if (std::find(f.disturbances.begin(), f.disturbances.end(), d.kind) == f.disturbances.end())
      throw SceneError(key + ".kind", who + " does not support '" + to_string(d.kind) + "' disturbances (it supports: " +
                                          list(f.disturbances, [](DisturbanceKind k) { return to_string(k); }) + ")");
    if (!f.in_plane_disturbances && (d.direction[0] != 0 || d.direction[1] != 0))
      throw SceneError(key + ".direction", who + " moves nodes vertically only: the direction must be (0, 0, z)");
  }
  if (sc.bathymetry.kind != BathymetryKind::flat && !f.bathymetry)
    throw SceneError("bathymetry.kind", who + " has no depth: it cannot use a '" +
                                            std::string(sc.bathymetry.kind == BathymetryKind::slope ? "slope"
                                                        : sc.bathymetry.kind == BathymetryKind::bar ? "bar"
                                                                                                    : "map") +
                                            "' bathymetry (models with depth: `wavetank models`)");
  if (!sc.wavemakers.empty() && !f.wavemakers)
    throw SceneError("wavemaker[0]", who + " does not support wave makers");
  if (sc.precision == Precision::float32 && !(f.float32 && info.make_float))
    throw SceneError("model.precision", who + " runs in double precision only");
  if (sc.precision == Precision::float64 && !f.float64)
    throw SceneError("model.precision", who + " runs in float precision only");
  if (info.check) info.check(sc);
}

}  // namespace wavetank
