// Scenes from TOML, read through the key table (io/scene_keys.hpp): every
// key is looked up by its declaration, type-checked, range-checked (numbers
// finite; integers as 64-bit before narrowing) and bound; anything not
// declared is an unknown key. Cross-key rules (snapshots within t_end, probes
// inside the grid, paired periodic edges, what the model supports, node-level
// constraint consistency) are checked by validate_scene. One file over the
// ~400-line guide: the reader, the validation and the JSON echo walk the same
// key tables and share their helpers.
#include "io/scene_io.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "integrators/registry.hpp"
#include "io/output_budget.hpp"
#include "io/pgm.hpp"
#include "io/provenance.hpp"
#include "io/scene_keys.hpp"
#include "io/toml_guard.hpp"
#include "models/constraints.hpp"
#include "models/registry.hpp"

namespace wavetank {

const char* to_string(EdgeKind k) {
  switch (k) {
    case EdgeKind::fixed: return "fixed";
    case EdgeKind::vertical: return "vertical";
    case EdgeKind::periodic: return "periodic";
    case EdgeKind::half_cell: return "half_cell";
    case EdgeKind::absorbing: return "absorbing";
    case EdgeKind::free: return "free";
  }
  return "?";
}
const char* to_string(InvSqrtKind k) { return k == InvSqrtKind::exact ? "exact" : "fast"; }
bool parse_edge_kind(const std::string& s, EdgeKind& out) {
  if (s == "fixed") out = EdgeKind::fixed;
  else if (s == "vertical") out = EdgeKind::vertical;
  else if (s == "periodic") out = EdgeKind::periodic;
  else if (s == "half_cell") out = EdgeKind::half_cell;
  else if (s == "absorbing") out = EdgeKind::absorbing;
  else if (s == "free") out = EdgeKind::free;
  else return false;
  return true;
}

namespace {

void need(bool ok, const std::string& key, const std::string& what) {
  if (!ok) throw SceneError(key, what);
}

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string qualified(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

// ---- reading one value by its declaration -----------------------------------

std::optional<double> as_number(const toml::node& n) {
  if (auto v = n.value_exact<double>()) return *v;
  if (auto v = n.value_exact<int64_t>()) return static_cast<double>(*v);
  return std::nullopt;
}

double finite_number(const toml::node& n, const std::string& key) {
  const auto v = as_number(n);
  if (!v) throw SceneError(key, "must be a number");
  if (!std::isfinite(*v)) throw SceneError(key, "must be a finite number, got " + fmt(*v));
  return *v;
}

std::vector<double> number_array(const toml::node& n, const std::string& key, std::size_t length) {
  const auto* arr = n.as_array();
  if (!arr || (length && arr->size() != length))
    throw SceneError(key, length ? "must be an array of " + std::to_string(length) + " numbers"
                                 : std::string("must be an array of numbers"));
  std::vector<double> out;
  out.reserve(arr->size());
  for (std::size_t q = 0; q < arr->size(); ++q) {
    const auto v = as_number((*arr)[q]);
    if (!v) throw SceneError(key, "must contain numbers only");
    if (!std::isfinite(*v)) throw SceneError(key + "[" + std::to_string(q) + "]", "must be finite, got " + fmt(*v));
    out.push_back(*v);
  }
  return out;
}

template <class Target>
void check_range(const Key<Target>& k, double v, const std::string& key) {
  if (!k.range.contains(v)) throw SceneError(key, "must be " + k.range.text() + ", got " + fmt(v));
}

template <class Target>
KeyValue read_value(const toml::node& n, const Key<Target>& k, const std::string& key) {
  switch (k.type) {
    case KeyType::number: {
      const double v = finite_number(n, key);
      check_range(k, v, key);
      return v;
    }
    case KeyType::integer: {
      const auto v = n.value_exact<int64_t>();
      if (!v) throw SceneError(key, "must be an integer");
      if (!k.range.contains(static_cast<double>(*v)))
        throw SceneError(key, "must be " + k.range.text() + ", got " + std::to_string(*v));
      return static_cast<long long>(*v);
    }
    case KeyType::boolean: {
      const auto v = n.value_exact<bool>();
      if (!v) throw SceneError(key, "must be true or false");
      return *v;
    }
    case KeyType::text:
    case KeyType::choice: {
      const auto v = n.value_exact<std::string>();
      if (!v) throw SceneError(key, "must be a string");
      if (valid_utf8(*v) != *v) throw SceneError(key, "must be valid UTF-8 text");
      if (k.type == KeyType::choice) {
        bool ok = false;
        for (const auto& c : k.choices) ok = ok || c == *v;
        if (!ok) {
          std::string list;
          for (const auto& c : k.choices) list += (list.empty() ? "" : ", ") + c;
          throw SceneError(key, "'" + *v + "' is not one of: " + list);
        }
      }
      return *v;
    }
    case KeyType::numbers: {
      auto v = number_array(n, key, k.length);
      for (std::size_t q = 0; q < v.size(); ++q) check_range(k, v[q], key + "[" + std::to_string(q) + "]");
      return v;
    }
    case KeyType::rows: {
      const auto* arr = n.as_array();
      if (!arr) throw SceneError(key, "must be an array of arrays");
      std::vector<std::vector<double>> out;
      for (std::size_t r = 0; r < arr->size(); ++r) {
        const std::string rk = key + "[" + std::to_string(r) + "]";
        auto row = number_array((*arr)[r], rk, k.length);
        for (double v : row) check_range(k, v, rk);
        out.push_back(std::move(row));
      }
      return out;
    }
  }
  throw SceneError(key, "unsupported key type");
}

// Reads `keys` from table `t` into `target` (defaults where absent, derived
// from the scene read so far where declared so); `scene` is the scene being
// built (the same object as target for the scene's own tables).
template <class Target>
void read_keys(const toml::table& t, const std::string& prefix, const std::vector<Key<Target>>& keys, Target& target,
               const Scene& scene, std::set<std::string>& used) {
  for (const auto& k : keys) {
    used.insert(k.name);
    const toml::node* n = t.get(k.name);
    if (n) k.set(target, read_value(*n, k, qualified(prefix, k.name)));
    else k.set(target, k.derive ? k.derive(scene, target) : k.def);
  }
}

void reject_unknown(const toml::table& t, const std::string& prefix, const std::set<std::string>& used) {
  for (const auto& [k, v] : t) {
    const std::string ks(k.str());
    if (!used.count(ks)) throw SceneError(qualified(prefix, ks), "unknown key");
  }
}

const toml::table& subtable(const toml::table& root, const std::string& name, const toml::table& empty) {
  const auto* n = root.get(name);
  if (!n) return empty;
  const auto* t = n->as_table();
  if (!t) throw SceneError(name, "must be a table ([" + name + "])");
  return *t;
}

const toml::array* table_array(const toml::table& root, const std::string& name) {
  const auto* n = root.get(name);
  if (!n) return nullptr;
  const auto* a = n->as_array();
  if (!a || !a->is_array_of_tables()) throw SceneError(name, "must be an array of tables ([[" + name + "]])");
  return a;
}

template <class Spec>
std::vector<Spec> read_array(const toml::table& root, const KeyTable<Spec>& table, const Scene& sc,
                             const std::function<void(Spec&, const std::string&)>& check) {
  std::vector<Spec> out;
  const auto* arr = table_array(root, table.table);
  if (!arr) return out;
  for (std::size_t q = 0; q < arr->size(); ++q) {
    const std::string prefix = table.table + "[" + std::to_string(q) + "]";
    const toml::table& t = *(*arr)[q].as_table();
    Spec s{};
    std::set<std::string> used;
    read_keys(t, prefix, table.keys, s, sc, used);
    reject_unknown(t, prefix, used);
    check(s, prefix);
    out.push_back(std::move(s));
  }
  return out;
}

// ---- overrides ----------------------------------------------------------------

toml::node* override_parent(toml::table& root, const std::string& path, std::string& leaf) {
  dotted_key_depth(path, path.size() > 60 ? path.substr(0, 60) + "..." : path);
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  if (parts.empty() || parts.back().empty()) throw SceneError(path, "override must look like key=value");
  toml::node* cur = &root;
  for (std::size_t q = 0; q + 1 < parts.size(); ++q) {
    const auto& part = parts[q];
    if (auto* t = cur->as_table()) {
      if (!t->contains(part)) t->insert(part, toml::table{});
      cur = t->get(part);
    } else if (auto* a = cur->as_array()) {
      std::size_t idx = 0;
      try {
        idx = std::stoul(part);
      } catch (...) {
        throw SceneError(path, "'" + part + "' must be an index into the array");
      }
      if (idx >= a->size()) throw SceneError(path, "index " + part + " is past the end of the array");
      cur = a->get(idx);
    } else {
      throw SceneError(path, "'" + part + "' is not a table");
    }
  }
  if (!cur->as_table()) throw SceneError(path, "parent is not a table");
  leaf = parts.back();
  return cur;
}

void apply_text_override(toml::table& root, const std::string& ov) {
  const auto eq = ov.find('=');
  if (eq == std::string::npos || eq == 0) throw SceneError(ov, "override must look like key=value");
  const std::string path = ov.substr(0, eq), value = ov.substr(eq + 1);
  // parse the value as TOML; a bare word becomes a string
  toml::table vt;
  check_toml_nesting("v = " + value, path);
  try {
    vt = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    vt = toml::table{{"v", value}};
  }
  std::string leaf;
  override_parent(root, path, leaf)->as_table()->insert_or_assign(leaf, *vt.get("v"));
}

toml::array to_toml_array(const std::vector<double>& v) {
  toml::array a;
  for (double d : v) a.push_back(d);
  return a;
}

void apply_typed_override(toml::table& root, const Override& ov) {
  std::string leaf;
  toml::table& t = *override_parent(root, ov.key, leaf)->as_table();
  std::visit(
      [&](const auto& v) {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, long long>) t.insert_or_assign(leaf, static_cast<int64_t>(v));
        else if constexpr (std::is_same_v<V, std::vector<double>>) t.insert_or_assign(leaf, to_toml_array(v));
        else if constexpr (std::is_same_v<V, std::vector<std::vector<double>>>) {
          toml::array a;
          for (const auto& row : v) a.push_back(to_toml_array(row));
          t.insert_or_assign(leaf, std::move(a));
        } else {
          t.insert_or_assign(leaf, v);
        }
      },
      ov.value);
}

// ---- the whole scene ------------------------------------------------------------

Scene build(const toml::table& root, const std::string& source) {
  Scene sc;
  sc.source = source;
  const toml::table empty;
  std::set<std::string> top_used;
  for (const auto& table : scene_tables()) {
    if (table.table.empty()) {
      read_keys(root, "", table.keys, sc, sc, top_used);
      continue;
    }
    top_used.insert(table.table);
    const toml::table& t = subtable(root, table.table, empty);
    std::set<std::string> used;
    read_keys(t, table.table, table.keys, sc, sc, used);
    if (table.table == "model") read_keys(t, "model", require_model(sc).keys, sc, sc, used);
    if (table.table == "integrator") {
      const IntegratorInfo* info = find_integrator(sc.time.integrator);
      if (!info && !t.empty())
        throw SceneError("time.integrator", "unknown integrator '" + sc.time.integrator + "'; known: " +
                                                integrator_names());
      if (info) read_keys(t, "integrator", info->keys, sc, sc, used);
    }
    reject_unknown(t, table.table, used);
    if (table.table == "grid") {  // the grid first: later keys (centres, probes) are checked against it
      need(static_cast<long long>(sc.params.nx) * sc.params.ny <= (1LL << 26), "grid.nx",
           "grid too large (nx*ny = " + std::to_string(static_cast<long long>(sc.params.nx) * sc.params.ny) +
               " > 2^26)");
    }
  }
  for (const char* a : {"constraint", "object", "disturbance", "wavemaker"}) top_used.insert(a);
  reject_unknown(root, "", top_used);

  const double X = (sc.params.nx - 1) * sc.params.h, Y = (sc.params.ny - 1) * sc.params.h;
  sc.constraints = read_array<ConstraintSpec>(root, constraint_table(), sc, [&](ConstraintSpec& s, const std::string& p) {
    if (s.shape == ShapeKind::disc) need(s.radius > 0, p + ".radius", "a disc needs radius > 0");
    if (s.shape == ShapeKind::rect)
      need(s.max[0] >= s.min[0] && s.max[1] >= s.min[1], p + ".max", "a rect needs max >= min");
    if (s.shape == ShapeKind::mask) {
      need(!s.mask_file.empty(), p + ".file", "a mask needs file = \"image.pgm\"");
      // relative to the scene file
      if (s.mask_file[0] != '/' && source.find('/') != std::string::npos)
        s.mask_file = source.substr(0, source.rfind('/') + 1) + s.mask_file;
      GrayImage img;
      try {
        img = read_pgm(s.mask_file, sc.params.nx, sc.params.ny);
      } catch (const std::runtime_error& e) {
        throw SceneError(p + ".file", e.what());
      }
      // image row 0 is the top: the north edge (j = ny - 1); dark = constrained
      s.mask.assign(img.pixels.size(), 0);
      for (int j = 0; j < sc.params.ny; ++j)
        for (int i = 0; i < sc.params.nx; ++i)
          s.mask[static_cast<std::size_t>(j) * sc.params.nx + i] =
              img.pixels[static_cast<std::size_t>(sc.params.ny - 1 - j) * img.width + i] * 2 < img.maxval + 1;
    }
  });
  sc.objects = read_array<ObjectSpec>(root, object_table(), sc, [](ObjectSpec& s, const std::string& p) {
    need(!s.path.empty(), p + ".path", "an object needs a path of [t, x, y, z] keyframes");
    for (std::size_t k = 1; k < s.path.size(); ++k)
      need(s.path[k][0] > s.path[k - 1][0], p + ".path", "keyframe times must increase");
  });
  sc.disturbances = read_array<DisturbanceSpec>(root, disturbance_table(), sc, [&](DisturbanceSpec& s, const std::string& p) {
    need(s.center[0] >= 0 && s.center[0] <= X && s.center[1] >= 0 && s.center[1] <= Y, p + ".center",
         "(" + fmt(s.center[0]) + ", " + fmt(s.center[1]) + ") is outside the grid [0, " + fmt(X) + "] x [0, " +
             fmt(Y) + "]");
    if (s.kind == DisturbanceKind::force) need(s.duration > 0, p + ".duration", "a force needs duration > 0");
  });
  sc.wavemakers = read_array<WavemakerSpec>(root, wavemaker_table(), sc, [&](WavemakerSpec& w, const std::string& p) {
    need(sc.params.edges[static_cast<std::size_t>(w.edge)] != EdgeKind::periodic, p + ".edge",
         "a wave maker needs a wall: the " + std::string(to_string(sc.params.edges[static_cast<std::size_t>(w.edge)])) +
             " edge it names is periodic");
  });
  if (sc.bathymetry.kind == BathymetryKind::map) {
    auto& b = sc.bathymetry;
    need(!b.file.empty(), "bathymetry.file", "a map needs file = \"depth.pgm\"");
    if (b.file[0] != '/' && source.find('/') != std::string::npos)
      b.file = source.substr(0, source.rfind('/') + 1) + b.file;
    GrayImage img;
    try {
      img = read_pgm(b.file, sc.params.nx, sc.params.ny);
    } catch (const std::runtime_error& e) {
      throw SceneError("bathymetry.file", e.what());
    }
    b.map.assign(img.pixels.size(), 0.0);  // row j = 0 south; image row 0 is the north edge
    for (int j = 0; j < sc.params.ny; ++j)
      for (int i = 0; i < sc.params.nx; ++i)
        b.map[static_cast<std::size_t>(j) * sc.params.nx + i] =
            double(img.pixels[static_cast<std::size_t>(sc.params.ny - 1 - j) * img.width + i]) / img.maxval;
  }
  validate_scene(sc);
  return sc;
}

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
Scene parse_for(const std::string& text, const std::string& source, const Overrides& typed,
                const std::vector<std::string>& overrides, const std::string* kind) {
  toml::table root;
  if (text.size() > kMaxSceneBytes)
    throw SceneError(source, "is " + std::to_string(text.size()) + " bytes, more than a scene file may be (" +
                                 std::to_string(kMaxSceneBytes) + ")");
  check_toml_nesting(text, source);  // toml++ recurses on nesting: refused before it parses
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << e.description() << " (line " << e.source().begin.line << ")";
    throw SceneError(source, m.str());
  }
  if (kind) {  // the file's [model] keys belong to its own model: keep only the precision
    toml::table model;
    if (const auto* m = root["model"].as_table())
      if (const auto* p = m->get("precision")) model.insert("precision", *p);
    model.insert("kind", *kind);
    root.insert_or_assign("model", std::move(model));
  }
  for (const auto& ov : overrides) apply_text_override(root, ov);
  for (const auto& ov : typed) apply_typed_override(root, ov);
  return build(root, source);
}
}  // namespace

Scene parse_scene_with(const std::string& text, const std::string& source, const Overrides& typed,
                       const std::vector<std::string>& overrides) {
  return parse_for(text, source, typed, overrides, nullptr);
}

Scene parse_scene(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  return parse_scene_with(text, source, {}, overrides);
}

Scene load_scene_with(const std::string& path, const Overrides& typed, const std::vector<std::string>& overrides) {
  return parse_scene_with(read_scene_text(path), path, typed, overrides);
}

Scene load_scene_for_model(const std::string& path, const std::string& kind, const Overrides& typed,
                           const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError(path, "cannot read scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_for(ss.str(), path, typed, overrides, &kind);
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return load_scene_with(path, {}, overrides);
}

Scene default_scene() { return parse_scene("", "defaults"); }

DisturbanceSpec default_disturbance(const Scene& scene) {
  DisturbanceSpec d{};
  std::set<std::string> used;
  read_keys(toml::table{}, "disturbance", disturbance_table().keys, d, scene, used);
  return d;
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
