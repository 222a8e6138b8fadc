// A frozen copy of one spring's formulas as the clear model computed them at
// commit db42304 (models/spring_mass.cpp's bond_force / bond_stiffness /
// bond_energy and models/inv_sqrt.hpp's fast_inv_sqrt; ClearModel below
// assembles them as the model's passes did), kept here on purpose
// as the oracle of the bitwise tests: the clear model and the kernels now
// share one header (models/kernels/spring_formula.hpp), so comparing them with
// each other cannot notice a change made to that one place; comparing either
// with this copy can. Do not "deduplicate" it into the code it checks, and do
// not edit it: a change of the model's values must show up as a failing test.
#pragma once
#include <Eigen/SparseCore>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "models/grid.hpp"
#include "models/params.hpp"

namespace wavetank::test::db42304 {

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

template <class T>
struct Bond {
  T rx, ry, rz;  // r = D + d
  T coef;        // c * factor * (l - L) / l
};

template <class T>
inline Bond<T> bond_force(const ModelParams& p, const Spring& sp, T dx, T dy, T dz) {
  const T Dx = static_cast<T>(sp.dx), Dy = static_cast<T>(sp.dy);
  const T Dn = static_cast<T>(std::sqrt(sp.dx * sp.dx + sp.dy * sp.dy));
  const T c = static_cast<T>(p.c * sp.factor);
  Bond<T> b{Dx + dx, Dy + dy, dz, T(0)};
  const T l2 = b.rx * b.rx + b.ry * b.ry + b.rz * b.rz;
  const T il = db42304::inv_sqrt(l2, p.inv_sqrt, p.newton_iterations);
  if (p.paper_stretch) {
    b.coef = c * (T(1) - static_cast<T>(p.s) * Dn * il);
  } else {
    const T l = l2 * il;
    const T stretch = (T(2) * (Dx * dx + Dy * dy) + (dx * dx + dy * dy + dz * dz)) / (l + Dn) +
                      static_cast<T>(1.0 - p.s) * Dn;
    b.coef = c * stretch * il;
  }
  return b;
}

inline void bond_stiffness(const ModelParams& p, const Spring& sp, double dx, double dy, double dz, double K[3][3]) {
  const double r[3] = {sp.dx + dx, sp.dy + dy, dz};
  const double l = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double Dn = std::sqrt(sp.dx * sp.dx + sp.dy * sp.dy);
  const double L = p.s * Dn;
  const double c = p.c * sp.factor;
  const double stretch = (2 * (sp.dx * dx + sp.dy * dy) + (dx * dx + dy * dy + dz * dz)) / (l + Dn) + (1 - p.s) * Dn;
  const double a = c * stretch / l, b = c * L / (l * l * l);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) K[i][j] = (i == j ? a : 0.0) + b * r[i] * r[j];
}

inline double bond_energy(const ModelParams& p, const Spring& sp, double dx, double dy, double dz) {
  const double r[3] = {sp.dx + dx, sp.dy + dy, dz};
  const double l = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double Dn = std::sqrt(sp.dx * sp.dx + sp.dy * sp.dy);
  const double stretch = (2 * (sp.dx * dx + sp.dy * dy) + (dx * dx + dy * dy + dz * dz)) / (l + Dn) + (1 - p.s) * Dn;
  return 0.5 * p.c * sp.factor * stretch * stretch;
}

// The clear model's passes as it assembled them from the functions above
// (for_each_spring's order, each spring added to both ends): forces,
// Jacobian-vector product, sparse Jacobian and potential, nc = 3 (full model) or 1 (height
// model: z only, d = (0, 0, dz)).
template <class T>
struct ClearModel {
  const ModelParams& p;
  std::size_t n;
  int nc;
  void d(const T* x, const Spring& sp, double out[3]) const {
    for (int c = 0; c < 3; ++c) out[c] = 0.0;
    for (int c = 0; c < nc; ++c) out[3 - nc + c] = double(x[c * n + sp.b]) - double(x[c * n + sp.a]);
  }
  void forces(const T* x, T* f) const {
    for (std::size_t q = 0; q < nc * n; ++q) f[q] = T(0);
    for_each_spring(p, [&](const Spring& sp) {
      const T* u = x;
      const auto b = nc == 3 ? bond_force<T>(p, sp, u[sp.b] - u[sp.a], u[n + sp.b] - u[n + sp.a],
                                             u[2 * n + sp.b] - u[2 * n + sp.a])
                             : bond_force<T>(p, sp, T(0), T(0), u[sp.b] - u[sp.a]);
      const T g[3] = {b.coef * b.rx, b.coef * b.ry, b.coef * b.rz};
      for (int c = 0; c < nc; ++c) {
        f[c * n + sp.a] += g[3 - nc + c];
        f[c * n + sp.b] -= g[3 - nc + c];
      }
    });
  }
  void jac_vec(const T* x, const T* w, T* out) const {
    for (std::size_t q = 0; q < nc * n; ++q) out[q] = T(0);
    for_each_spring(p, [&](const Spring& sp) {
      double r[3], K[3][3], wr[3];
      d(x, sp, r);
      d(w, sp, wr);
      bond_stiffness(p, sp, r[0], r[1], r[2], K);
      for (int c = 3 - nc; c < 3; ++c) {
        const double g = nc == 3 ? K[c][0] * wr[0] + K[c][1] * wr[1] + K[c][2] * wr[2] : K[2][2] * wr[2];
        out[(c - 3 + nc) * n + sp.a] += static_cast<T>(g);
        out[(c - 3 + nc) * n + sp.b] -= static_cast<T>(g);
      }
    });
  }
  // K of each spring as triplets of its (a, b) blocks: df_a/dx_b = K, df_a/dx_a = -K, f_b = -f_a
  void jacobian(const T* x, std::vector<Eigen::Triplet<double>>& trip) const {
    for_each_spring(p, [&](const Spring& sp) {
      double r[3], K[3][3];
      d(x, sp, r);
      bond_stiffness(p, sp, r[0], r[1], r[2], K);
      for (int rr = 3 - nc; rr < 3; ++rr)
        for (int cc = 3 - nc; cc < 3; ++cc) {
          const int ra = static_cast<int>((rr - 3 + nc) * n + sp.a), rb = static_cast<int>((rr - 3 + nc) * n + sp.b);
          const int ca = static_cast<int>((cc - 3 + nc) * n + sp.a), cb = static_cast<int>((cc - 3 + nc) * n + sp.b);
          trip.emplace_back(ra, cb, K[rr][cc]);
          trip.emplace_back(ra, ca, -K[rr][cc]);
          trip.emplace_back(rb, ca, K[rr][cc]);
          trip.emplace_back(rb, cb, -K[rr][cc]);
        }
    });
  }
  double energy(const T* x) const {
    double e = 0;
    for_each_spring(p, [&](const Spring& sp) {
      double r[3];
      d(x, sp, r);
      e += bond_energy(p, sp, r[0], r[1], r[2]);
    });
    return e;
  }
};

}  // namespace wavetank::test::db42304
