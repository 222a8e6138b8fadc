// The linear vertical dispersion of the pre-tensioned spring-mass lattice
// (docs/theory.md): transverse stiffness per spring kt = c (1 - s),
//   with diagonals:  omega^2 = (2 kt / m) (4 - Cx - Cy - 2 Cx Cy)
//   sides only:      omega^2 = (2 kt / m) (2 - Cx - Cy),   Cx = cos kx h,
// long waves c0 = h sqrt(3 kt / m) (h sqrt(kt / m) without diagonals), and
// the frequency the paper's symplectic Euler produces for a mode of
// frequency omega. The model's registry row and the references both use it.
#pragma once
#include <algorithm>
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

// omega of the lattice mode at wavenumbers (kx, ky) per length unit.
inline double lattice_omega(const ModelParams& p, double kx, double ky) {
  return std::sqrt(std::max(0.0, lattice_omega2(p, kx * p.h, ky * p.h)));
}

// Frequency symplectic Euler actually produces for a mode of frequency omega;
// NaN where the scheme is unstable (omega dt >= 2).
inline double symplectic_euler_omega(double omega, double dt) {
  const double th = omega * dt;
  if (th >= 2.0) return std::numeric_limits<double>::quiet_NaN();
  return 2.0 * std::asin(0.5 * th) / dt;
}

}  // namespace wavetank
