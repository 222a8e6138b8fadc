// RGB images and a minimal PNG codec on zlib (PNG spec, W3C REC-PNG):
// 8-bit truecolour, no interlace. The writer uses filter 0 (none); the
// reader undoes filters 0-4 and reads 8-bit RGB / RGBA files.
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
