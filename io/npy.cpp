#include "io/npy.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace wavetank {

namespace {

constexpr std::size_t kMaxHeader = 1u << 20;  // numpy's own headers are a few hundred bytes
constexpr std::size_t kMaxDims = 32;          // numpy's limit

[[noreturn]] void bad(const std::string& name, const std::string& what) { throw NpyError(name + ": " + what); }

// The header dict, a Python literal: {'descr': '<f8', 'fortran_order': False, 'shape': (S, ny, nx), }
class DictParser {
 public:
  DictParser(std::string_view s, const std::string& name) : s_(s), name_(name) {}

  NpyHeader parse() {
    NpyHeader h;
    bool descr = false, order = false, shape = false;
    expect('{', "'{'");
    while (!eat('}')) {
      const std::string key = text();
      expect(':', "':' after '" + key + "'");
      if (key == "descr" && !descr) {
        const std::string d = text();
        if (d != "<f8") fail("'descr' is '" + d + "', expected '<f8' (little-endian float64)");
        descr = true;
      } else if (key == "fortran_order" && !order) {
        if (word() != "False") fail("'fortran_order' must be False (C order)");
        order = true;
      } else if (key == "shape" && !shape) {
        h.shape = tuple();
        shape = true;
      } else {
        fail((descr && key == "descr") || (order && key == "fortran_order") || (shape && key == "shape")
                 ? "'" + key + "' appears twice"
                 : "unexpected key '" + key + "' (expected 'descr', 'fortran_order', 'shape')");
      }
      if (eat('}')) break;
      expect(',', "',' or '}'");
    }
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n')) ++i_;
    if (i_ != s_.size()) fail("unexpected text after the header dict");
    if (!descr || !order || !shape) fail("the header dict lacks 'descr', 'fortran_order' or 'shape'");
    return h;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { bad(name_, "bad .npy header: " + what); }
  void ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
  }
  bool eat(char c) {
    ws();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void expect(char c, const std::string& what) {
    if (!eat(c)) fail("expected " + what);
  }
  std::string text() {  // a quoted string without escapes
    ws();
    if (i_ >= s_.size() || (s_[i_] != '\'' && s_[i_] != '"')) fail("expected a quoted string");
    const char q = s_[i_++];
    const std::size_t start = i_;
    while (i_ < s_.size() && s_[i_] != q && s_[i_] != '\\' && s_[i_] != '\n' && i_ - start < 64) ++i_;
    if (i_ >= s_.size() || s_[i_] != q) fail("unterminated or unsupported string");
    return std::string(s_.substr(start, i_++ - start));
  }
  std::string word() {
    ws();
    const std::size_t start = i_;
    while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_])) && i_ - start < 8) ++i_;
    return std::string(s_.substr(start, i_ - start));
  }
  std::size_t integer() {
    ws();
    const std::size_t start = i_;
    std::size_t v = 0;
    while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') {
      if (__builtin_mul_overflow(v, std::size_t(10), &v) ||
          __builtin_add_overflow(v, static_cast<std::size_t>(s_[i_] - '0'), &v))
        fail("a shape dimension overflows");
      ++i_;
    }
    if (i_ == start) fail("the shape must be a tuple of non-negative integers");
    if (s_[start] == '0' && i_ - start > 1) fail("a shape dimension has a leading zero");
    return v;
  }
  std::vector<std::size_t> tuple() {
    expect('(', "'(' (the shape tuple)");
    std::vector<std::size_t> out;
    bool comma = false;
    while (!eat(')')) {
      if (out.size() == kMaxDims) fail("more than 32 dimensions");
      out.push_back(integer());
      comma = eat(',');
      if (!comma) {
        expect(')', "',' or ')' in the shape");
        break;
      }
    }
    if (out.size() == 1 && !comma) fail("a one-dimensional shape is written (n,)");
    return out;
  }

  std::string_view s_;
  const std::string& name_;
  std::size_t i_ = 0;
};

std::uint32_t le(const unsigned char* b, int n) {
  std::uint32_t v = 0;
  for (int k = n - 1; k >= 0; --k) v = (v << 8) | b[k];
  return v;
}

// The dict of a header, padded so that the whole header (magic to '\n') is
// a multiple of 64 bytes and at least `min_total` bytes.
std::string header_bytes(const std::vector<std::size_t>& shape, std::size_t min_total) {
  std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (";
  for (std::size_t k = 0; k < shape.size(); ++k) {
    dict += std::to_string(shape[k]);
    if (shape.size() == 1 || k + 1 < shape.size()) dict += ",";
    if (k + 1 < shape.size()) dict += " ";
  }
  dict += "), }";
  std::size_t total = 10 + dict.size() + 1;
  total = std::max(total, min_total);
  total += (64 - total % 64) % 64;
  if (total - 10 > 0xffff) throw NpyError("an .npy header of " + std::to_string(total) + " bytes is too long");
  dict.append(total - 10 - dict.size() - 1, ' ');
  dict += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  const std::size_t len = dict.size();
  out += static_cast<char>(len & 0xff);
  out += static_cast<char>(len >> 8);
  return out + dict;
}

std::size_t frame_count(const std::vector<std::size_t>& shape) {
  std::size_t n = 1;
  for (std::size_t d : shape)
    if (__builtin_mul_overflow(n, d, &n)) throw NpyError("an .npy shape overflows");
  return n;
}

void read_exact(std::ifstream& in, char* dst, std::size_t n, const std::string& path) {
  in.read(dst, static_cast<std::streamsize>(n));
  if (!in || static_cast<std::size_t>(in.gcount()) != n) bad(path, "truncated (the file shrank while being read)");
}

std::ifstream open_regular(const std::string& path, std::uint64_t& size) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) bad(path, "cannot read (no such file)");
  if (!fs::is_regular_file(st)) bad(path, "is not a regular file");
  size = fs::file_size(path, ec);
  if (ec) bad(path, "cannot read its size");
  std::ifstream in(path, std::ios::binary);
  if (!in) bad(path, "cannot open");
  return in;
}

}  // namespace

NpyHeader parse_npy_header(std::string_view b, std::uint64_t file_size, const std::string& name) {
  if (b.size() > file_size) b = b.substr(0, file_size);
  if (b.size() < 10 || std::memcmp(b.data(), "\x93NUMPY", 6) != 0)
    bad(name, "is not a .npy file (no \\x93NUMPY magic)");
  const auto* u = reinterpret_cast<const unsigned char*>(b.data());
  const int major = u[6], minor = u[7];
  if (major < 1 || major > 3 || minor != 0)
    bad(name, "unsupported .npy version " + std::to_string(major) + "." + std::to_string(minor) +
                  " (expected 1.0, 2.0 or 3.0)");
  const std::size_t prefix = major == 1 ? 10 : 12;
  if (b.size() < prefix) bad(name, "truncated .npy header");
  const std::size_t len = le(u + 8, major == 1 ? 2 : 4);
  if (len > kMaxHeader) bad(name, "an .npy header of " + std::to_string(len) + " bytes is too long");
  if (prefix + len > file_size)
    bad(name, "the .npy header claims " + std::to_string(len) + " bytes, the file has " +
                  std::to_string(file_size) + " in all");
  if (b.size() < prefix + len) bad(name, "truncated .npy header");
  const std::string_view dict = b.substr(prefix, len);
  if (len == 0 || dict.back() != '\n') bad(name, "bad .npy header: it does not end in a newline");
  NpyHeader h = DictParser(dict, name).parse();
  h.data_offset = prefix + len;
  h.count = 1;
  std::size_t bytes = 0;
  for (std::size_t d : h.shape)
    if (__builtin_mul_overflow(h.count, d, &h.count)) bad(name, "the .npy shape overflows (its product)");
  if (__builtin_mul_overflow(h.count, sizeof(double), &bytes))
    bad(name, "the .npy shape overflows (its size in bytes)");
  if (file_size - h.data_offset != bytes)
    bad(name, "the .npy shape needs " + std::to_string(bytes) + " bytes of data, the file has " +
                  std::to_string(file_size - h.data_offset));
  return h;
}

NpyHeader read_npy_header(const std::string& path) {
  std::uint64_t size = 0;
  std::ifstream in = open_regular(path, size);
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(size, 12)), '\0');
  read_exact(in, head.data(), head.size(), path);
  if (head.size() >= 12 && std::memcmp(head.data(), "\x93NUMPY", 6) == 0) {
    const auto* u = reinterpret_cast<const unsigned char*>(head.data());
    const std::size_t prefix = u[6] == 1 ? 10 : 12;
    const std::size_t len = le(u + 8, u[6] == 1 ? 2 : 4);
    if (len <= kMaxHeader && prefix + len <= size && prefix + len > head.size()) {
      const std::size_t had = head.size();
      head.resize(prefix + len);
      read_exact(in, head.data() + had, head.size() - had, path);
    }
  }
  return parse_npy_header(head, size, path);
}

std::vector<double> read_npy_frames(const std::string& path, const NpyHeader& h, std::size_t first, std::size_t n) {
  if (h.shape.empty()) bad(path, "a 0-dimensional array has no frames");
  if (first > h.shape[0] || n > h.shape[0] - first)
    bad(path, "frames " + std::to_string(first) + ".." + std::to_string(first + n) + " are past its " +
                  std::to_string(h.shape[0]) + " frames");
  const std::size_t frame = h.shape[0] ? h.count / h.shape[0] : 0;
  std::uint64_t size = 0;
  std::ifstream in = open_regular(path, size);
  if (size != h.data_offset + h.count * sizeof(double)) bad(path, "changed since its header was read");
  std::vector<double> out(frame * n);
  in.seekg(static_cast<std::streamoff>(h.data_offset + first * frame * sizeof(double)));
  read_exact(in, reinterpret_cast<char*>(out.data()), out.size() * sizeof(double), path);
  return out;
}

NpyArray read_npy(const std::string& path) {
  const NpyHeader h = read_npy_header(path);
  NpyArray a;
  a.shape = h.shape;
  if (h.shape.empty()) {
    a.data.resize(1);
    std::uint64_t size = 0;
    std::ifstream in = open_regular(path, size);
    in.seekg(static_cast<std::streamoff>(h.data_offset));
    read_exact(in, reinterpret_cast<char*>(a.data.data()), sizeof(double), path);
    return a;
  }
  a.data = read_npy_frames(path, h, 0, h.shape[0]);
  return a;
}

void write_npy(const std::string& path, const std::vector<std::size_t>& shape, const double* data) {
  const std::size_t count = frame_count(shape);
  const std::string head = header_bytes(shape, 0);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out.write(head.data(), static_cast<std::streamsize>(head.size()));
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(count * sizeof(double)));
  if (!out) throw std::runtime_error("write failed: " + path);
}

// ---- NpyStreamWriter ------------------------------------------------------------

NpyStreamWriter::NpyStreamWriter(const std::string& path, std::vector<std::size_t> frame_shape)
    : path_(path), frame_shape_(std::move(frame_shape)), frame_size_(frame_count(frame_shape_)) {
  // room for any count in the first dimension
  std::vector<std::size_t> widest{std::numeric_limits<std::size_t>::max()};
  widest.insert(widest.end(), frame_shape_.begin(), frame_shape_.end());
  header_size_ = header_bytes(widest, 0).size();
  std::vector<std::size_t> now{0};
  now.insert(now.end(), frame_shape_.begin(), frame_shape_.end());
  const std::string head = header_bytes(now, header_size_);
  f_.reset(std::fopen(path.c_str(), "wb"));
  if (!f_) throw std::runtime_error("cannot write " + path);
  if (std::fwrite(head.data(), 1, head.size(), f_.get()) != head.size())
    throw std::runtime_error("write failed: " + path);
}

void NpyStreamWriter::append(const double* frame) {
  if (!f_) throw std::logic_error("NpyStreamWriter::append after close: " + path_);
  if (std::fwrite(frame, sizeof(double), frame_size_, f_.get()) != frame_size_)
    throw std::runtime_error("write failed: " + path_);
  ++frames_;
}

void NpyStreamWriter::close() {
  if (!f_) return;
  std::vector<std::size_t> shape{frames_};
  shape.insert(shape.end(), frame_shape_.begin(), frame_shape_.end());
  const std::string head = header_bytes(shape, header_size_);
  const bool ok = head.size() == header_size_ && std::fseek(f_.get(), 0, SEEK_SET) == 0 &&
                  std::fwrite(head.data(), 1, head.size(), f_.get()) == head.size() && std::fflush(f_.get()) == 0;
  std::FILE* f = f_.release();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("write failed: " + path_);
}

}  // namespace wavetank
