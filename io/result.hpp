// The RESULT seam: what a run (simulation or reference) produces. A sink gets
// time-series rows and snapshots; result_writer.hpp writes them to disk as
// series.csv, heights.npy, positions.npy, normals.npy, velocities.npy,
// snapshots.csv and meta.json.
#pragma once
#include <string>
#include <optional>
#include <vector>

#include "models/model.hpp"

namespace wavetank {

struct SeriesRow {
  double t = 0;
  long step = 0;
  Energy energy;
  Momentum momentum;
  double max_height = 0, min_height = 0;
  // the method's modified energy (run/modified_energy.hpp): a series.csv
  // column after min_height when the method has one, absent otherwise
  std::optional<double> modified_energy;
  std::vector<double> probes;  // heights at the probe nodes
};

class ResultSink {
 public:
  virtual ~ResultSink() = default;
  virtual void series(const SeriesRow& row) = 0;
  // heights: nx*ny; positions: 3*nx*ny absolute or nullptr; normals: 3*nx*ny or nullptr
  virtual void snapshot(double t, long step, const double* heights, const double* positions,
                        const double* normals) = 0;
  // The same frame with the nodes' velocities (3*nx*ny, d positions / dt, or
  // nullptr): what the recorders call. A sink that keeps no velocities (the
  // in-memory ones) takes the frame as a snapshot without them.
  virtual void frame(double t, long step, const double* heights, const double* positions, const double* normals,
                     const double* /*velocities*/) {
    snapshot(t, step, heights, positions, normals);
  }
};

// Nearest node of each probe (x, y).
std::vector<int> probe_nodes(const ModelParams& p, const std::vector<std::array<double, 2>>& probes);

}  // namespace wavetank
