// Fuzz target: the PGM mask reader (io/pgm.hpp), which reads a path: the
// input goes to one temporary file, read against a small and a large grid.
// Any input must end in a std::runtime_error or an image of the grid's size.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "io/pgm.hpp"

namespace {
const std::string& scratch() {
  static const std::string path = [] {
    const char* tmp = std::getenv("TMPDIR");
    return std::string(tmp && *tmp ? tmp : "/tmp") + "/wavetank-fuzz-pgm-" + std::to_string(::getpid()) + ".pgm";
  }();
  return path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(scratch().c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  for (int n : {4, 3000}) {
    try {
      const wavetank::GrayImage img = wavetank::read_pgm(scratch(), n, n);
      if (img.width != n || img.height != n || img.pixels.size() != static_cast<std::size_t>(n) * n) std::abort();
    } catch (const std::runtime_error&) {
    }
  }
  std::remove(scratch().c_str());
  return 0;
}
