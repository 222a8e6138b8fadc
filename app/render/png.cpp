// Minimal PNG writer/reader (image.hpp).
#include <zlib.h>

#include <array>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "app/render/image.hpp"

namespace wavetank {

namespace {

const std::array<std::uint8_t, 8> kSignature{137, 80, 78, 71, 13, 10, 26, 10};
// tEXt chunk data: keyword, NUL, text (how is_wavetank_png knows its own files)
const std::string kWrittenBy("Comment\0written by wavetank", 27);

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}

std::uint32_t get_u32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

void chunk(std::vector<std::uint8_t>& out, const char* type, const std::vector<std::uint8_t>& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(out.size() - start));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
}

}  // namespace

void write_png(const std::string& path, const Image& img) {
  std::vector<std::uint8_t> raw;
  const std::size_t row = 3 * static_cast<std::size_t>(img.width);
  raw.reserve((row + 1) * img.height);
  for (int y = 0; y < img.height; ++y) {
    raw.push_back(0);  // filter: none
    raw.insert(raw.end(), img.rgb.begin() + y * row, img.rgb.begin() + (y + 1) * row);
  }
  uLongf zlen = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> z(zlen);
  if (compress2(z.data(), &zlen, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw std::runtime_error("png: zlib compress failed");
  z.resize(zlen);
  std::vector<std::uint8_t> out(kSignature.begin(), kSignature.end()), ihdr;
  put_u32(ihdr, static_cast<std::uint32_t>(img.width));
  put_u32(ihdr, static_cast<std::uint32_t>(img.height));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bit, truecolour, deflate, adaptive filters, no interlace
  chunk(out, "IHDR", ihdr);
  chunk(out, "tEXt", std::vector<std::uint8_t>(kWrittenBy.begin(), kWrittenBy.end()));
  chunk(out, "IDAT", z);
  chunk(out, "IEND", {});
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
  if (!f) throw std::runtime_error("png: cannot write " + path);
}

bool is_wavetank_png(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::array<std::uint8_t, 8> sig{};
  if (!f.read(reinterpret_cast<char*>(sig.data()), 8) || sig != kSignature) return false;
  for (int n = 0; n < 64; ++n) {  // the chunks before the image data
    std::uint8_t head[8];
    if (!f.read(reinterpret_cast<char*>(head), 8)) return false;
    const std::uint32_t len = get_u32(head);
    const std::string type(head + 4, head + 8);
    if (type == "IDAT" || type == "IEND" || len > (1u << 20)) return false;
    std::string data(len, '\0');
    if (!f.read(data.data(), len) || !f.ignore(4)) return false;  // data, CRC
    if (type == "tEXt" && data == kWrittenBy) return true;
  }
  return false;
}

Image read_png(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("png: cannot read " + path);
  const std::vector<std::uint8_t> d((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (d.size() < 8 || !std::equal(kSignature.begin(), kSignature.end(), d.begin()))
    throw std::runtime_error("png: not a PNG: " + path);
  Image img;
  int channels = 0;
  std::vector<std::uint8_t> z;
  for (std::size_t p = 8; p + 12 <= d.size();) {
    const std::uint32_t len = get_u32(&d[p]);
    const std::string type(d.begin() + p + 4, d.begin() + p + 8);
    const std::uint8_t* data = &d[p + 8];
    if (p + 12 + len > d.size()) throw std::runtime_error("png: truncated chunk");
    if (type == "IHDR") {
      img.width = static_cast<int>(get_u32(data));
      img.height = static_cast<int>(get_u32(data + 4));
      if (data[8] != 8 || (data[9] != 2 && data[9] != 6) || data[12] != 0)
        throw std::runtime_error("png: only 8-bit RGB/RGBA, non-interlaced");
      channels = data[9] == 2 ? 3 : 4;
    } else if (type == "IDAT") {
      z.insert(z.end(), data, data + len);
    } else if (type == "IEND") {
      break;
    }
    p += 12 + len;
  }
  const std::size_t stride = static_cast<std::size_t>(channels) * img.width;
  std::vector<std::uint8_t> raw((stride + 1) * img.height);
  uLongf rlen = static_cast<uLongf>(raw.size());
  if (channels == 0 || uncompress(raw.data(), &rlen, z.data(), static_cast<uLong>(z.size())) != Z_OK ||
      rlen != raw.size())
    throw std::runtime_error("png: bad image data");
  std::vector<std::uint8_t> cur(stride), prev(stride, 0);
  img.rgb.resize(3 * static_cast<std::size_t>(img.width) * img.height);
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t* r = &raw[y * (stride + 1)];
    const int filter = r[0];
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= static_cast<std::size_t>(channels) ? cur[x - channels] : 0, b = prev[x],
                c = x >= static_cast<std::size_t>(channels) ? prev[x - channels] : 0;
      int pred = 0;
      switch (filter) {
        case 0: pred = 0; break;
        case 1: pred = a; break;
        case 2: pred = b; break;
        case 3: pred = (a + b) / 2; break;
        case 4: pred = paeth(a, b, c); break;
        default: throw std::runtime_error("png: bad filter");
      }
      cur[x] = static_cast<std::uint8_t>(r[1 + x] + pred);
    }
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c) img.rgb[3 * (static_cast<std::size_t>(y) * img.width + x) + c] = cur[channels * x + c];
    std::swap(cur, prev);
  }
  return img;
}

}  // namespace wavetank
