// Linear theory of the vertical modes of the pre-tensioned lattice
// (physics.md s.2), just the few formulas the effect experiments need. The
// reference library (reference/, FFTW) will own these later; this header then
// becomes a thin forwarder.
//
// A spring under rest tension carries transverse stiffness k = c (1 - s_eff)
// (tension / length), where s_eff = L / l at rest. Side springs (k_side) join
// (i,j)-(i+-1,j), (i,j+-1); diagonals (k_diag) join (i+-1,j+-1). A plane wave
// uz = exp(i (kx x + ky y)) then has
//   m omega^2 = k_side (4 - 2 Cx - 2 Cy) + k_diag (4 - 4 Cx Cy),
// Cx = cos(kx h), Cy = cos(ky h); with k_side = k_diag = c (1-s) this is
//   omega^2 = (2 c (1-s) / m) (4 - Cx - Cy - 2 Cx Cy).
// Long waves: omega ~ c0 |k| with c0^2 = h^2 (k_side + 2 k_diag) / m
// (= 3 c (1-s) h^2 / m with diagonals, c (1-s) h^2 / m without).
#pragma once
#include <algorithm>
#include <cmath>

#include "models/inv_sqrt.hpp"
#include "models/params.hpp"

namespace wavetank::theory {

struct Lattice {
  double h = 1, m = 4;
  double k_side = 0, k_diag = 0;  // transverse stiffness per spring

  double omega2(double kx, double ky) const {
    const double cx = std::cos(kx * h), cy = std::cos(ky * h);
    return (k_side * (4 - 2 * cx - 2 * cy) + k_diag * (4 - 4 * cx * cy)) / m;
  }
  double omega(double kx, double ky) const { return std::sqrt(std::max(0.0, omega2(kx, ky))); }
  double c0() const { return h * std::sqrt((k_side + 2 * k_diag) / m); }
  // Group velocity vector grad_k omega (analytic derivative of omega2 / (2 omega)).
  void group_velocity(double kx, double ky, double& vx, double& vy) const {
    const double w = omega(kx, ky);
    if (w <= 0) {  // k -> 0 limit along the direction of k
      const double kn = std::hypot(kx, ky);
      vx = kn > 0 ? c0() * kx / kn : c0();
      vy = kn > 0 ? c0() * ky / kn : 0;
      return;
    }
    const double cx = std::cos(kx * h), cy = std::cos(ky * h), sx = std::sin(kx * h), sy = std::sin(ky * h);
    const double dwx = (k_side * 2 * sx + k_diag * 4 * sx * cy) * h / m;  // d omega2 / d kx
    const double dwy = (k_side * 2 * sy + k_diag * 4 * cx * sy) * h / m;
    vx = dwx / (2 * w);
    vy = dwy / (2 * w);
  }
  // Largest |v_g| of wavevectors pointing along the unit direction (ex, ey),
  // |k| h in (0, kmax_h]: the fastest signal along an axis or a diagonal ray
  // (by symmetry v_g is parallel to k on those rays).
  double max_group_speed_along(double ex, double ey, double kmax_h = M_PI, int samples = 4000) const {
    double best = 0;
    for (int q = 1; q <= samples; ++q) {
      const double kn = kmax_h * q / samples / h;
      double vx, vy;
      group_velocity(kn * ex, kn * ey, vx, vy);
      best = std::max(best, std::hypot(vx, vy));
    }
    return std::max(best, c0());  // the k -> 0 limit is c0
  }
  // Largest |v_g| over the whole Brillouin zone (grid search).
  double max_group_speed(int samples = 400) const {
    double best = c0();
    for (int a = -samples; a <= samples; ++a)
      for (int b = 0; b <= samples; ++b) {
        double vx, vy;
        group_velocity(M_PI * a / samples / h, M_PI * b / samples / h, vx, vy);
        best = std::max(best, std::hypot(vx, vy));
      }
    return best;
  }
};

// The scene's nominal pre-tension s (exact 1/l).
inline Lattice lattice(const ModelParams& p) {
  Lattice L;
  L.h = p.h;
  L.m = p.m;
  L.k_side = p.c * (1 - p.s);
  L.k_diag = p.diagonals ? p.c * (1 - p.s) : 0.0;
  return L;
}

// Rest-state s_eff = s |D| * (approximate 1/l)(|D|^2) of a spring of rest
// bond length |D| under the paper's stretch c (1 - L/l): an approximate 1/l
// that errs low makes s_eff < s, a hidden pre-tension (physics.md s.5).
template <class T>
double effective_s(const ModelParams& p, double bond_length) {
  const T l2 = static_cast<T>(bond_length * bond_length);
  const T il = inv_sqrt<T>(l2, p.inv_sqrt, p.newton_iterations);
  return p.s * static_cast<double>(static_cast<T>(bond_length) * il);
}

// The lattice the rest state of a paper-stretch model actually is, with the
// 1/l kind of p, evaluated in precision T.
template <class T>
Lattice lattice_paper_stretch(const ModelParams& p) {
  Lattice L;
  L.h = p.h;
  L.m = p.m;
  L.k_side = p.c * (1 - effective_s<T>(p, p.h));
  L.k_diag = p.diagonals ? p.c * (1 - effective_s<T>(p, p.h * std::sqrt(2.0))) : 0.0;
  return L;
}

// The uniform s that gives the same long-wave speed c0 (diagonals on).
inline double equivalent_s(const ModelParams& p, double c0) {
  const double springs = p.diagonals ? 3.0 : 1.0;
  return 1 - c0 * c0 * p.m / (springs * p.c * p.h * p.h);
}

}  // namespace wavetank::theory
