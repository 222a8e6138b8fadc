// What the scene reader's files share (scene_io.cpp: reading a table by its
// key declarations and building the scene; scene_overrides.cpp: --set and
// typed overrides applied to the parsed TOML; scene_validate.cpp: every value
// against its declaration, the cross-key rules, and the JSON echo). Not an
// interface: only those files include it.
#pragma once
#include <sstream>
#include <string>
#include <toml++/toml.h>

#include "models/keys.hpp"
#include "models/scene.hpp"

namespace wavetank::scene_detail {

inline void need(bool ok, const std::string& key, const std::string& what) {
  if (!ok) throw SceneError(key, what);
}

inline std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

inline std::string qualified(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

template <class Target>
void check_range(const Key<Target>& k, double v, const std::string& key) {
  if (!k.range.contains(v)) throw SceneError(key, "must be " + k.range.text() + ", got " + fmt(v));
}

// "a.b.c=value" (value in TOML syntax; a bare word is a string) into root.
void apply_text_override(toml::table& root, const std::string& ov);
// A typed override ({"model.s", 0.9}) into root, with no decimal round trip.
void apply_typed_override(toml::table& root, const Override& ov);

}  // namespace wavetank::scene_detail
