// Dispersion relations, for references, plots and fits (docs/theory.md s.2, s.6).
// Pre-tensioned lattice, transverse stiffness per spring kt = c (1 - s):
//   with diagonals:  omega^2 = (2 kt / m) (4 - Cx - Cy - 2 Cx Cy)
//   sides only:      omega^2 = (2 kt / m) (2 - Cx - Cy)
// (Cx = cos kx h; from m u'' = kt sum_nb (u_nb - u) with u = e^{i k.x}: the
// four sides give 2Cx + 2Cy - 4, the four diagonals 2cos(kx+ky)h +
// 2cos(kx-ky)h - 4 = 4 Cx Cy - 4.) Long waves: c0 = h sqrt(3 kt / m) with
// diagonals, h sqrt(kt / m) without.
// Continuum membrane: omega = c0 |k|.
// Water (linear gravity-capillary, depth d): omega^2 = (g k + sigma/rho k^3) tanh(k d).
// Sides and diagonals with their own stiffness (the rest state of the paper's
// stretch c (1 - L/l) with an approximate 1/l, docs/theory.md s.5):
//   m omega^2 = k_side (4 - 2 Cx - 2 Cy) + k_diag (4 - 4 Cx Cy),
//   c0^2 = h^2 (k_side + 2 k_diag) / m.
// Symplectic Euler on q'' = -omega^2 q has the exact discrete frequency
// Omega = 2 asin(omega dt / 2) / dt (cos(Omega dt) = 1 - (omega dt)^2 / 2),
// Omega / omega - 1 = (omega dt)^2 / 24 + O((omega dt)^4); unstable for omega dt >= 2.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#include "models/inv_sqrt.hpp"
#include "models/lattice_dispersion.hpp"
#include "models/params.hpp"

namespace wavetank {

// The lattice with side and diagonal springs of their own transverse
// stiffness (wavenumbers per length unit).
struct LatticeDispersion {
  double h = 1, m = 4;
  double k_side = 0, k_diag = 0;  // transverse stiffness per spring

  double omega2(double kx, double ky) const {
    const double cx = std::cos(kx * h), cy = std::cos(ky * h);
    return (k_side * (4 - 2 * cx - 2 * cy) + k_diag * (4 - 4 * cx * cy)) / m;
  }
  double omega(double kx, double ky) const { return std::sqrt(std::max(0.0, omega2(kx, ky))); }
  double c0() const { return h * std::sqrt((k_side + 2 * k_diag) / m); }
  // Group velocity grad_k omega (analytic derivative of omega2 / (2 omega)).
  void group_velocity(double kx, double ky, double& vx, double& vy) const;
  // Largest |v_g| of wavevectors along the unit direction (ex, ey), |k| h in
  // (0, kmax_h]: the fastest signal along an axis or a diagonal ray (by
  // symmetry v_g is parallel to k there).
  double max_group_speed_along(double ex, double ey, double kmax_h = M_PI, int samples = 4000) const;
  // Largest |v_g| over the whole Brillouin zone (grid search).
  double max_group_speed(int samples = 400) const;
};

// The scene's nominal pre-tension s (exact 1/l).
LatticeDispersion lattice_dispersion(const ModelParams& p);

// Rest-state s_eff = s |D| * (approximate 1/l)(|D|^2) of a spring of rest
// bond length |D| under the paper's stretch c (1 - L/l): an approximate 1/l
// that errs low makes s_eff < s, a hidden pre-tension (docs/theory.md s.5).
template <class T>
double effective_s(const ModelParams& p, double bond_length) {
  const T l2 = static_cast<T>(bond_length * bond_length);
  const T il = inv_sqrt<T>(l2, p.inv_sqrt, p.newton_iterations);
  return p.s * static_cast<double>(static_cast<T>(bond_length) * il);
}

// The lattice the rest state of a paper-stretch model actually is, with the
// 1/l kind of p, evaluated in precision T.
template <class T>
LatticeDispersion lattice_dispersion_paper_stretch(const ModelParams& p) {
  LatticeDispersion L;
  L.h = p.h;
  L.m = p.m;
  L.k_side = p.c * (1 - effective_s<T>(p, p.h));
  L.k_diag = p.diagonals ? p.c * (1 - effective_s<T>(p, p.h * std::sqrt(2.0))) : 0.0;
  return L;
}

// The uniform s that gives the long-wave speed c0.
double equivalent_s(const ModelParams& p, double c0);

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
