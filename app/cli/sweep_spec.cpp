// The sweep file: read strictly (every key known, every type checked, named
// when refused), expanded into runs (the Cartesian product of the axes, a
// zipped axis counting as one), and each run's scene resolved through the
// scene reader's typed overrides, exactly as `simulate --set` would.
#include <sstream>
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "app/cli/sweep.hpp"
#include "io/output_budget.hpp"
#include "io/scene_io.hpp"
#include "io/toml_guard.hpp"
#include "reference/linear_reference.hpp"
#include "run/check.hpp"

namespace fs = std::filesystem;

namespace wavetank::sweep {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& what) {
  throw SweepError(file + ": " + key + ": " + what);
}

// A TOML value as a typed override value; a value no scene key can take
// (a table, a date, a mixed array) is refused naming the key.
KeyValue key_value(const toml::node& n, const std::string& file, const std::string& key) {
  if (const auto* i = n.as_integer()) return static_cast<long long>(i->get());
  if (const auto* d = n.as_floating_point()) return d->get();
  if (const auto* b = n.as_boolean()) return b->get();
  if (const auto* s = n.as_string()) return s->get();
  if (const auto* a = n.as_array()) {
    auto number = [&](const toml::node& e) -> double {
      if (const auto* i = e.as_integer()) return static_cast<double>(i->get());
      if (const auto* d = e.as_floating_point()) return d->get();
      fail(file, key, "an array value must hold numbers or arrays of numbers");
    };
    if (!a->empty() && a->front().is_array()) {
      std::vector<std::vector<double>> rows;
      for (const auto& r : *a) {
        if (!r.is_array()) fail(file, key, "an array of arrays must hold only arrays");
        std::vector<double> row;
        for (const auto& e : *r.as_array()) row.push_back(number(e));
        rows.push_back(std::move(row));
      }
      return rows;
    }
    std::vector<double> v;
    for (const auto& e : *a) v.push_back(number(e));
    return v;
  }
  fail(file, key, "is not a value a scene key can take (a number, integer, boolean, string or array)");
}

void check_known(const toml::table& t, const std::set<std::string>& known, const std::string& file,
                 const std::string& where) {
  for (const auto& [k, v] : t)
    if (!known.count(std::string(k.str()))) {
      std::string names;
      for (const auto& n : known) names += (names.empty() ? "" : ", ") + n;
      fail(file, where + std::string(k.str()), "unknown key (known here: " + names + ")");
    }
}

// [set]: dotted keys (quoted, or as nested tables) -> typed overrides.
void flatten(const toml::table& t, const std::string& prefix, const std::string& file, Overrides& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    if (const auto* sub = v.as_table()) flatten(*sub, key + ".", file, out);
    else out.push_back({key, key_value(v, file, "set." + key)});
  }
}

Axis read_axis(const toml::table& t, const std::string& file, const std::string& where) {
  check_known(t, {"key", "keys", "values"}, file, where + ".");
  Axis ax;
  const bool zipped = t.contains("keys");
  if (zipped == t.contains("key")) fail(file, where, "give either key = \"table.key\" or keys = [...] (zipped)");
  if (zipped) {
    const auto* ks = t["keys"].as_array();
    if (!ks || ks->empty()) fail(file, where + ".keys", "must be a non-empty array of key names");
    for (const auto& k : *ks) {
      if (!k.is_string()) fail(file, where + ".keys", "must hold key names (strings)");
      ax.keys.push_back(k.as_string()->get());
    }
  } else {
    const auto* k = t["key"].as_string();
    if (!k) fail(file, where + ".key", "must be a key name (a string, e.g. \"time.dt\")");
    ax.keys.push_back(k->get());
  }
  for (const auto& k : ax.keys) {
    if (k.empty()) fail(file, where, "an empty key name");
    dotted_key_depth(k, where);  // as an override's key: no deeper than a scene can nest
  }
  const auto* vs = t["values"].as_array();
  if (!vs || vs->empty()) fail(file, where + ".values", "must be a non-empty array");
  for (std::size_t e = 0; e < vs->size(); ++e) {
    const std::string at = where + ".values[" + std::to_string(e) + "]";
    std::vector<KeyValue> entry;
    if (zipped) {
      const auto* tuple = (*vs)[e].as_array();
      if (!tuple || tuple->size() != ax.keys.size())
        fail(file, at, "a zipped axis needs one value per key (" + std::to_string(ax.keys.size()) + ")");
      for (std::size_t q = 0; q < tuple->size(); ++q) entry.push_back(key_value((*tuple)[q], file, at));
    } else {
      entry.push_back(key_value((*vs)[e], file, at));
    }
    ax.values.push_back(std::move(entry));
  }
  return ax;
}

}  // namespace

std::vector<std::string> Spec::axis_keys() const { return sweep::axis_keys(axes); }

Spec read_spec(const std::string& path) {
  Spec spec;
  spec.file = path;
  std::string text;
  try {
    text = read_scene_text(path);  // a regular file of bounded size, like a scene
    check_toml_nesting(text, path);
  } catch (const SceneError& e) {
    throw SweepError(e.what());
  }
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << path << ": " << e.description() << " (line " << e.source().begin.line << ")";
    throw SweepError(m.str());
  }
  check_known(root, {"name", "description", "scene", "set", "axis", "compare"}, path, "");
  spec.name = root["name"].value_or(fs::path(path).stem().string());
  spec.description = root["description"].value_or(std::string());
  if (root.contains("name") && !root["name"].is_string()) fail(path, "name", "must be a string");
  if (root.contains("description") && !root["description"].is_string()) fail(path, "description", "must be a string");

  const toml::node* scene = root.get("scene");
  if (!scene) fail(path, "scene", "missing: a scene file (scene = \"path\", relative to this file) or a [scene] table");
  if (const auto* s = scene->as_string()) {
    fs::path p = s->get();
    if (p.is_relative()) p = fs::absolute(path).parent_path() / p;
    spec.scene_path = p.lexically_normal().string();
    try {
      spec.scene_text = read_scene_text(spec.scene_path);
    } catch (const SceneError& e) {
      fail(path, "scene", e.what());
    }
  } else if (const auto* t = scene->as_table()) {
    std::ostringstream ss;
    ss << *t;
    spec.scene_text = ss.str();
  } else {
    fail(path, "scene", "must be a file name (string) or a table");
  }

  if (const toml::node* set = root.get("set")) {
    if (!set->is_table()) fail(path, "set", "must be a table of scene keys (e.g. \"time.t_end\" = 10.0)");
    flatten(*set->as_table(), "", path, spec.set);
  }
  if (const toml::node* axes = root.get("axis")) {
    const auto* arr = axes->as_array();
    if (!arr || !arr->is_array_of_tables()) fail(path, "axis", "must be an array of tables ([[axis]])");
    for (std::size_t a = 0; a < arr->size(); ++a)
      spec.axes.push_back(read_axis(*(*arr)[a].as_table(), path, "axis[" + std::to_string(a) + "]"));
  }
  check_axis_keys(spec.axes, path);
  if (const toml::node* cmp = root.get("compare")) {
    const auto* t = cmp->as_table();
    if (!t) fail(path, "compare", "must be a table");
    check_known(*t, {"reference"}, path, "compare.");
    const auto* ref = t->get("reference");
    ReferenceKind kind;
    if (!ref || !ref->is_string() || !parse_reference_kind(ref->as_string()->get(), kind) ||
        kind == ReferenceKind::ocean)
      fail(path, "compare.reference", "must be one of: lattice, scheme, membrane, water");
    spec.reference = ref->as_string()->get();
  }
  spec.plan_hash = fnv1a_hex(text + '\0' + spec.scene_text);
  spec.runs = expand(spec.set, spec.axes, spec.file);  // the engine's expansion (run/sweep_plan.hpp)
  return spec;
}

Scene run_scene_of(const Spec& spec, const Run& run, double max_output_bytes) {
  const std::string source = spec.scene_path.empty() ? spec.file + " [scene]" : spec.scene_path;
  std::string kind;
  for (const auto& ov : run.set)
    if (ov.key == "model.kind" && std::holds_alternative<std::string>(ov.value)) kind = std::get<std::string>(ov.value);
  try {
    Scene sc;
    if (kind.empty()) {
      sc = parse_scene_with(spec.scene_text, source, run.set);
    } else if (!spec.scene_path.empty()) {
      // another model on the same physical scene: the file's [model] keys are its own model's
      sc = load_scene_for_model(spec.scene_path, kind, run.set);
    } else {  // the same rule for an inline base (load_scene_for_model reads only files)
      toml::table root = toml::parse(spec.scene_text, source);
      toml::table model;
      if (const auto* m = root["model"].as_table())
        if (const auto* p = m->get("precision")) model.insert("precision", *p);
      model.insert("kind", kind);
      root.insert_or_assign("model", std::move(model));
      std::ostringstream ss;
      ss << root;
      sc = parse_scene_with(ss.str(), source, run.set);
    }
    check_runnable(sc);
    check_output_size(sc, max_output_bytes);
    if (!spec.reference.empty()) {  // the reference refuses what it cannot solve, before any run
      ReferenceKind rk{};
      parse_reference_kind(spec.reference, rk);
      LinearReference probe(sc, rk);
    }
    return sc;
  } catch (const SceneError& e) {
    throw SweepError(spec.file + ": run " + run.id + ": scene error: " + e.what());
  } catch (const toml::parse_error& e) {
    throw SweepError(spec.file + ": [scene]: " + std::string(e.description()));
  }
}

bool parse_shard(const std::string& text, std::size_t& i, std::size_t& n) {
  const auto slash = text.find('/');
  auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 10 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (slash == std::string::npos || !digits(text.substr(0, slash)) || !digits(text.substr(slash + 1))) return false;
  i = std::stoul(text.substr(0, slash));
  n = std::stoul(text.substr(slash + 1));
  return n >= 1 && i < n;
}

std::vector<const Run*> shard_runs(const Spec& spec, std::size_t i, std::size_t n) {
  std::vector<const Run*> out;
  for (const auto& r : spec.runs)
    if (r.index % n == i) out.push_back(&r);
  return out;
}

nlohmann::json plan_json(const Spec& spec) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : spec.runs) {
    nlohmann::json values = nlohmann::json::object();
    for (const auto& [k, v] : r.values) values[k] = v;
    runs.push_back({{"id", r.id}, {"index", r.index}, {"values", values}});
  }
  return {{"written_by", "wavetank"}, {"kind", "sweep"},       {"name", spec.name},
          {"sweep_file", fs::absolute(spec.file).lexically_normal().string()},
          {"scene", spec.scene_path}, {"plan_hash", spec.plan_hash}, {"axis_keys", spec.axis_keys()},
          {"compare", spec.reference}, {"runs", runs}};
}

}  // namespace wavetank::sweep
