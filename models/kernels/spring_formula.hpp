// One spring of the paper's grid: its force, stretch, stiffness and energy,
// written once, for the clear model (models/spring_mass.cpp) and the exact
// SIMD kernels (sweep.hpp, flat_block.hpp, node_centric.cpp) alike.
// Spring a -> b, rest bond D (in the plane), displacement difference
// d = u_b - u_a, r = D + d, l = |r|, rest length L = s |D|. Force on a
// (Hooke, eq. 1):  f_a = c (l - L) r / l = coef r,  f_b = -f_a, with
//   stable:  l - L = (2 D.d + |d|^2) / (l + |D|) + (1 - s)|D|   (no cancellation, docs/theory.md s.5)
//   paper:   coef  = c (1 - L / l)                               (the paper's own rewrite)
// 1/l exact, or the paper's bit-trick seed + k Newton steps
// (models/inv_sqrt.hpp). Stiffness d f_a / d r = c [ (1 - L/l) I + (L/l) e e^T ],
// e = r / l; energy c (l - L)^2 / 2 (both in double, exact 1/l, stable form).
// The constants of a spring family (|D|, s|D|, (1 - s)|D|, c x factor) are
// derived once per family (BondK, Bonds), not per spring.
// A loop over these inline functions vectorises with the same bits per lane:
// -ffp-contract=off (project-wide) keeps the compiler from fusing anything
// into FMAs, and vector sqrt and division are correctly rounded. The
// kernels' height form (coef1) drops the exact zeros of d = (0, 0, dz) and is
// proved equal bit for bit by tests/kernels/kernels_test.cpp
// (SpringFormula.*), which also checks the vectorised loops against the
// formulas of commit db42304 (tests/kernels/frozen_formulas.hpp).
#pragma once
#include <cmath>

#include "models/grid.hpp"
#include "models/inv_sqrt.hpp"
#include "models/params.hpp"

namespace wavetank::kernels {

// The 1/l of a kernel instantiation: exact; the paper's fast 1/l with 1 or 2
// Newton steps (these three equal the clear model bit for bit); or the
// hardware estimates of approx_simd.hpp (float, full model), refined by one
// Newton step (approximate) or alone (estimate), within a bound, not bitwise.
enum class InvSqrt { exact, fast1, fast2, approximate, estimate };
// The stretch form (model.stretch).
enum class Stretch { stable, paper };

constexpr bool uses_hardware_estimates(InvSqrt i) { return i == InvSqrt::approximate || i == InvSqrt::estimate; }

// 1/sqrt(x) of the scalar formulas, chosen at compile time.
template <InvSqrt I, class T>
inline T inv_sqrt_of(T x) {
  static_assert(!uses_hardware_estimates(I), "the hardware estimates are approx_simd.hpp's");
  if constexpr (I == InvSqrt::exact) return exact_inv_sqrt(x);
  else return fast_inv_sqrt<I == InvSqrt::fast1 ? 1 : 2>(x);
}
template <InvSqrt I>
struct InvSqrtOf {
  template <class T>
  T operator()(T x) const {
    return inv_sqrt_of<I>(x);
  }
};

// Constants of one spring family, rounded to T exactly as the clear model
// always rounded them (so that its bits do not change).
template <class T>
struct BondK {
  T Dx, Dy;  // rest bond D
  T Dn;      // |D|, formed in double
  T D2;      // Dx^2 + Dy^2 in T (the height form's l^2 = D2 + dz^2)
  T c;       // c x factor (factor 1/2: edge-parallel spring on a half-cell edge)
  T L;       // s |D|, the rest length (paper stretch, stiffness)
  T slack;   // (1 - s) |D|, the stable stretch at rest
  // the constant of stretch form s: L (paper) or slack (stable)
  T k2(Stretch s) const { return s == Stretch::paper ? L : slack; }
};

template <class T>
inline BondK<T> make_bond(const ModelParams& p, double dx, double dy, double factor) {
  BondK<T> K;
  K.Dx = static_cast<T>(dx);
  K.Dy = static_cast<T>(dy);
  K.Dn = static_cast<T>(std::sqrt(dx * dx + dy * dy));
  K.D2 = K.Dx * K.Dx + K.Dy * K.Dy;
  K.c = static_cast<T>(p.c * factor);
  K.L = static_cast<T>(p.s) * K.Dn;
  K.slack = static_cast<T>(1.0 - p.s) * K.Dn;
  return K;
}

// The grid's six spring families (for_each_spring's springs: E and N with
// factor 1 or 1/2, NE, NW).
template <class T>
struct Bonds {
  BondK<T> E, Eh, N, Nh, NE, NW;  // h: half stiffness on a half-cell edge
  Bonds() = default;
  explicit Bonds(const ModelParams& p)
      : E(make_bond<T>(p, p.h, 0, 1)), Eh(make_bond<T>(p, p.h, 0, 0.5)), N(make_bond<T>(p, 0, p.h, 1)),
        Nh(make_bond<T>(p, 0, p.h, 0.5)), NE(make_bond<T>(p, p.h, p.h, 1)), NW(make_bond<T>(p, -p.h, p.h, 1)) {}
  // the family of one of for_each_spring's springs (test SpringFormula.EverySpringHasItsFamily)
  const BondK<T>& of(const Spring& sp) const {
    if (sp.dy == 0.0) return sp.factor == 1.0 ? E : Eh;
    if (sp.dx == 0.0) return sp.factor == 1.0 ? N : Nh;
    return sp.dx > 0.0 ? NE : NW;
  }
};

// r = D + d (rz = dz) and l^2 = r.r
template <class T>
inline T bond_l2(const BondK<T>& K, T dx, T dy, T dz, T& rx, T& ry) {
  rx = K.Dx + dx;
  ry = K.Dy + dy;
  return rx * rx + ry * ry + dz * dz;
}
// 2 D.d + |d|^2 (= l^2 - |D|^2 without cancellation)
template <class T>
inline T stretch_numerator(const BondK<T>& K, T dx, T dy, T dz) {
  return T(2) * (K.Dx * dx + K.Dy * dy) + (dx * dx + dy * dy + dz * dz);
}
// the stable stretch l - L from the numerator above and l
template <class T>
inline T stable_stretch(const BondK<T>& K, T num, T l) {
  return num / (l + K.Dn) + K.slack;
}
template <class T>
inline T paper_coef(const BondK<T>& K, T il) {
  return K.c * (T(1) - K.L * il);
}
template <class T>
inline T stable_coef(const BondK<T>& K, T num, T l2, T il) {
  return K.c * stable_stretch(K, num, l2 * il) * il;
}

// coef of the spring with displacement difference (dx, dy, dz); rx, ry out.
// il_of(l^2) = 1/l: InvSqrtOf<I> in the kernels, the model's run-time choice
// in the clear model.
template <Stretch S, class T, class IL>
inline T bond_coef(const BondK<T>& K, T dx, T dy, T dz, T& rx, T& ry, IL&& il_of) {
  const T l2 = bond_l2(K, dx, dy, dz, rx, ry);
  const T il = il_of(l2);
  if constexpr (S == Stretch::paper) return paper_coef(K, il);
  else return stable_coef(K, stretch_numerator(K, dx, dy, dz), l2, il);
}

// The kernels' forms: full model, and the height model's d = (0, 0, dz),
// whose exact zeros are dropped: l^2 = |D|^2 + dz^2 and 2 D.d + |d|^2 = dz^2
// as values (bond_coef with dx = dy = 0 gives the same bits; tested).
template <class T, InvSqrt I, Stretch S>
inline T coef3(const BondK<T>& K, T dx, T dy, T dz, T& rx, T& ry) {
  return bond_coef<S>(K, dx, dy, dz, rx, ry, InvSqrtOf<I>{});
}
template <class T, InvSqrt I, Stretch S>
inline T coef1(const BondK<T>& K, T dz) {
  const T l2 = K.D2 + dz * dz;
  const T il = inv_sqrt_of<I>(l2);
  if constexpr (S == Stretch::paper) return paper_coef(K, il);
  else return stable_coef(K, dz * dz, l2, il);
}

// Exact stiffness block M = d f_a / d r = c [ (l - L)/l I + (L / l^3) r r^T ]
// (stable stretch, exact l, double).
inline void bond_stiffness(const BondK<double>& K, double dx, double dy, double dz, double M[3][3]) {
  double r[3];
  const double l = std::sqrt(bond_l2(K, dx, dy, dz, r[0], r[1]));
  r[2] = dz;
  const double st = stable_stretch(K, stretch_numerator(K, dx, dy, dz), l);
  const double a = K.c * st / l, b = K.c * K.L / (l * l * l);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M[i][j] = (i == j ? a : 0.0) + b * r[i] * r[j];
}

// Potential c (l - L)^2 / 2 (stable stretch, exact l, double). 0.5 c factor
// is formed as 0.5 (c factor): the same bits as (0.5 c) factor, since halving
// is exact.
inline double bond_energy(const BondK<double>& K, double dx, double dy, double dz) {
  double rx, ry;
  const double l = std::sqrt(bond_l2(K, dx, dy, dz, rx, ry));
  const double st = stable_stretch(K, stretch_numerator(K, dx, dy, dz), l);
  return 0.5 * K.c * st * st;
}

}  // namespace wavetank::kernels
