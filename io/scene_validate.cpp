// A scene's values checked after it is built (validate_scene: every value
// against its declaration, for scenes changed after reading, then the
// cross-key rules and what the model supports) and echoed (scene_to_json:
// every key's value from the same key tables, for meta.json and `wavetank
// validate`).
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>

#include "integrators/registry.hpp"
#include "io/output_budget.hpp"
#include "io/provenance.hpp"
#include "io/scene_io.hpp"
#include "io/scene_io_detail.hpp"
#include "io/scene_keys.hpp"
#include "models/constraints.hpp"
#include "models/registry.hpp"

namespace wavetank {

using namespace scene_detail;

namespace {

// Every value of a scene, in range by its declaration (for scenes changed
// after reading).
template <class Target>
void check_values(const std::vector<Key<Target>>& keys, const Target& t, const std::string& prefix) {
  for (const auto& k : keys) {
    const KeyValue v = k.get(t);
    const std::string key = qualified(prefix, k.name);
    if (k.type == KeyType::number || k.type == KeyType::integer) {
      const double d = k.type == KeyType::number ? std::get<double>(v) : static_cast<double>(std::get<long long>(v));
      if (!std::isfinite(d)) throw SceneError(key, "must be a finite number, got " + fmt(d));
      check_range(k, d, key);
    } else if (k.type == KeyType::numbers) {
      const auto& a = std::get<std::vector<double>>(v);
      for (std::size_t q = 0; q < a.size(); ++q) {
        need(std::isfinite(a[q]), key + "[" + std::to_string(q) + "]", "must be finite");
        check_range(k, a[q], key + "[" + std::to_string(q) + "]");
      }
    }
  }
}

}  // namespace

void validate_scene(const Scene& sc) {
  const ModelInfo& model = require_model(sc);
  for (const auto& table : scene_tables()) check_values(table.keys, sc, table.table);
  check_values(model.keys, sc, "model");
  if (const IntegratorInfo* info = find_integrator(sc.time.integrator)) check_values(info->keys, sc, "integrator");
  for (std::size_t q = 0; q < sc.disturbances.size(); ++q)
    check_values(disturbance_table().keys, sc.disturbances[q], "disturbance[" + std::to_string(q) + "]");
  const auto& p = sc.params;
  need(static_cast<long long>(p.nx) * p.ny <= (1LL << 26), "grid.nx", "grid too large (nx*ny > 2^26)");
  for (std::size_t k = 0; k < sc.record.snapshots.size(); ++k)
    need(sc.record.snapshots[k] >= 0 && sc.record.snapshots[k] <= sc.time.t_end * (1 + 1e-12),
         "record.snapshots[" + std::to_string(k) + "]", "must be within [0, t_end = " + fmt(sc.time.t_end) + "]");
  check_timeline(sc);  // io/output_budget.hpp
  const double X = (p.nx - 1) * p.h, Y = (p.ny - 1) * p.h;
  for (std::size_t k = 0; k < sc.record.probes.size(); ++k) {
    const auto& q = sc.record.probes[k];
    need(q[0] >= 0 && q[0] <= X && q[1] >= 0 && q[1] <= Y, "record.probes[" + std::to_string(k) + "]",
         "is outside the grid");
  }
  // a sponge lies along its absorbing edge: it must leave half of the extent across that edge
  double across = INFINITY;
  for (int q = 0; q < 4; ++q)
    if (p.edges[static_cast<std::size_t>(q)] == EdgeKind::absorbing) across = std::min(across, q < 2 ? X : Y);
  if (std::isfinite(across))
    need(sc.sponge.width < 0.5 * across, "boundary.sponge_width",
         "the sponge layer (" + fmt(sc.sponge.width) + ") must be narrower than half the grid across its edge (" +
             fmt(0.5 * across) + ")");
  if (sc.bathymetry.kind == BathymetryKind::slope)
    need(sc.bathymetry.x_end > sc.bathymetry.x_start, "bathymetry.x_end", "a slope needs x_end > x_start");
  for (std::size_t q = 0; q < sc.wavemakers.size(); ++q)
    check_values(wavemaker_table().keys, sc.wavemakers[q], "wavemaker[" + std::to_string(q) + "]");
  for (int axis = 0; axis < 2; ++axis) {
    const bool a = p.edges[2 * axis] == EdgeKind::periodic, b = p.edges[2 * axis + 1] == EdgeKind::periodic;
    need(a == b, axis == 0 ? "boundary.west" : "boundary.south",
         std::string("periodic must be set on both ") + (axis == 0 ? "west and east" : "south and north") +
             " edges");
  }
  // node-level consistency (contradicting constraints, masks), then what the model supports
  Constraints cons(p, sc);
  check_model_features(sc, model);
}

namespace {

nlohmann::json to_json(const KeyValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

template <class Target>
void keys_json(nlohmann::json& j, const std::vector<Key<Target>>& keys, const Target& t) {
  for (const auto& k : keys)
    if (k.echo) j[k.name] = to_json(k.get(t));
}

template <class Spec>
nlohmann::json array_json(const KeyTable<Spec>& table, const std::vector<Spec>& items) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& it : items) {
    nlohmann::json j = nlohmann::json::object();
    keys_json(j, table.keys, it);
    a.push_back(j);
  }
  return a;
}

}  // namespace

nlohmann::json scene_to_json(const Scene& sc) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& table : scene_tables()) {
    if (table.table.empty()) {
      keys_json(j, table.keys, sc);
      continue;
    }
    nlohmann::json t = nlohmann::json::object();
    keys_json(t, table.keys, sc);
    if (table.table == "model") keys_json(t, require_model(sc).keys, sc);
    if (table.table == "integrator")
      if (const IntegratorInfo* info = find_integrator(sc.time.integrator)) keys_json(t, info->keys, sc);
    j[table.table] = t;
  }
  j["source"] = valid_utf8(sc.source);  // a path may hold any bytes; JSON only UTF-8
  j["constraint"] = array_json(constraint_table(), sc.constraints);
  j["object"] = array_json(object_table(), sc.objects);
  j["disturbance"] = array_json(disturbance_table(), sc.disturbances);
  j["wavemaker"] = array_json(wavemaker_table(), sc.wavemakers);
  return j;
}

}  // namespace wavetank
