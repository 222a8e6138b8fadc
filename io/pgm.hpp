// PGM images (P2 text, P5 binary, 8-bit) for constraint masks. The reader
// validates before it allocates: the magic, a header of positive integers,
// the size the caller expects (the grid), the depth, and for P5 the file's
// length against width x height; a bad file is a std::runtime_error naming
// the file and the problem.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace wavetank {

struct GrayImage {
  int width = 0, height = 0;
  int maxval = 255;
  std::vector<std::uint8_t> pixels;  // row-major, row 0 at the top
};

// expect_w, expect_h > 0: the image must have exactly this size.
GrayImage read_pgm(const std::string& path, int expect_w, int expect_h);

}  // namespace wavetank
