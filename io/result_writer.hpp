// Writes a RESULT directory through io::OutputDir (io/output_dir.hpp): the
// path rules, the lock, this run's own DIR.partial-<pid>-<random> renamed (or
// swapped) into place only when complete, so an interrupted run leaves
// nothing that looks finished and never loses what was there. Layout:
//   series.csv      t, step, energies, momenta, max/min height, probe heights
//   snapshots.csv   index, t, step
//   heights.npy     float64 [S, ny, nx]
//   positions.npy   float64 [S, ny, nx, 3]  (when recorded)
//   normals.npy     float64 [S, ny, nx, 3]  (when recorded)
//   meta.json       provenance, the full resolved scene, run status, stats,
//                   and (added at commit) "written_by": "wavetank", "files"
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/output_dir.hpp"
#include "io/result.hpp"

namespace wavetank {

class ResultWriter final : public ResultSink {
 public:
  // `out` was opened (rules checked, lock held) before any work was done.
  ResultWriter(io::OutputDir out, const ModelParams& p, std::size_t n_probes);
  ~ResultWriter() override = default;  // an uncommitted OutputDir removes its partial directory
  void series(const SeriesRow& row) override;
  void snapshot(double t, long step, const double* heights, const double* positions,
                const double* normals) override;
  // Extra files written into the result directory before commit.
  std::string partial_path(const std::string& name) const { return out_.path(name); }
  // Writes the files and meta.json, then commits the OutputDir.
  void commit(const nlohmann::json& meta);
  std::size_t snapshot_count() const { return snap_t_.size(); }

 private:
  io::OutputDir out_;
  int nx_, ny_;
  std::size_t n_probes_;
  std::string csv_;
  std::vector<double> snap_t_;
  std::vector<long> snap_step_;
  std::vector<double> h_, pos_, nrm_;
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
