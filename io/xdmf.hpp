// A surface time series that ParaView (and VisIt) open as an animated mesh:
// one HDF5 file holding every snapshot's datasets, and one XDMF 3 file
// describing them (xdmf.org, "XDMF Model and Format"): a Temporal collection
// of Uniform grids, one per snapshot, each with its Time, the Triangle
// topology (shared, one dataset), the XYZ geometry and Node attributes.
//
// HDF5 layout (the C API of Debian's libhdf5):
//   /                  attributes written_by = "wavetank", nx, ny
//   /topology          int32   [T, 3]   triangles over node k = j nx + i
//   /time              float64 [S]      snapshot times
//   /frames/NNNNNN/positions  float64 [nx ny, 3]  absolute node positions
//   /frames/NNNNNN/height     float64 [nx ny]
//   /frames/NNNNNN/normal     float64 [nx ny, 3]  unit vertex normals
//   /frames/NNNNNN/velocity   float64 [nx ny, 3]  node velocities (when the
//                                                 result recorded them)
// Frames are written as they come (nothing but one frame in memory).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace wavetank::io {

class XdmfSeriesWriter {
 public:
  // Creates (truncates) h5_path; throws std::runtime_error on an HDF5 failure.
  XdmfSeriesWriter(const std::string& h5_path, int nx, int ny, const std::vector<std::array<int, 3>>& triangles);
  ~XdmfSeriesWriter();
  XdmfSeriesWriter(const XdmfSeriesWriter&) = delete;
  XdmfSeriesWriter& operator=(const XdmfSeriesWriter&) = delete;

  // One snapshot: nx ny heights, 3 nx ny positions and normals, and 3 nx ny
  // velocities or nullptr (every frame alike: the attributes are listed once
  // per frame in the same form).
  void frame(double t, const double* heights, const double* positions3, const double* normals3,
             const double* velocities3 = nullptr);
  // Writes /time, closes the HDF5 file, then writes the XDMF text to
  // xdmf_path, naming the HDF5 file as h5_name (relative to the .xdmf).
  void finish(const std::string& xdmf_path, const std::string& h5_name);

 private:
  std::int64_t file_ = -1;  // hid_t
  int nx_, ny_;
  std::size_t triangles_;
  int velocity_ = -1;  // whether the frames carry velocities; -1 before the first frame
  std::vector<double> times_;
};

// Is PATH an HDF5 file whose root carries written_by = "wavetank"?
bool is_wavetank_h5(const std::string& path);
// Is PATH an XDMF file carrying the comment this writer puts on its second line?
bool is_wavetank_xdmf(const std::string& path);

}  // namespace wavetank::io
