// A result directory's surface, one snapshot at a time, for the commands that
// turn a result into something another tool opens (mesh, export, render).
// Opening validates everything before any frame is read: the result's files
// (io::read_result_index: meta.json, heights.npy's header, snapshots.csv),
// meta.json's "written_by": "wavetank" marker (or, for a result written
// before markers existed, its provenance git revision), at least one snapshot,
// positions.npy's and (when
// present) normals.npy's and velocities.npy's headers against heights.npy's
// shape, and the grid
// step and edges of meta.json's scene, which the normals need.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "io/npy.hpp"
#include "models/params.hpp"

namespace wavetank {

class ResultSurface {
 public:
  // Throws ResultError (not a wavetank result, a bad file) or NpyError.
  explicit ResultSurface(const std::string& dir);
  const std::string& dir() const { return dir_; }
  const ModelParams& params() const { return params_; }
  std::size_t frames() const { return times_.size(); }
  std::size_t nodes() const { return static_cast<std::size_t>(params_.nx) * params_.ny; }
  const std::vector<double>& times() const { return times_; }
  bool recorded_normals() const { return normals_.has_value(); }
  bool recorded_velocities() const { return velocities_.has_value(); }

  // Snapshot k (k < frames()), double, rows j then columns i.
  std::vector<double> heights(std::size_t k) const;    // nodes()
  std::vector<double> positions(std::size_t k) const;  // 3 nodes(), absolute
  // normals.npy's frame when the run recorded it, else the run's own formula
  // (grid_normals, models/model.hpp) on the positions: the same numbers.
  std::vector<double> normals(std::size_t k) const;
  std::vector<double> normals(std::size_t k, const std::vector<double>& pos) const;
  // velocities.npy's frame (3 nodes()); only when recorded_velocities().
  std::vector<double> velocities(std::size_t k) const;

 private:
  std::string dir_;
  ModelParams params_;
  std::vector<double> times_;
  NpyHeader heights_, positions_;
  std::optional<NpyHeader> normals_, velocities_;
};

}  // namespace wavetank
