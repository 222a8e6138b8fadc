// Where the experiment programs and benchmarks find the repository (their
// scenes, plot scripts, results/): $WAVETANK_SOURCE when set, else the source
// tree the binary was built from (compiled in by cmake/build_info.cmake), so
// a program run from any directory finds its scenes; --root overrides both
// in the experiment programs.
#pragma once
#include <cstdlib>
#include <string>

#include "io/build_info.hpp"

namespace wavetank::exp {

inline std::string source_root() {
  const char* env = std::getenv("WAVETANK_SOURCE");
  return env && *env ? std::string(env) : std::string(build_info().source_dir);
}

}  // namespace wavetank::exp
