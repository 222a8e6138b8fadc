// Scenes from TOML: strict (an unknown key, a wrong type or a value out of
// range is a SceneError naming the key and the allowed range), every key
// declared once in the key table (io/scene_keys.hpp), whose generated Markdown
// is the table of experiments/scenes/README.md.
#pragma once
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "models/keys.hpp"
#include "models/scene.hpp"

namespace wavetank {

// `overrides` are "dotted.key=value" strings (value in TOML syntax; a bare
// word is taken as a string), applied before validation; arrays of tables
// are addressed by index: "disturbance.0.amplitude=2".
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
Scene parse_scene(const std::string& toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {});
// The same with typed overrides ({"model.s", 0.9}: no decimal round trip),
// applied after the text ones.
Scene load_scene_with(const std::string& path, const Overrides& typed, const std::vector<std::string>& overrides = {});
Scene parse_scene_with(const std::string& toml_text, const std::string& source_name, const Overrides& typed,
                       const std::vector<std::string>& overrides = {});
// The scene of a file run by another model: the file's [model] keys other
// than precision (they belong to the file's own model) are dropped and
// model.kind is `kind`; then the overrides as above. How `wavetank advise`
// and the models experiment put every model on the same physical scene.
Scene load_scene_for_model(const std::string& path, const std::string& kind, const Overrides& typed,
                           const std::vector<std::string>& overrides = {});
// Every key at its default (the paper's Table 1 and Fig. 4 setting).
Scene default_scene();
// A [[disturbance]] with every key at its default for this scene (a kick at
// the grid centre; callers set the centre they want).
DisturbanceSpec default_disturbance(const Scene& scene);
// Range and consistency checks that need the whole scene (also run by load):
// every value against its declaration, then the cross-key rules and what the
// scene's model supports.
void validate_scene(const Scene& scene);

// Every key's value, from the key table (meta.json, `wavetank validate`).
nlohmann::json scene_to_json(const Scene& scene);

}  // namespace wavetank
