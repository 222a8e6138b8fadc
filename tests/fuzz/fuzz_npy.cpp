// Fuzz target: the .npy header parser (io/npy.hpp), given the input as a
// file's first bytes and its size, and again as a file twice that long.
// Any input must end in an NpyError or a valid header that fits the file.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/npy.hpp"

namespace {
void check(std::string_view bytes, std::uint64_t file_size) {
  try {
    const wavetank::NpyHeader h = wavetank::parse_npy_header(bytes, file_size, "fuzz.npy");
    // what a reader then reads must lie inside the file
    if (h.data_offset > file_size || h.count > (file_size - h.data_offset) / 8) std::abort();
  } catch (const wavetank::NpyError&) {
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  check(bytes, size);
  check(bytes, 2 * static_cast<std::uint64_t>(size));
  return 0;
}
