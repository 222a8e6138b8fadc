// Fuzz target: the scene reader (TOML nesting guard, toml++, the key table,
// validation). Any input must end in a SceneError or a parse error, never a
// crash, a hang or a sanitizer report. Built for libFuzzer in a clang build
// with -DWAVETANK_FUZZ=ON (ctest -L fuzz), and in every build as a replay of
// the committed corpus (tests/fuzz/replay_main.cpp).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "io/scene_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)wavetank::parse_scene(text, "fuzz.toml");
  } catch (const std::exception&) {  // a refusal is the expected outcome
  }
  return 0;
}
