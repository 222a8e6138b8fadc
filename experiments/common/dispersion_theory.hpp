// Linear dispersion relations the experiments compare with, in grid units
// (h, the model's time unit) unless a name says otherwise. Interim home: the
// reference library (reference/, FFTW) will own these; move the callers there
// once it lands and delete this header.
//
// Pre-tensioned lattice (physics.md s.2), Cx = cos(kx h), Cy = cos(ky h):
//   with diagonals:    omega^2 = (2 c (1-s) / m) (4 - Cx - Cy - 2 Cx Cy)
//   without diagonals: omega^2 = (2 c (1-s) / m) (2 - Cx - Cy)
// Derivation: every spring of rest bond D carries tension c (1-s)|D| and so
// has transverse stiffness c (1-s) (tension / length). A vertical plane wave
// u = exp(i k.X) on node X feels sum_D c (1-s) (cos(k.D) - 1) over its
// neighbours D: sides +-x, +-y give 2(1-Cx) + 2(1-Cy); the four diagonals
// give 2(1-cos(kx+ky)) + 2(1-cos(kx-ky)) = 4 (1 - Cx Cy).
// Long waves: omega = c0 |k|, c0 = h sqrt(3 c (1-s) / m) with diagonals,
// h sqrt(c (1-s) / m) without (the membrane limit).
// Symplectic Euler on m q'' = -m omega^2 q (gamma = 0) has the exact discrete
// frequency Omega = 2 asin(omega dt / 2) / dt (cos(Omega dt) = 1 - (omega dt)^2 / 2),
// Omega / omega - 1 = (omega dt)^2 / 24 + O((omega dt)^4); unstable for omega dt >= 2.
// Water (physics.md s.6): omega^2 = (g k + (sigma / rho) k^3) tanh(k d), SI units.
#pragma once
#include <cmath>

namespace wavetank::theory {

struct LatticeParams {
  double h = 1, m = 4, c = 7, s = 1;
  bool diagonals = true;
};

inline double lattice_omega(const LatticeParams& p, double kx, double ky) {
  const double Cx = std::cos(kx * p.h), Cy = std::cos(ky * p.h);
  const double shape = p.diagonals ? 4.0 - Cx - Cy - 2.0 * Cx * Cy : 2.0 - Cx - Cy;
  return std::sqrt(std::max(0.0, 2.0 * p.c * (1.0 - p.s) / p.m * shape));
}

inline double membrane_speed(const LatticeParams& p) {
  return p.h * std::sqrt((p.diagonals ? 3.0 : 1.0) * p.c * (1.0 - p.s) / p.m);
}

inline double membrane_omega(const LatticeParams& p, double k) { return membrane_speed(p) * k; }

// Frequency symplectic Euler actually produces for a mode of frequency omega;
// NaN where the scheme is unstable (omega dt >= 2).
inline double symplectic_euler_omega(double omega, double dt) {
  const double th = omega * dt;
  if (th >= 2.0) return NAN;
  return 2.0 * std::asin(0.5 * th) / dt;
}

struct Water {
  double g = 9.81;         // m/s^2
  double sigma = 0.0728;   // N/m
  double rho = 1000.0;     // kg/m^3
  double depth = 1.0;      // m
};

// omega (rad/s) of a linear gravity-capillary wave of wavenumber k (rad/m).
inline double water_omega(const Water& w, double k) {
  return std::sqrt((w.g * k + w.sigma / w.rho * k * k * k) * std::tanh(k * w.depth));
}

}  // namespace wavetank::theory
