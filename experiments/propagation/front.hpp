// Front of a spreading disturbance (docs/theory.md s.7): along a ray from the
// source node, the outermost node whose |height| reaches a threshold
// (a fraction of the largest |height| on the grid at that time), with the
// crossing placed by linear interpolation towards the next node outward.
// A ray is an axis (step h) or a diagonal (step h sqrt 2).
#pragma once
#include <cmath>
#include <vector>

namespace wavetank::exp {

struct Ray {
  int di, dj;  // node step along the ray
  const char* name;
};

// NaN when no node on the ray reaches the threshold.
inline double front_radius(const std::vector<double>& z, int nx, int ny, int ic, int jc, const Ray& ray, double h,
                           double threshold) {
  const double step = h * std::hypot(double(ray.di), double(ray.dj));
  int last = -1;
  std::vector<double> a;
  for (int q = 0;; ++q) {
    const int i = ic + q * ray.di, j = jc + q * ray.dj;
    if (i < 0 || j < 0 || i >= nx || j >= ny) break;
    a.push_back(std::abs(z[static_cast<std::size_t>(j) * nx + i]));
    if (a.back() >= threshold) last = q;
  }
  if (last < 0) return NAN;
  if (last + 1 >= static_cast<int>(a.size())) return last * step;
  const double lo = a[last], hi = a[last + 1];  // lo >= threshold > hi
  const double frac = lo > hi ? (lo - threshold) / (lo - hi) : 0.0;
  return (last + frac) * step;
}

}  // namespace wavetank::exp
