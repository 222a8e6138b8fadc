// Writes a RESULT directory through io::OutputDir (io/output_dir.hpp): the
// path rules, the lock, this run's own DIR.partial-<pid>-<random> renamed (or
// swapped) into place only when complete, so an interrupted run leaves
// nothing that looks finished and never loses what was there. Layout:
//   series.csv      t, step, energies, momenta, max/min height, the modified
//                   energy (symplectic Euler, velocity Verlet), probe heights
//   snapshots.csv   index, t, step
//   heights.npy     float64 [S, ny, nx]
//   positions.npy   float64 [S, ny, nx, 3]  (when recorded)
//   normals.npy     float64 [S, ny, nx, 3]  (when recorded)
//   velocities.npy  float64 [S, ny, nx, 3]  (when recorded: d positions / dt)
//   meta.json       provenance, the full resolved scene, run status, stats,
//                   and (added at commit) "written_by": "wavetank", "files"
// Rows and frames are streamed into the partial directory as they come
// (series.csv, snapshots.csv and each .npy written through a fixed buffer; the
// .npy headers, written with room for any frame count, are patched at
// commit), so a run's memory does not grow with its length.
#pragma once
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/npy.hpp"
#include "io/output_dir.hpp"
#include "io/result.hpp"

namespace wavetank {

class ResultWriter final : public ResultSink {
 public:
  // `out` was opened (rules checked, lock held) before any work was done.
  ResultWriter(io::OutputDir out, const ModelParams& p, std::size_t n_probes);
  ~ResultWriter() override = default;  // files closed, then the uncommitted OutputDir removes its partial
  void series(const SeriesRow& row) override;
  void snapshot(double t, long step, const double* heights, const double* positions,
                const double* normals) override {
    frame(t, step, heights, positions, normals, nullptr);
  }
  void frame(double t, long step, const double* heights, const double* positions, const double* normals,
             const double* velocities) override;
  // Extra files written into the result directory before commit.
  std::string partial_path(const std::string& name) const { return out_.path(name); }
  // Closes the streamed files (patching the .npy headers), writes meta.json,
  // then commits the OutputDir.
  void commit(const nlohmann::json& meta);
  std::size_t snapshot_count() const { return snapshots_; }
  // What the writer itself holds in memory for the data: its stream buffers
  // (a constant, however long the run).
  static constexpr std::size_t kBuffer = 1u << 16;
  std::size_t buffered_bytes() const;

 private:
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  using File = std::unique_ptr<std::FILE, Closer>;
  File open_text(const std::string& name, const std::string& header);
  void put(std::FILE* f, const std::string& name, const std::string& line);
  void close_text(File& f, const std::string& name);
  void series_header(bool modified);

  io::OutputDir out_;  // first: destroyed last, after the files below are closed
  int nx_, ny_;
  std::size_t n_probes_;
  std::size_t snapshots_ = 0;
  int header_ = 0;  // series.csv header: 0 not yet, 1 written, 2 written with modified_energy
  File series_, snaps_;
  std::string line_;
  std::optional<NpyStreamWriter> h_, pos_, nrm_, vel_;
};

// Reads a result directory back (for compare and tests), validating every
// file before use (io/result_reader.cpp): meta.json (valid JSON, an object,
// the scene fields compare uses of the right types), heights.npy (the .npy
// checks of io/npy.hpp, shape [S, ny, nx] of a valid grid) and snapshots.csv
// (the header "index,t,step", then S rows of a consecutive index, a finite
// time and an integer step); a bad file throws ResultError naming the file,
// the line where there is one, and what was expected.
class ResultError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
struct ResultData {
  std::string dir;
  nlohmann::json meta;
  int nx = 0, ny = 0;
  std::vector<double> times;  // snapshot times
  std::vector<double> heights;  // [S, ny, nx]
};
ResultData read_result(const std::string& dir);
// The same checks without reading any frame (the exporters read one frame at
// a time): meta.json, heights.npy's header and snapshots.csv's times.
struct ResultIndex {
  std::string dir;
  nlohmann::json meta;
  int nx = 0, ny = 0;
  std::vector<double> times;
  NpyHeader heights;  // [S, ny, nx]
};
ResultIndex read_result_index(const std::string& dir);

}  // namespace wavetank
