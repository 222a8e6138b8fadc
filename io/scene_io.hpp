// Scenes from TOML: strict (an unknown key, a wrong type or a value out of
// range is a SceneError naming the key and the allowed range), defaults from
// the paper. Every key is documented in experiments/scenes/README.md.
#pragma once
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "models/scene.hpp"

namespace wavetank {

// `overrides` are "dotted.key=value" strings (value in TOML syntax; a bare
// word is taken as a string), applied before validation; arrays of tables
// are addressed by index: "disturbance.0.amplitude=2".
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
Scene parse_scene(const std::string& toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {});
// Range and consistency checks that need the whole scene (also run by load).
void validate_scene(const Scene& scene);

nlohmann::json scene_to_json(const Scene& scene);

}  // namespace wavetank
