// Scenes from TOML, read through the key table (io/scene_keys.hpp): every
// key is looked up by its declaration, type-checked, range-checked (numbers
// finite; integers as 64-bit before narrowing) and bound; anything not
// declared is an unknown key. Cross-key rules (snapshots within t_end, probes
// inside the grid, paired periodic edges, what the model supports, node-level
// constraint consistency) are checked by validate_scene (scene_validate.cpp,
// with the JSON echo); --set and typed overrides are applied to the parsed
// TOML before the scene is built (scene_overrides.cpp). The three share the
// helpers of scene_io_detail.hpp.
#include "io/scene_io.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "integrators/registry.hpp"
#include "io/pgm.hpp"
#include "io/provenance.hpp"
#include "io/scene_io_detail.hpp"
#include "io/scene_keys.hpp"
#include "io/toml_guard.hpp"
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

using namespace scene_detail;

namespace {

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

}  // namespace wavetank
