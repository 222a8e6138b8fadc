// Comparison of two results (simulation or reference) snapshot by snapshot:
//   err_max = max |a - b|,  err_l2 = sqrt(mean (a - b)^2) (RMS over nodes),
//   rel_l2  = ||a - b||_2 / ||b||_2  (B is taken as the reference),
// and an arrival error: the radial shift (length units) of A's azimuthally
// averaged profile about the first disturbance's centre relative to B's,
// from the peak of their cross-correlation (parabolic sub-bin), NaN when
// there is no disturbance centre or B's profile is flat.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "io/result_writer.hpp"

namespace wavetank {

class CompareError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SnapshotError {
  std::size_t index = 0;
  double t = 0;
  double err_max = 0, err_l2 = 0, rel_l2 = 0;
  double radial_shift = 0;
};

// Throws CompareError when grids or snapshot times differ, or when one is a
// reference damped at another rate than the other (naming model.gamma).
std::vector<SnapshotError> compare_results(const ResultData& a, const ResultData& b);
std::string compare_csv(const std::vector<SnapshotError>& rows);

}  // namespace wavetank
