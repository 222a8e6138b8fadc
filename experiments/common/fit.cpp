// fit_line (fit.hpp) through gsl_fit_linear: GSL forms the same centred sums
// (as running means) as the closed form it replaces, so fits agree with it to
// round-off; cov11 = s^2 / sum (x - mean x)^2 with s^2 = sumsq / (n - 2) is
// the square of the slope's standard error.
#include "experiments/common/fit.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>

namespace wavetank::exp {

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  f.n = x.size();
  if (f.n < 2 || y.size() != f.n) return f;
  // all x equal: GSL would divide 0 by 0; no line, as before
  if (std::all_of(x.begin(), x.end(), [&](double v) { return v == x.front(); })) return f;
  double c0 = 0, c1 = 0, cov00 = 0, cov01 = 0, cov11 = 0, sumsq = 0;
  gsl_fit_linear(x.data(), 1, y.data(), 1, f.n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  f.intercept = c0;
  f.slope = c1;
  f.rms = std::sqrt(sumsq / static_cast<double>(f.n));
  f.slope_se = f.n > 2 ? std::sqrt(cov11) : NAN;
  return f;
}

}  // namespace wavetank::exp
