// PLY writer and reader (ply.hpp). Format: paulbourke.net/dataformats/ply.
#include "surface/ply.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wavetank {

PlyMesh make_ply_mesh(const TriMesh& m, const double* pos, const double* nrm, const float* rgb) {
  PlyMesh out;
  std::vector<int> remap(static_cast<std::size_t>(m.nx) * m.ny, -1);
  for (const auto& t : m.tris) {
    std::array<int, 3> f{};
    for (int e = 0; e < 3; ++e) {
      int& r = remap[t[e]];
      if (r < 0) {
        r = static_cast<int>(out.vertices());
        for (int c = 0; c < 3; ++c) {
          out.positions.push_back(pos[3 * t[e] + c]);
          if (nrm) out.normals.push_back(nrm[3 * t[e] + c]);
          if (rgb) out.colours.push_back(rgb[3 * t[e] + c]);
        }
      }
      f[e] = r;
    }
    out.faces.push_back(f);
  }
  return out;
}

namespace {

constexpr const char* kWrittenByComment = "written by wavetank";

std::uint8_t to_byte(float c) { return static_cast<std::uint8_t>(std::lround(std::fmin(1.f, std::fmax(0.f, c)) * 255)); }

template <class V>
void put(std::ofstream& f, V v) {  // little-endian hosts only (x86-64, aarch64)
  f.write(reinterpret_cast<const char*>(&v), sizeof v);
}

}  // namespace

void write_ply(const std::string& path, const PlyMesh& m, bool binary) {
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + path);
    const bool hn = !m.normals.empty(), hc = !m.colours.empty();
    f << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
      << "comment " << kWrittenByComment << "\n"
      << "comment wavetank spring-mass surface\n"
      << "element vertex " << m.vertices() << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (hn) f << "property float nx\nproperty float ny\nproperty float nz\n";
    if (hc) f << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    f << "element face " << m.faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (std::size_t v = 0; v < m.vertices(); ++v) {
      if (binary) {
        for (int c = 0; c < 3; ++c) put(f, static_cast<float>(m.positions[3 * v + c]));
        if (hn)
          for (int c = 0; c < 3; ++c) put(f, static_cast<float>(m.normals[3 * v + c]));
        if (hc)
          for (int c = 0; c < 3; ++c) put(f, to_byte(m.colours[3 * v + c]));
      } else {
        char buf[160];
        int n = std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g", m.positions[3 * v], m.positions[3 * v + 1],
                              m.positions[3 * v + 2]);
        if (hn)
          n += std::snprintf(buf + n, sizeof buf - n, " %.9g %.9g %.9g", m.normals[3 * v], m.normals[3 * v + 1],
                             m.normals[3 * v + 2]);
        if (hc)
          std::snprintf(buf + n, sizeof buf - n, " %d %d %d", to_byte(m.colours[3 * v]), to_byte(m.colours[3 * v + 1]),
                        to_byte(m.colours[3 * v + 2]));
        f << buf << "\n";
      }
    }
    for (const auto& t : m.faces) {
      if (binary) {
        put(f, std::uint8_t{3});
        for (int k : t) put(f, static_cast<std::int32_t>(k));
      } else {
        f << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
      }
    }
    if (!f) throw std::runtime_error("write failed: " + path);
  }
}

bool is_wavetank_ply(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string line;
  if (!std::getline(f, line) || line != "ply") return false;
  for (int n = 0; n < 256 && std::getline(f, line); ++n) {  // the header only
    if (line == std::string("comment ") + kWrittenByComment) return true;
    if (line == "end_header") return false;
  }
  return false;
}

namespace {

struct Prop {
  std::string name, type, count_type;  // count_type non-empty for lists
};

int type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  throw std::runtime_error("ply: unknown type " + t);
}

double read_bin(std::istream& f, const std::string& t) {
  unsigned char b[8];
  const int n = type_size(t);
  if (!f.read(reinterpret_cast<char*>(b), n)) throw std::runtime_error("ply: truncated body");
  auto as = [&](auto v) { std::memcpy(&v, b, sizeof v); return static_cast<double>(v); };
  if (t == "char" || t == "int8") return as(std::int8_t{});
  if (t == "uchar" || t == "uint8") return as(std::uint8_t{});
  if (t == "short" || t == "int16") return as(std::int16_t{});
  if (t == "ushort" || t == "uint16") return as(std::uint16_t{});
  if (t == "int" || t == "int32") return as(std::int32_t{});
  if (t == "uint" || t == "uint32") return as(std::uint32_t{});
  if (t == "float" || t == "float32") return as(float{});
  return as(double{});
}

}  // namespace

PlyMesh read_ply(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::string line, format;
  std::getline(f, line);
  if (line != "ply") throw std::runtime_error("ply: missing magic in " + path);
  std::size_t nv = 0, nf = 0;
  std::vector<Prop> vprops, fprops;
  std::vector<Prop>* cur = nullptr;
  while (std::getline(f, line)) {
    std::istringstream ss(line);
    std::string w;
    ss >> w;
    if (w == "format") ss >> format;
    else if (w == "element") {
      std::string name;
      std::size_t n;
      ss >> name >> n;
      if (name == "vertex") nv = n, cur = &vprops;
      else if (name == "face") nf = n, cur = &fprops;
      else throw std::runtime_error("ply: unsupported element " + name);
    } else if (w == "property" && cur) {
      Prop p;
      ss >> p.type;
      if (p.type == "list") ss >> p.count_type >> p.type;
      ss >> p.name;
      cur->push_back(p);
    } else if (w == "end_header") break;
  }
  const bool binary = format == "binary_little_endian";
  if (!binary && format != "ascii") throw std::runtime_error("ply: unsupported format " + format);
  auto value = [&](const std::string& t) {
    if (binary) return read_bin(f, t);
    double v;
    if (!(f >> v)) throw std::runtime_error("ply: truncated body");
    return v;
  };
  PlyMesh m;
  for (std::size_t v = 0; v < nv; ++v)
    for (const auto& p : vprops) {
      if (!p.count_type.empty()) throw std::runtime_error("ply: list vertex property");
      const double x = value(p.type);
      if (p.name == "x" || p.name == "y" || p.name == "z") m.positions.push_back(x);
      else if (p.name == "nx" || p.name == "ny" || p.name == "nz") m.normals.push_back(x);
      else if (p.name == "red" || p.name == "green" || p.name == "blue") m.colours.push_back(static_cast<float>(x / 255));
    }
  for (std::size_t k = 0; k < nf; ++k)
    for (const auto& p : fprops) {
      if (p.count_type.empty()) {
        value(p.type);
        continue;
      }
      const int n = static_cast<int>(value(p.count_type));
      if (n != 3) throw std::runtime_error("ply: non-triangle face");
      std::array<int, 3> t{};
      for (int e = 0; e < 3; ++e) t[e] = static_cast<int>(value(p.type));
      m.faces.push_back(t);
    }
  if (m.positions.size() != 3 * nv) throw std::runtime_error("ply: vertex has no x y z");
  return m;
}

}  // namespace wavetank
