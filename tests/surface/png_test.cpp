// The PNG reader on files wavetank does not write (written here with libpng
// directly): 16-bit grey interlaced and palette images come back as 8-bit
// RGB, an unmarked file is not ours, truncated and oversized files are
// refused naming the file. The round trip of our own files is in render_test.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "app/render/image.hpp"

namespace wavetank {
namespace {

std::string temp_png(const std::string& tag) {
  return (std::filesystem::temp_directory_path() / ("wt_png_" + tag + "_" + std::to_string(::getpid()) + ".png")).string();
}

// A PNG of w x h, `type`/`depth`/`interlace` as libpng takes them, rows of
// `row_bytes` from `pixels`; `setup` adds chunks (the palette).
void write_raw(const std::string& path, int w, int h, int type, int depth, int interlace, std::size_t row_bytes,
               std::vector<png_byte>& pixels, const std::function<void(png_structp, png_infop)>& setup = {}) {
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(f);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  ASSERT_EQ(setjmp(png_jmpbuf(png)), 0);
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, depth, type, interlace, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (setup) setup(png, info);
  std::vector<png_bytep> rows(h);
  for (int y = 0; y < h; ++y) rows[y] = pixels.data() + y * row_bytes;
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

TEST(Png, Grey16InterlacedReadsAsRgb8) {
  const int w = 13, h = 7;  // odd sizes: every Adam7 pass partial
  std::vector<png_byte> px(2 * w * h);
  for (int k = 0; k < w * h; ++k) {
    px[2 * k] = static_cast<png_byte>(17 * k);  // big-endian 16-bit samples
    px[2 * k + 1] = static_cast<png_byte>(255 - k);
  }
  const auto path = temp_png("grey16");
  write_raw(path, w, h, PNG_COLOR_TYPE_GRAY, 16, PNG_INTERLACE_ADAM7, 2 * w, px);
  const Image im = read_png(path);
  ASSERT_EQ(im.width, w);
  ASSERT_EQ(im.height, h);
  for (int k = 0; k < w * h; ++k)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(im.rgb[3 * k + c], px[2 * k]) << k;  // the high byte, in all three
  EXPECT_FALSE(is_wavetank_png(path));  // no marker
  std::filesystem::remove(path);
}

TEST(Png, PaletteReadsAsRgb8) {
  const int w = 5, h = 3;
  png_color pal[3] = {{255, 0, 0}, {0, 128, 0}, {10, 20, 30}};
  std::vector<png_byte> px(w * h);
  for (int k = 0; k < w * h; ++k) px[k] = static_cast<png_byte>(k % 3);
  const auto path = temp_png("palette");
  write_raw(path, w, h, PNG_COLOR_TYPE_PALETTE, 8, PNG_INTERLACE_NONE, w, px,
            [&](png_structp png, png_infop info) { png_set_PLTE(png, info, pal, 3); });
  const Image im = read_png(path);
  ASSERT_EQ(im.rgb.size(), 3u * w * h);
  for (int k = 0; k < w * h; ++k) {
    EXPECT_EQ(im.rgb[3 * k], pal[k % 3].red);
    EXPECT_EQ(im.rgb[3 * k + 1], pal[k % 3].green);
    EXPECT_EQ(im.rgb[3 * k + 2], pal[k % 3].blue);
  }
  std::filesystem::remove(path);
}

TEST(Png, TruncatedAndOversizedFilesAreRefusedNamingTheFile) {
  Image a;
  a.width = 40;
  a.height = 30;
  a.rgb.resize(3 * 40 * 30);
  for (std::size_t k = 0; k < a.rgb.size(); ++k) a.rgb[k] = static_cast<std::uint8_t>(k * 7);
  const auto path = temp_png("cut");
  write_png(path, a);
  EXPECT_TRUE(is_wavetank_png(path));
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  try {
    read_png(path);
    ADD_FAILURE() << "a truncated PNG was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  // wider than the reader's limit: refused from the header, before the pixels
  const int w = 20000, h = 1;
  std::vector<png_byte> px(w, 9);
  write_raw(path, w, h, PNG_COLOR_TYPE_GRAY, 8, PNG_INTERLACE_NONE, w, px);
  try {
    read_png(path);
    ADD_FAILURE() << "an oversized PNG was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds user limit"), std::string::npos) << e.what();  // libpng's words
  }
  std::filesystem::remove(path);
  EXPECT_THROW(read_png(path), std::runtime_error);  // missing
  EXPECT_FALSE(is_wavetank_png(path));
}

TEST(Png, WriterRefusesAnInconsistentImage) {
  Image a;
  a.width = 4;
  a.height = 4;
  a.rgb.resize(10);
  const auto path = temp_png("bad");
  EXPECT_THROW(write_png(path, a), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));  // checked before the file is opened
}

}  // namespace
}  // namespace wavetank
