#include "io/pgm.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace wavetank {

namespace {

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw std::runtime_error("mask image '" + path + "': " + what);
}

// One header or P2 value: digits only, at most 9 of them (no overflow).
int next_int(std::istream& in, const std::string& path, const char* what) {
  for (;;) {
    int c = in.peek();
    while (c != EOF && std::isspace(c)) {
      in.get();
      c = in.peek();
    }
    if (c == '#') {
      std::string line;
      std::getline(in, line);
      continue;
    }
    break;
  }
  std::string digits;
  while (std::isdigit(in.peek()) && digits.size() < 10) digits += static_cast<char>(in.get());
  if (digits.empty()) bad(path, std::string("expected ") + what);
  if (digits.size() > 9) bad(path, std::string(what) + " is too large");
  return std::stoi(digits);
}

}  // namespace

GrayImage read_pgm(const std::string& path, int expect_w, int expect_h) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) bad(path, "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open mask image '" + path + "'");
  char magic[2] = {0, 0};
  in.read(magic, 2);
  if (in.gcount() != 2 || magic[0] != 'P' || (magic[1] != '2' && magic[1] != '5')) bad(path, "is not a PGM (P2/P5)");
  GrayImage img;
  img.width = next_int(in, path, "the width");
  img.height = next_int(in, path, "the height");
  img.maxval = next_int(in, path, "the maximum value");
  if (img.width <= 0 || img.height <= 0) bad(path, "has a zero size");
  if (img.width != expect_w || img.height != expect_h)
    bad(path, "is " + std::to_string(img.width) + "x" + std::to_string(img.height) + ", the grid is " +
                  std::to_string(expect_w) + "x" + std::to_string(expect_h));
  if (img.maxval <= 0 || img.maxval > 255) bad(path, "unsupported depth (maxval must be 1..255)");
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  if (magic[1] == '5') {
    if (!std::isspace(in.get())) bad(path, "bad header (no whitespace before the pixels)");
    const auto here = in.tellg();
    in.seekg(0, std::ios::end);
    const auto end = in.tellg();
    if (here < 0 || end < here || static_cast<std::size_t>(end - here) < n) bad(path, "truncated");
    in.seekg(here);
    img.pixels.resize(n);
    in.read(reinterpret_cast<char*>(img.pixels.data()), static_cast<std::streamsize>(n));
    if (in.gcount() != static_cast<std::streamsize>(n)) bad(path, "truncated");
  } else {
    img.pixels.resize(n);  // the size is the grid's, checked above
    for (auto& px : img.pixels) {
      const int v = next_int(in, path, "a pixel value");
      if (v > img.maxval) bad(path, "a pixel value exceeds maxval");
      px = static_cast<std::uint8_t>(v);
    }
  }
  for (auto px : img.pixels)
    if (px > img.maxval) bad(path, "a pixel value exceeds maxval");
  return img;
}

}  // namespace wavetank
