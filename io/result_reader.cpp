// read_result: a result directory back, every file validated before use
// (see result_writer.hpp).
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/npy.hpp"
#include "io/result_writer.hpp"

namespace fs = std::filesystem;

namespace wavetank {

namespace {

constexpr std::uintmax_t kMaxMetaBytes = 64u << 20;

[[noreturn]] void bad(const std::string& file, const std::string& what) { throw ResultError(file + ": " + what); }

std::string regular_file(const std::string& dir, const std::string& name) {
  const std::string p = dir + "/" + name;
  std::error_code ec;
  const auto st = fs::status(p, ec);
  if (ec || !fs::exists(st)) bad(p, "missing (a result directory holds meta.json, heights.npy and snapshots.csv)");
  if (!fs::is_regular_file(st)) bad(p, "is not a regular file");
  return p;
}

// line:column of byte `pos` in the file
std::string where(const std::string& path, std::size_t pos) {
  std::ifstream in(path, std::ios::binary);
  std::size_t line = 1, col = 1;
  for (std::size_t k = 0; k < pos && in; ++k) {
    const int c = in.get();
    if (c == EOF) break;
    if (c == '\n') ++line, col = 1;
    else ++col;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

nlohmann::json read_meta(const std::string& dir) {
  const std::string p = regular_file(dir, "meta.json");
  std::error_code ec;
  if (fs::file_size(p, ec) > kMaxMetaBytes) bad(p, "is larger than a result's meta.json may be (64 MiB)");
  std::ifstream in(p);
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    bad(p, where(p, e.byte > 0 ? e.byte - 1 : 0) + ": not valid JSON (expected a JSON object)");
  }
  if (!m.is_object()) bad(p, "expected a JSON object, found " + std::string(m.type_name()));
  // what compare reads: scene.grid.h and the first disturbance's centre
  if (m.contains("scene")) {
    const auto& sc = m["scene"];
    if (!sc.is_object()) bad(p, "\"scene\" must be an object");
    if (sc.contains("grid")) {
      if (!sc["grid"].is_object()) bad(p, "\"scene\".\"grid\" must be an object");
      if (sc["grid"].contains("h") && (!sc["grid"]["h"].is_number() || !(sc["grid"]["h"].get<double>() > 0)))
        bad(p, "\"scene\".\"grid\".\"h\" must be a number > 0");
    }
    if (sc.contains("disturbance")) {
      const auto& d = sc["disturbance"];
      if (!d.is_array()) bad(p, "\"scene\".\"disturbance\" must be an array");
      if (!d.empty()) {
        const auto& c = d[0].is_object() && d[0].contains("center") ? d[0]["center"] : nlohmann::json();
        if (!c.is_array() || c.size() != 2 || !c[0].is_number() || !c[1].is_number())
          bad(p, "\"scene\".\"disturbance\"[0].\"center\" must be an array of two numbers");
      }
    }
  }
  return m;
}

// A whole decimal integer (optionally signed) or a finite number, or nothing.
bool parse_long(const std::string& s, long& v) {
  if (s.empty() || s.size() > 19) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtol(s.c_str(), &end, 10);
  return errno == 0 && end == s.c_str() + s.size();
}
bool parse_finite(const std::string& s, double& v) {
  if (s.empty() || s.size() > 40) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

std::vector<double> read_snapshot_times(const std::string& dir, std::size_t expect) {
  const std::string p = regular_file(dir, "snapshots.csv");
  std::ifstream in(p);
  std::string line;
  if (!std::getline(in, line) || line != "index,t,step")
    bad(p, "line 1: expected the header \"index,t,step\"");
  std::vector<double> times;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    const std::string at = "line " + std::to_string(n) + ": ";
    if (times.size() == expect)
      bad(p, at + "more rows than heights.npy's " + std::to_string(expect) + " frames");
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',') && f.size() < 4;) f.push_back(cell);
    if (f.size() != 3 || line.back() == ',') bad(p, at + "expected 3 fields \"index,t,step\"");
    long idx = 0, step = 0;
    double t = 0;
    if (!parse_long(f[0], idx) || idx != static_cast<long>(times.size()))
      bad(p, at + "expected the index " + std::to_string(times.size()) + ", found '" + f[0] + "'");
    if (!parse_finite(f[1], t)) bad(p, at + "expected a finite time t, found '" + f[1] + "'");
    if (!parse_long(f[2], step) || step < 0)
      bad(p, at + "expected a non-negative integer step, found '" + f[2] + "'");
    times.push_back(t);
  }
  if (times.size() != expect)
    bad(p, "has " + std::to_string(times.size()) + " rows, heights.npy has " + std::to_string(expect) + " frames");
  return times;
}

}  // namespace

ResultIndex read_result_index(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ResultError("'" + dir + "' is not a result directory (not a directory)");
  if (!fs::exists(dir + "/meta.json", ec))
    throw ResultError("'" + dir + "' is not a result directory (no meta.json)");
  ResultIndex r;
  r.dir = dir;
  r.meta = read_meta(dir);
  const std::string hp = regular_file(dir, "heights.npy");
  NpyHeader h;
  try {
    h = read_npy_header(hp);
  } catch (const NpyError& e) {
    throw ResultError(e.what());
  }
  if (h.shape.size() != 3) bad(hp, "expected the shape [S, ny, nx], found " + std::to_string(h.shape.size()) + " dimensions");
  const std::size_t ny = h.shape[1], nx = h.shape[2];
  if (nx < 3 || ny < 3 || nx > (1u << 26) || ny > (1u << 26) || nx * ny > (1u << 26))
    bad(hp, "the grid " + std::to_string(nx) + " x " + std::to_string(ny) +
                " is not a wavetank grid (at least 3 x 3, nx ny <= 2^26)");
  r.ny = static_cast<int>(ny);
  r.nx = static_cast<int>(nx);
  r.times = read_snapshot_times(dir, h.shape[0]);
  r.heights = h;
  return r;
}

ResultData read_result(const std::string& dir) {
  ResultIndex i = read_result_index(dir);
  ResultData r;
  r.dir = i.dir;
  r.meta = std::move(i.meta);
  r.nx = i.nx;
  r.ny = i.ny;
  r.times = std::move(i.times);
  r.heights = read_npy_frames(i.dir + "/heights.npy", i.heights, 0, i.heights.shape[0]);
  return r;
}

}  // namespace wavetank
