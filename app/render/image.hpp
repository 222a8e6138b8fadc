// RGB images and their PNG files (libpng, png.cpp): the writer writes 8-bit
// truecolour, non-interlaced; the reader takes any PNG (palette, grey,
// 16-bit, alpha, interlaced) into 8-bit RGB, alpha dropped, and throws
// std::runtime_error naming the file on a bad or oversized one.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace wavetank {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 per pixel, rows top to bottom
  const std::uint8_t* at(int x, int y) const { return &rgb[3 * (static_cast<std::size_t>(y) * width + x)]; }
};

// Writes PATH (directly: callers that need an atomic or checked write give a
// path from io::OutputDir or io::OutputFile), with a tEXt chunk "Comment" =
// "written by wavetank"; throws std::runtime_error on failure.
void write_png(const std::string& path, const Image& img);
Image read_png(const std::string& path);
// Is PATH a PNG carrying the tEXt chunk that write_png writes?
bool is_wavetank_png(const std::string& path);

}  // namespace wavetank
