// 1/sqrt(x): exact, or the paper's fast approximation (bit-trick seed plus
// Newton-Raphson refinement y <- y (1.5 - 0.5 x y^2)). The approximation errs
// low after refinement, which acts like a too-short rest length (hidden
// pre-tension, physics.md section 5); results say which one was used.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>

namespace wavetank {

enum class InvSqrtKind { exact, fast };

inline float fast_inv_sqrt(float x, int newton) {
  std::uint32_t i;
  std::memcpy(&i, &x, sizeof i);
  i = 0x5f3759dfu - (i >> 1);
  float y;
  std::memcpy(&y, &i, sizeof y);
  const float hx = 0.5f * x;
  for (int k = 0; k < newton; ++k) y = y * (1.5f - hx * y * y);
  return y;
}

inline double fast_inv_sqrt(double x, int newton) {
  std::uint64_t i;
  std::memcpy(&i, &x, sizeof i);
  i = 0x5fe6eb50c7b537a9ull - (i >> 1);
  double y;
  std::memcpy(&y, &i, sizeof y);
  const double hx = 0.5 * x;
  for (int k = 0; k < newton; ++k) y = y * (1.5 - hx * y * y);
  return y;
}

template <class T>
inline T inv_sqrt(T x, InvSqrtKind kind, int newton) {
  if (kind == InvSqrtKind::exact) return T(1) / std::sqrt(x);
  return fast_inv_sqrt(x, newton);
}

}  // namespace wavetank
