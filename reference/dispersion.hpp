// Dispersion relations, for references, plots and fits (physics.md s.2, s.6).
// Pre-tensioned lattice, transverse stiffness per spring kt = c (1 - s):
//   with diagonals:  omega^2 = (2 kt / m) (4 - Cx - Cy - 2 Cx Cy)
//   sides only:      omega^2 = (2 kt / m) (2 - Cx - Cy)
// (Cx = cos kx h; from m u'' = kt sum_nb (u_nb - u) with u = e^{i k.x}: the
// four sides give 2Cx + 2Cy - 4, the four diagonals 2cos(kx+ky)h +
// 2cos(kx-ky)h - 4 = 4 Cx Cy - 4.) Long waves: c0 = h sqrt(3 kt / m) with
// diagonals, h sqrt(kt / m) without.
// Continuum membrane: omega = c0 |k|.
// Water (linear gravity-capillary, depth d): omega^2 = (g k + sigma/rho k^3) tanh(k d).
#pragma once
#include <cmath>
#include <limits>

#include "models/params.hpp"

namespace wavetank {

inline double transverse_stiffness(const ModelParams& p) { return p.c * (1.0 - p.s); }

// omega^2 of the linear vertical lattice mode at (kx h, ky h).
inline double lattice_omega2(const ModelParams& p, double kxh, double kyh) {
  const double Cx = std::cos(kxh), Cy = std::cos(kyh);
  const double f = p.diagonals ? 4.0 - Cx - Cy - 2.0 * Cx * Cy : 2.0 - Cx - Cy;
  return 2.0 * transverse_stiffness(p) / p.m * f;
}

// Long-wave speed of the lattice (length units per time unit).
inline double membrane_speed(const ModelParams& p) {
  return p.h * std::sqrt((p.diagonals ? 3.0 : 1.0) * transverse_stiffness(p) / p.m);
}

inline double membrane_omega(const ModelParams& p, double k) { return membrane_speed(p) * k; }

struct WaterConstants {
  double g = 9.81;        // m/s^2
  double sigma = 0.0728;  // N/m (clean water, ~20 C)
  double rho = 1000.0;    // kg/m^3
};

// depth = +inf (or any d with k d > 20: tanh = 1 to double precision) is deep water.
inline double water_omega2(double k, double depth, const WaterConstants& w = {}) {
  const double th = std::isinf(depth) || k * depth > 20 ? 1.0 : std::tanh(k * depth);
  return (w.g * k + w.sigma / w.rho * k * k * k) * th;
}
inline double water_omega(double k, double depth, const WaterConstants& w = {}) {
  return std::sqrt(water_omega2(k, depth, w));
}
inline double water_phase_speed(double k, double depth, const WaterConstants& w = {}) {
  return water_omega(k, depth, w) / k;
}
// d omega / d k by the analytic derivative.
inline double water_group_speed(double k, double depth, const WaterConstants& w = {}) {
  const double s = w.sigma / w.rho;
  const bool deep = std::isinf(depth) || k * depth > 20;
  const double th = deep ? 1.0 : std::tanh(k * depth);
  const double sech2 = deep ? 0.0 : 1.0 - th * th;
  const double F = w.g * k + s * k * k * k;
  const double dw2 = (w.g + 3 * s * k * k) * th + (deep ? 0.0 : F * depth * sech2);
  return dw2 / (2 * std::sqrt(F * th));
}

// Minimum of the phase speed over k, found numerically (golden section on
// log k in [kmin, kmax]); returns k at the minimum and c there.
struct SpeedMinimum {
  double k = 0, c = 0;
};
SpeedMinimum water_min_phase_speed(double depth, const WaterConstants& w = {}, double kmin = 1.0,
                                   double kmax = 1e5);

}  // namespace wavetank
