// One spring's force in a form the compiler vectorizes, with exactly the
// arithmetic of the clear reference (models/spring_mass.cpp), operation for
// operation, so that fast and clear results are equal as values:
//   r = D + d,  l^2 = r.r,  il = 1/l (exact, or the paper's bit-trick seed +
//   k Newton steps y <- y (1.5 - 0.5 x y^2): models/inv_sqrt.hpp, the one
//   place of its constants and step),
//   stable:  coef = c [ (2 D.d + |d|^2) / (l + |D|) + (1 - s)|D| ] / l
//   paper:   coef = c (1 - s |D| / l)
//   g = coef r  (force on the spring's start node a; -g on its end b).
// -ffp-contract=off (project-wide) keeps the compiler from fusing any of
// these into FMAs; vector sqrt and division are correctly rounded, so a SIMD
// lane computes the same bits as the scalar reference.
#pragma once
#include <cmath>

#include "models/inv_sqrt.hpp"
#include "models/params.hpp"

namespace wavetank::kernels {

// INV = 0: exact 1/sqrt; INV = k >= 1: the fast 1/l of inv_sqrt.hpp with k
// Newton steps (the same seed and step as the clear model's);
// INV = -1 (approximate arithmetic, approx_simd.hpp) falls back to exact here.
template <int INV, class T>
inline T isqrt(T x) {
  if constexpr (INV <= 0) return exact_inv_sqrt(x);
  else return fast_inv_sqrt<INV>(x);
}

// Constants of one spring family, rounded to T exactly as the reference does.
template <class T>
struct BondK {
  T Dx, Dy, Dn, D2, c, k2;  // k2 = s|D| (paper form) or (1-s)|D| (stable form)
};

template <class T>
inline BondK<T> make_bond(const ModelParams& p, double dx, double dy, double factor) {
  BondK<T> K;
  K.Dx = static_cast<T>(dx);
  K.Dy = static_cast<T>(dy);
  K.Dn = static_cast<T>(std::sqrt(dx * dx + dy * dy));
  K.D2 = K.Dx * K.Dx + K.Dy * K.Dy;
  K.c = static_cast<T>(p.c * factor);
  K.k2 = p.paper_stretch ? static_cast<T>(p.s) * K.Dn : static_cast<T>(1.0 - p.s) * K.Dn;
  return K;
}

// Full model: coef for displacement difference d = u_b - u_a; rx, ry out.
template <class T, int INV, bool PAPER>
inline T coef3(const BondK<T>& K, T dx, T dy, T dz, T& rx, T& ry) {
  rx = K.Dx + dx;
  ry = K.Dy + dy;
  const T l2 = rx * rx + ry * ry + dz * dz;
  const T il = isqrt<INV>(l2);
  if constexpr (PAPER) {
    return K.c * (T(1) - K.k2 * il);
  } else {
    const T l = l2 * il;
    const T st = (T(2) * (K.Dx * dx + K.Dy * dy) + (dx * dx + dy * dy + dz * dz)) / (l + K.Dn) + K.k2;
    return K.c * st * il;
  }
}

// Height model (d = (0, 0, dz)): the reference's terms with dx = dy = 0 are
// exact zeros, so l^2 = |D|^2 + dz^2 and 2 D.d + |d|^2 = dz^2 as values.
template <class T, int INV, bool PAPER>
inline T coef1(const BondK<T>& K, T dz) {
  const T l2 = K.D2 + dz * dz;
  const T il = isqrt<INV>(l2);
  if constexpr (PAPER) {
    return K.c * (T(1) - K.k2 * il);
  } else {
    const T l = l2 * il;
    const T st = (dz * dz) / (l + K.Dn) + K.k2;
    return K.c * st * il;
  }
}

}  // namespace wavetank::kernels
