// Writes a RESULT directory atomically: everything goes to DIR.partial and is
// renamed to DIR only when complete, so an interrupted run leaves nothing
// that looks finished. Layout:
//   series.csv      t, step, energies, momenta, max/min height, probe heights
//   snapshots.csv   index, t, step
//   heights.npy     float64 [S, ny, nx]
//   positions.npy   float64 [S, ny, nx, 3]  (when recorded)
//   normals.npy     float64 [S, ny, nx, 3]  (when recorded)
//   meta.json       provenance, the full resolved scene, run status, stats
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/result.hpp"

namespace wavetank {

class ResultWriter final : public ResultSink {
 public:
  ResultWriter(std::string dir, const ModelParams& p, std::size_t n_probes);
  ~ResultWriter() override;  // removes the partial directory if not committed
  void series(const SeriesRow& row) override;
  void snapshot(double t, long step, const double* heights, const double* positions,
                const double* normals) override;
  // Extra files written into the result directory before commit.
  std::string partial_path(const std::string& name) const { return partial_ + "/" + name; }
  // Writes the files and meta.json, then renames DIR.partial -> DIR.
  void commit(const nlohmann::json& meta);
  std::size_t snapshot_count() const { return snap_t_.size(); }

 private:
  std::string dir_, partial_;
  int nx_, ny_;
  std::size_t n_probes_;
  std::string csv_;
  std::vector<double> snap_t_;
  std::vector<long> snap_step_;
  std::vector<double> h_, pos_, nrm_;
  bool committed_ = false;
};

// Reads a result directory back (for compare and tests).
struct ResultData {
  std::string dir;
  nlohmann::json meta;
  int nx = 0, ny = 0;
  std::vector<double> times;  // snapshot times
  std::vector<double> heights;  // [S, ny, nx]
};
ResultData read_result(const std::string& dir);

}  // namespace wavetank
