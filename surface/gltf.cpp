// The .glb writer (gltf.hpp). Layout of the one buffer, each part a bufferView
// of its own (4-byte aligned: every element is 4 bytes):
//   indices (uint32 3T), POSITION, NORMAL (float32 3N) of frame 0,
//   per frame k >= 1: POSITION delta, NORMAL delta (float32 3N),
//   the sampler input (float32 S) and output (float32 S (S-1)).
#include "surface/gltf.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace wavetank {

namespace {

constexpr const char* kGenerator = "wavetank";
constexpr std::uint32_t kMagic = 0x46546C67, kJson = 0x4E4F534A, kBin = 0x004E4942;
constexpr int kFloat = 5126, kUint = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

struct Bounds {
  std::array<float, 3> lo{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                          std::numeric_limits<float>::max()};
  std::array<float, 3> hi{-std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
                          -std::numeric_limits<float>::max()};
  void add(const std::vector<float>& v) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      lo[i % 3] = std::min(lo[i % 3], v[i]);
      hi[i % 3] = std::max(hi[i % 3], v[i]);
    }
  }
};

// Frame 0 as float32, or frame k's delta from frame 0 computed in double and
// rounded once (the decoded sum differs from the frame by float32 rounding).
std::vector<float> as_float(const std::vector<double>& v, const std::vector<double>* base) {
  std::vector<float> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<float>(base ? v[i] - (*base)[i] : v[i]);
  return out;
}

nlohmann::json vec3(const std::array<float, 3>& a) {
  return nlohmann::json::array({a[0], a[1], a[2]});  // float -> double is exact, so the bounds are the data's
}

void put(std::ofstream& f, const void* p, std::size_t n) { f.write(static_cast<const char*>(p), static_cast<std::streamsize>(n)); }
void put_u32(std::ofstream& f, std::uint32_t v) { put(f, &v, 4); }  // little-endian hosts only (x86-64, aarch64)

}  // namespace

void write_glb(const std::string& path, const TriMesh& mesh, const std::vector<double>& times,
               const GltfFrameSource& frame) {
  const std::size_t S = times.size(), N = static_cast<std::size_t>(mesh.nx) * mesh.ny, T = mesh.tris.size();
  if (S == 0) throw std::invalid_argument("glTF: no frames to write");
  std::vector<float> input(S);
  for (std::size_t k = 0; k < S; ++k) {
    input[k] = static_cast<float>(times[k]);
    if (!(input[k] >= 0)) throw std::invalid_argument("glTF: the time " + std::to_string(times[k]) + " is negative");
    if (k > 0 && !(input[k] > input[k - 1]))
      throw std::invalid_argument("glTF: the times " + std::to_string(times[k - 1]) + " and " +
                                  std::to_string(times[k]) + " are not strictly increasing as float32");
  }
  // pass 1: every POSITION accessor's bounds (the JSON precedes the data)
  std::vector<double> p0, n0, p, n;
  frame(0, p0, n0);
  if (p0.size() != 3 * N || n0.size() != 3 * N) throw std::invalid_argument("glTF: a frame is not 3 per grid node");
  std::vector<Bounds> bounds(S);
  bounds[0].add(as_float(p0, nullptr));
  for (std::size_t k = 1; k < S; ++k) {
    frame(k, p, n);
    bounds[k].add(as_float(p, &p0));
  }

  nlohmann::json views = nlohmann::json::array(), accessors = nlohmann::json::array();
  std::size_t offset = 0;
  auto add = [&](std::size_t count, int component, const char* type, std::size_t bytes, int target) {
    nlohmann::json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (target) v["target"] = target;
    views.push_back(v);
    accessors.push_back({{"bufferView", views.size() - 1}, {"componentType", component}, {"count", count}, {"type", type}});
    offset += bytes;
    return accessors.size() - 1;
  };
  const std::size_t idx = add(3 * T, kUint, "SCALAR", 12 * T, kElementArrayBuffer);
  std::uint32_t max_index = 0;
  for (const auto& t : mesh.tris)
    for (int v : t) max_index = std::max(max_index, static_cast<std::uint32_t>(v));
  accessors[idx]["min"] = nlohmann::json::array({0});
  accessors[idx]["max"] = nlohmann::json::array({max_index});
  nlohmann::json prim = {{"indices", idx}, {"mode", 4}};
  const std::size_t pos = add(N, kFloat, "VEC3", 12 * N, kArrayBuffer);
  accessors[pos]["min"] = vec3(bounds[0].lo);
  accessors[pos]["max"] = vec3(bounds[0].hi);
  prim["attributes"] = {{"POSITION", pos}, {"NORMAL", add(N, kFloat, "VEC3", 12 * N, kArrayBuffer)}};
  nlohmann::json targets = nlohmann::json::array(), names = nlohmann::json::array();
  for (std::size_t k = 1; k < S; ++k) {
    const std::size_t d = add(N, kFloat, "VEC3", 12 * N, kArrayBuffer);
    accessors[d]["min"] = vec3(bounds[k].lo);
    accessors[d]["max"] = vec3(bounds[k].hi);
    targets.push_back({{"POSITION", d}, {"NORMAL", add(N, kFloat, "VEC3", 12 * N, kArrayBuffer)}});
    char buf[48];
    std::snprintf(buf, sizeof buf, "t = %.9g", times[k]);
    names.push_back(buf);
  }
  nlohmann::json gltf = {
      {"asset", {{"version", "2.0"}, {"generator", kGenerator}}},
      {"scene", 0},
  };
  gltf["scenes"] = nlohmann::json::array({nlohmann::json{{"nodes", nlohmann::json::array({0})}}});
  // -90 degrees about x: wavetank's z up becomes glTF's y up
  nlohmann::json node = {{"mesh", 0}, {"name", "surface"}};
  node["rotation"] = nlohmann::json::array({-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)});
  gltf["nodes"] = nlohmann::json::array({node});
  nlohmann::json m = {{"name", "surface"}};
  if (S > 1) {
    prim["targets"] = targets;
    m["weights"] = std::vector<double>(S - 1, 0.0);
    m["extras"] = {{"targetNames", names}};
    const std::size_t in = add(S, kFloat, "SCALAR", 4 * S, 0);
    accessors[in]["min"] = nlohmann::json::array({input.front()});
    accessors[in]["max"] = nlohmann::json::array({input.back()});
    const std::size_t out = add(S * (S - 1), kFloat, "SCALAR", 4 * S * (S - 1), 0);
    nlohmann::json sampler = {{"input", in}, {"output", out}, {"interpolation", "LINEAR"}};
    nlohmann::json channel = {{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}};
    nlohmann::json anim = {{"name", "snapshots"}};
    anim["samplers"] = nlohmann::json::array({sampler});
    anim["channels"] = nlohmann::json::array({channel});
    gltf["animations"] = nlohmann::json::array({anim});
  }
  m["primitives"] = nlohmann::json::array({prim});
  gltf["meshes"] = nlohmann::json::array({m});
  gltf["accessors"] = accessors;
  gltf["bufferViews"] = views;
  gltf["buffers"] = nlohmann::json::array({nlohmann::json{{"byteLength", offset}}});
  std::string json = gltf.dump();
  json.resize((json.size() + 3) / 4 * 4, ' ');  // chunks are 4-byte aligned; JSON pads with spaces
  const std::uint64_t total = 12 + 8 + json.size() + 8 + offset;
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("glTF: the .glb would be " + std::to_string(total) +
                                " bytes, past the format's 4 GiB limit (export fewer snapshots)");

  // pass 2: the file
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error("cannot write " + path);
  put_u32(f, kMagic);
  put_u32(f, 2);
  put_u32(f, static_cast<std::uint32_t>(total));
  put_u32(f, static_cast<std::uint32_t>(json.size()));
  put_u32(f, kJson);
  put(f, json.data(), json.size());
  put_u32(f, static_cast<std::uint32_t>(offset));
  put_u32(f, kBin);
  for (const auto& t : mesh.tris)
    for (int v : t) put_u32(f, static_cast<std::uint32_t>(v));
  auto put_floats = [&](const std::vector<float>& v) { put(f, v.data(), 4 * v.size()); };
  put_floats(as_float(p0, nullptr));
  put_floats(as_float(n0, nullptr));
  for (std::size_t k = 1; k < S; ++k) {
    frame(k, p, n);
    put_floats(as_float(p, &p0));
    put_floats(as_float(n, &n0));
  }
  if (S > 1) {
    put_floats(input);
    std::vector<float> w(S - 1);
    for (std::size_t k = 0; k < S; ++k) {
      std::fill(w.begin(), w.end(), 0.f);
      if (k > 0) w[k - 1] = 1.f;
      put_floats(w);
    }
  }
  if (!f.flush()) throw std::runtime_error("write failed: " + path);
}

bool is_wavetank_glb(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::uint32_t head[5];
  if (!f.read(reinterpret_cast<char*>(head), sizeof head)) return false;
  if (head[0] != kMagic || head[1] != 2 || head[4] != kJson || head[3] > (64u << 20)) return false;
  std::string json(head[3], '\0');
  if (!f.read(json.data(), static_cast<std::streamsize>(json.size()))) return false;
  const auto j = nlohmann::json::parse(json, nullptr, false);
  return j.is_object() && j.contains("asset") && j["asset"].is_object() && j["asset"].value("generator", "") == kGenerator;
}

}  // namespace wavetank
