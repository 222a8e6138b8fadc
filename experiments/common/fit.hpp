// Ordinary least-squares line y = a + b x through GSL's gsl_fit_linear, with
// the rms residual and the standard error of the slope; the one line fit of
// the experiments: front speeds (radius against time), power laws and order
// slopes (log-log), wake angles.
#pragma once
#include <cmath>
#include <vector>

namespace wavetank::exp {

struct LineFit {
  double intercept = NAN, slope = NAN, rms = NAN, slope_se = NAN;
  std::size_t n = 0;
  bool ok() const { return n >= 3 && std::isfinite(slope); }
};

// NaN fields (n kept) for fewer than two points, sizes that differ, or x all
// equal (no line); slope_se NaN for two points (no residual degree of freedom).
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace wavetank::exp
