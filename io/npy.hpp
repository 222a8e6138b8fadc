// Minimal NumPy .npy (format 1.0) writer/reader for float64 C-order arrays,
// so numpy.load reads snapshots directly.
#pragma once
#include <string>
#include <vector>

namespace wavetank {

void write_npy(const std::string& path, const std::vector<std::size_t>& shape, const double* data);
struct NpyArray {
  std::vector<std::size_t> shape;
  std::vector<double> data;
};
NpyArray read_npy(const std::string& path);  // float64 little-endian C-order only

}  // namespace wavetank
