// Ordinary least-squares line y = a + b x (closed form), with the rms
// residual and the standard error of the slope; used for front speeds
// (radius against time) and power laws (log-log).
#pragma once
#include <cmath>
#include <vector>

namespace wavetank::exp {

struct LineFit {
  double intercept = NAN, slope = NAN, rms = NAN, slope_se = NAN;
  std::size_t n = 0;
  bool ok() const { return n >= 3 && std::isfinite(slope); }
};

inline LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  f.n = x.size();
  if (f.n < 2 || y.size() != f.n) return f;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= f.n;
  my /= f.n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (sxx <= 0) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double ss = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    const double r = y[i] - f.intercept - f.slope * x[i];
    ss += r * r;
  }
  f.rms = std::sqrt(ss / f.n);
  f.slope_se = f.n > 2 ? std::sqrt(ss / (f.n - 2) / sxx) : NAN;
  return f;
}

}  // namespace wavetank::exp
