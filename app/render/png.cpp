// PNG writer and reader (image.hpp) on libpng. Why libpng rather than our
// own chunks on zlib: it is the PNG reference library, so the files follow
// the specification in every detail, and the reader takes every PNG
// (palette, grey, 16-bit, alpha, interlaced, any filter) into 8-bit RGB,
// checks CRCs and limits what a hostile file can make it allocate, which
// the hand-written reader did not. Nothing of the old codec stays.
//
// libpng reports errors by longjmp: each libpng call sequence lives in a
// function with only trivially destructible locals (nothing is skipped by
// the jump) that returns false on error; the C++ callers throw.
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>

#include "app/render/image.hpp"

namespace wavetank {

namespace {

// The tEXt chunk that marks our files (how is_wavetank_png knows them).
constexpr const char* kKey = "Comment";
constexpr const char* kWrittenBy = "written by wavetank";
// Reader limits, checked by libpng from the header before any row is
// allocated: far above any frame wavetank renders, far below what would
// exhaust memory (16384^2 RGB is 768 MiB); ancillary chunks to 1 MiB.
constexpr png_uint_32 kMaxSide = 16384;
constexpr png_alloc_size_t kMaxChunk = 1u << 20;

// libpng's error message for the exception (errors longjmp back), with its
// last warning, which often says why ("Image width exceeds user limit in
// IHDR" before "Invalid IHDR data"). Warnings alone are not printed: the
// image they leave is readable.
struct Failure {
  char warning[160] = "";
  char message[400] = "";
};

void on_error(png_structp png, png_const_charp msg) {
  auto* f = static_cast<Failure*>(png_get_error_ptr(png));
  if (f->warning[0])
    std::snprintf(f->message, sizeof f->message, "%s (%s)", msg, f->warning);
  else
    std::snprintf(f->message, sizeof f->message, "%s", msg);
  png_longjmp(png, 1);
}
void on_warning(png_structp png, png_const_charp msg) {
  auto* f = static_cast<Failure*>(png_get_error_ptr(png));
  std::snprintf(f->warning, sizeof f->warning, "%s", msg);
}

bool write_rows(FILE* file, const Image& img, png_bytep* rows, Failure& fail) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &fail, on_error, on_warning);
  if (!png) return std::snprintf(fail.message, sizeof fail.message, "out of memory"), false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_text text{};
  text.compression = PNG_TEXT_COMPRESSION_NONE;
  text.key = const_cast<char*>(kKey);
  text.text = const_cast<char*>(kWrittenBy);
  png_set_text(png, info, &text, 1);  // before the image data: is_wavetank_png reads no further
  // Filter none, as the old codec wrote: the rendered frames are flat colour
  // regions that deflate well as they are; libpng's adaptive per-row choice
  // made the surface_lod frames up to a quarter larger and slower to write.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// The header and the chunks before the image data; with `img`, also the
// pixels as 8-bit RGB (img's size set and its buffer sized in between, from
// the checked header). `marked`: the tEXt chunk of write_png was there.
bool read_file(FILE* file, Image* img, bool& marked, Failure& fail) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &fail, on_error, on_warning);
  if (!png) return std::snprintf(fail.message, sizeof fail.message, "out of memory"), false;
  png_infop info = png_create_info_struct(png);
  png_bytep* volatile rows = nullptr;  // set after setjmp, freed after a jump: volatile
  if (!info || setjmp(png_jmpbuf(png))) {
    png_free(png, rows);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_user_limits(png, kMaxSide, kMaxSide);
  png_set_chunk_malloc_max(png, kMaxChunk);
  png_init_io(png, file);
  png_read_info(png, info);
  png_textp text = nullptr;
  int n_text = 0;
  png_get_text(png, info, &text, &n_text);
  marked = false;
  for (int k = 0; k < n_text; ++k)
    if (std::strcmp(text[k].key, kKey) == 0 && text[k].text && std::strcmp(text[k].text, kWrittenBy) == 0) marked = true;
  if (img) {
    // any PNG to 8-bit RGB: palette and grey expanded, 16-bit stripped, alpha dropped
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_strip_alpha(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    if (png_get_rowbytes(png, info) != 3 * static_cast<std::size_t>(w)) png_error(png, "unexpected row layout");
    img->width = static_cast<int>(w);
    img->height = static_cast<int>(h);
    bool no_memory = false;
    try {
      img->rgb.resize(3 * static_cast<std::size_t>(w) * h);
    } catch (const std::bad_alloc&) {
      no_memory = true;  // png_error (a longjmp) outside the handler
    }
    if (no_memory) png_error(png, "out of memory for the pixels");
    rows = static_cast<png_bytep*>(png_malloc(png, h * sizeof(png_bytep)));
    for (png_uint_32 y = 0; y < h; ++y) rows[y] = img->rgb.data() + 3 * static_cast<std::size_t>(w) * y;
    png_read_image(png, rows);
    png_read_end(png, nullptr);
  }
  png_free(png, rows);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void write_png(const std::string& path, const Image& img) {
  if (img.width <= 0 || img.height <= 0 || img.rgb.size() != 3 * static_cast<std::size_t>(img.width) * img.height)
    throw std::runtime_error("png: image size and pixel buffer disagree");
  std::vector<png_bytep> rows(img.height);
  for (int y = 0; y < img.height; ++y)
    rows[y] = const_cast<png_bytep>(img.rgb.data() + 3 * static_cast<std::size_t>(img.width) * y);
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) throw std::runtime_error("png: cannot write " + path);
  Failure fail;
  const bool ok = write_rows(file, img, rows.data(), fail);
  const bool closed = std::fclose(file) == 0;
  if (!ok) throw std::runtime_error("png: cannot write " + path + ": " + fail.message);
  if (!closed) throw std::runtime_error("png: cannot write " + path);
}

bool is_wavetank_png(const std::string& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return false;
  Failure fail;
  bool marked = false;
  const bool ok = read_file(file, nullptr, marked, fail);
  std::fclose(file);
  return ok && marked;
}

Image read_png(const std::string& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw std::runtime_error("png: cannot read " + path);
  Image img;
  Failure fail;
  bool marked = false;
  const bool ok = read_file(file, &img, marked, fail);
  std::fclose(file);
  if (!ok) throw std::runtime_error("png: " + path + ": " + fail.message);
  return img;
}

}  // namespace wavetank
