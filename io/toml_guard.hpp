// What is checked before a scene's TOML text reaches the parser (toml++
// recurses on nesting and overflows the stack on a file of thousands of
// dotted keys or nested table headers): a linear scan of the text, aware of
// strings and comments, that refuses nesting deeper than kMaxTomlDepth
// levels, counting the parts of a dotted key, those of the [table] header it
// sits under, and the inline tables and arrays around it. A scene needs a
// handful of levels.
#pragma once
#include <string>
#include <string_view>

namespace wavetank {

inline constexpr int kMaxTomlDepth = 32;
inline constexpr std::size_t kMaxSceneBytes = 16u << 20;  // a scene file is a few kilobytes

// The text of a scene file: SceneError(path, ...) unless it is a regular
// file (not a directory, a device or a pipe) of at most kMaxSceneBytes.
std::string read_scene_text(const std::string& path);
// Throws SceneError(source, "line N: ...") when `text` nests deeper than
// kMaxTomlDepth levels.
void check_toml_nesting(std::string_view text, const std::string& source);
// The number of parts of the dotted key `key` ("a.b.c" = 3; quoted parts
// may hold dots); refuses more than kMaxTomlDepth (an override's key).
int dotted_key_depth(std::string_view key, const std::string& what);

}  // namespace wavetank
