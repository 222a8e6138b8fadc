// Overrides onto a parsed scene, before it is built: "dotted.key=value"
// strings (--set; value in TOML syntax, a bare word a string; arrays of
// tables addressed by index, "disturbance.0.amplitude=2") and typed values
// (no decimal round trip). Missing tables on the way are created, so a key
// the file leaves at its default can be set.
#include <cstdint>
#include <sstream>
#include <string>
#include <toml++/toml.h>
#include <type_traits>
#include <variant>
#include <vector>

#include "io/scene_io_detail.hpp"
#include "io/scene_keys.hpp"
#include "io/toml_guard.hpp"

namespace wavetank::scene_detail {

namespace {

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

toml::array to_toml_array(const std::vector<double>& v) {
  toml::array a;
  for (double d : v) a.push_back(d);
  return a;
}

}  // namespace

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

}  // namespace wavetank::scene_detail
