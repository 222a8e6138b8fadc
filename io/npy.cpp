#include "io/npy.hpp"

#include <cstring>
#include <fstream>
#include <stdexcept>

namespace wavetank {

void write_npy(const std::string& path, const std::vector<std::size_t>& shape, const double* data) {
  std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (";
  std::size_t count = 1;
  for (std::size_t k = 0; k < shape.size(); ++k) {
    dict += std::to_string(shape[k]);
    if (shape.size() == 1 || k + 1 < shape.size()) dict += ",";
    if (k + 1 < shape.size()) dict += " ";
    count *= shape[k];
  }
  dict += "), }";
  // header (magic 6 + version 2 + len 2 + dict + pad + \n) a multiple of 64
  std::size_t total = 10 + dict.size() + 1;
  const std::size_t pad = (64 - total % 64) % 64;
  dict.append(pad, ' ');
  dict += '\n';
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out.write("\x93NUMPY\x01\x00", 8);
  const unsigned short len = static_cast<unsigned short>(dict.size());
  const char lb[2] = {static_cast<char>(len & 0xff), static_cast<char>(len >> 8)};
  out.write(lb, 2);
  out.write(dict.data(), static_cast<std::streamsize>(dict.size()));
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(count * sizeof(double)));
  if (!out) throw std::runtime_error("write failed: " + path);
}

NpyArray read_npy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  char magic[8];
  in.read(magic, 8);
  if (!in || std::memcmp(magic, "\x93NUMPY", 6) != 0) throw std::runtime_error(path + " is not a .npy file");
  unsigned char lb[2];
  in.read(reinterpret_cast<char*>(lb), 2);
  const std::size_t len = lb[0] | (lb[1] << 8);
  std::string dict(len, ' ');
  in.read(dict.data(), static_cast<std::streamsize>(len));
  if (dict.find("'<f8'") == std::string::npos || dict.find("'fortran_order': False") == std::string::npos)
    throw std::runtime_error(path + ": only little-endian float64 C-order arrays are supported");
  NpyArray a;
  const auto p0 = dict.find('('), p1 = dict.find(')');
  std::string s = dict.substr(p0 + 1, p1 - p0 - 1);
  std::size_t count = 1, pos = 0;
  while (pos < s.size()) {
    while (pos < s.size() && (s[pos] == ' ' || s[pos] == ',')) ++pos;
    if (pos >= s.size()) break;
    std::size_t end = pos;
    while (end < s.size() && s[end] >= '0' && s[end] <= '9') ++end;
    a.shape.push_back(std::stoul(s.substr(pos, end - pos)));
    count *= a.shape.back();
    pos = end;
  }
  a.data.resize(count);
  in.read(reinterpret_cast<char*>(a.data.data()), static_cast<std::streamsize>(count * sizeof(double)));
  if (!in) throw std::runtime_error(path + ": truncated");
  return a;
}

}  // namespace wavetank
