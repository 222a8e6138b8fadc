// ResultSurface (result_surface.hpp).
#include "app/cli/result_surface.hpp"

#include <filesystem>

#include "io/result_writer.hpp"
#include "models/model.hpp"

namespace wavetank {

namespace {

std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string s = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
  return s + ")";
}

// The grid step and the four edges of meta.json's scene; a result of another
// shape is refused naming the field (the normals wrap on periodic edges).
void read_grid(const nlohmann::json& meta, const std::string& file, ModelParams& p) {
  const nlohmann::json* sc = meta.contains("scene") ? &meta["scene"] : nullptr;
  if (!sc || !sc->contains("grid") || !(*sc)["grid"].contains("h"))
    throw ResultError(file + ": has no \"scene\".\"grid\".\"h\" (not a result of this wavetank)");
  p.h = (*sc)["grid"]["h"].get<double>();  // checked > 0 by read_result_index
  const char* sides[4] = {"west", "east", "south", "north"};  // the order of ModelParams::edges
  const nlohmann::json b = sc->contains("boundary") ? (*sc)["boundary"] : nlohmann::json();
  for (int q = 0; q < 4; ++q) {
    const std::string field = std::string("\"scene\".\"boundary\".\"") + sides[q] + "\"";
    if (!b.is_object() || !b.contains(sides[q]) || !b[sides[q]].is_string())
      throw ResultError(file + ": " + field + " must be an edge kind (a string)");
    if (!parse_edge_kind(b[sides[q]].get<std::string>(), p.edges[static_cast<std::size_t>(q)]))
      throw ResultError(file + ": " + field + ": unknown edge kind '" + b[sides[q]].get<std::string>() + "'");
  }
}

}  // namespace

ResultSurface::ResultSurface(const std::string& dir) : dir_(dir) {
  namespace fs = std::filesystem;
  ResultIndex r = read_result_index(dir);
  const std::string meta = dir + "/meta.json";
  // the marker, or a result written before markers existed (the output rules'
  // test: a provenance git revision and no marker)
  const bool legacy = !r.meta.contains("written_by") && r.meta.contains("provenance") &&
                      r.meta["provenance"].is_object() && r.meta["provenance"].contains("git_revision") &&
                      r.meta["provenance"]["git_revision"].is_string();
  if (!legacy && (!r.meta.contains("written_by") || r.meta["written_by"] != "wavetank"))
    throw ResultError("'" + dir + "' is not a wavetank result (" + meta + " has no \"written_by\": \"wavetank\")");
  params_.nx = r.nx;
  params_.ny = r.ny;
  read_grid(r.meta, meta, params_);
  times_ = std::move(r.times);
  heights_ = r.heights;
  if (times_.empty()) throw ResultError("'" + dir + "' holds no snapshots (its scene's record.snapshots is empty)");
  const std::string pos = dir + "/positions.npy";
  if (!fs::exists(pos)) throw ResultError("'" + dir + "' has no positions.npy (run with record.positions = true)");
  positions_ = read_npy_header(pos);
  const std::vector<std::size_t> want{heights_.shape[0], heights_.shape[1], heights_.shape[2], 3};
  if (positions_.shape != want)
    throw NpyError(pos + ": its shape " + shape_text(positions_.shape) + " is not " + shape_text(want) +
                   " (heights.npy's frames and grid, 3 coordinates)");
  auto optional_vectors = [&](const char* name, std::optional<NpyHeader>& h) {
    const std::string path = dir + "/" + name;
    if (!fs::exists(path)) return;
    h = read_npy_header(path);
    if (h->shape != positions_.shape)
      throw NpyError(path + ": its shape " + shape_text(h->shape) + " is not positions.npy's " +
                     shape_text(positions_.shape));
  };
  optional_vectors("normals.npy", normals_);
  optional_vectors("velocities.npy", velocities_);
}

std::vector<double> ResultSurface::velocities(std::size_t k) const {
  if (!velocities_) throw std::logic_error("ResultSurface::velocities: " + dir_ + " recorded none");
  return read_npy_frames(dir_ + "/velocities.npy", *velocities_, k, 1);
}

std::vector<double> ResultSurface::heights(std::size_t k) const {
  return read_npy_frames(dir_ + "/heights.npy", heights_, k, 1);
}

std::vector<double> ResultSurface::positions(std::size_t k) const {
  return read_npy_frames(dir_ + "/positions.npy", positions_, k, 1);
}

std::vector<double> ResultSurface::normals(std::size_t k) const {
  if (normals_) return read_npy_frames(dir_ + "/normals.npy", *normals_, k, 1);
  return normals(k, positions(k));
}

std::vector<double> ResultSurface::normals(std::size_t k, const std::vector<double>& pos) const {
  if (normals_) return read_npy_frames(dir_ + "/normals.npy", *normals_, k, 1);
  std::vector<double> n(3 * nodes());
  grid_normals(params_, pos.data(), n.data());
  return n;
}

}  // namespace wavetank
