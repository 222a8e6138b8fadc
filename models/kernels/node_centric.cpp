// Node-centric variant of the force pass (benchmark comparison only): each
// node evaluates its eight incident springs itself, from the springs' start
// nodes as the reference does, and sums them in the reference's order; no
// scatter and no row buffers, but every spring is computed twice. Interior
// nodes run SIMD over the row; the boundary ring runs a scalar loop.
#include <cstddef>

#include "models/kernels/dispatch.hpp"
#include "models/kernels/fast_forces.hpp"
#include "models/kernels/sweep.hpp"

namespace wavetank::kernels {

namespace {

template <class T, InvSqrt I, Stretch S, bool DIAG>
void nc_impl(const ModelParams& p, const T* x, T* f) {
  const Geom g(p);
  const Bonds<T> b(p);
  const int nx = p.nx, ny = p.ny;
  const std::size_t n = static_cast<std::size_t>(p.nodes());
  const T *__restrict ux = x, *__restrict uy = x + n, *__restrict uz = x + 2 * n;
  T *__restrict fx = f, *__restrict fy = f + n, *__restrict fz = f + 2 * n;
  // s += sign * g(spring a -> bb)
  auto add = [&](const BondK<T>& K, std::size_t a, std::size_t bb, bool plus, T& sx, T& sy, T& sz) {
    const T dx = ux[bb] - ux[a], dy = uy[bb] - uy[a], dz = uz[bb] - uz[a];
    T rx, ry;
    const T cf = coef3<T, I, S>(K, dx, dy, dz, rx, ry);
    if (plus) {
      sx = sx + cf * rx, sy = sy + cf * ry, sz = sz + cf * dz;
    } else {
      sx = sx - cf * rx, sy = sy - cf * ry, sz = sz - cf * dz;
    }
  };
  for (int j = 1; j + 1 < ny; ++j) {
    const std::size_t r = static_cast<std::size_t>(j) * nx, rs = r - nx, rn = r + nx;
#pragma omp simd
    for (int i = 1; i < nx - 1; ++i) {
      const std::size_t k = r + i;
      T sx = T(0), sy = T(0), sz = T(0);
      if constexpr (DIAG) add(b.NE, rs + i - 1, k, false, sx, sy, sz);
      add(b.N, rs + i, k, false, sx, sy, sz);
      if constexpr (DIAG) add(b.NW, rs + i + 1, k, false, sx, sy, sz);
      add(b.E, k - 1, k, false, sx, sy, sz);
      add(b.E, k, k + 1, true, sx, sy, sz);
      add(b.N, k, rn + i, true, sx, sy, sz);
      if constexpr (DIAG) {
        add(b.NE, k, rn + i + 1, true, sx, sy, sz);
        add(b.NW, k, rn + i - 1, true, sx, sy, sz);
      }
      fx[k] = sx, fy[k] = sy, fz[k] = sz;
    }
  }
  // boundary ring: the same order, absent springs skipped, half-cell factors
  auto ring = [&](int i, int j) {
    const std::size_t k = static_cast<std::size_t>(j) * nx + i;
    auto KE = [&](int jj) -> const BondK<T>& {
      return ((jj == 0 && g.half_s) || (jj == ny - 1 && g.half_n)) ? b.Eh : b.E;
    };
    const BondK<T>& KN = ((i == 0 && g.half_w) || (i == nx - 1 && g.half_e)) ? b.Nh : b.N;
    T sx = T(0), sy = T(0), sz = T(0);
    if (j > 0) {
      if (DIAG && i > 0) add(b.NE, k - nx - 1, k, false, sx, sy, sz);
      add(KN, k - nx, k, false, sx, sy, sz);
      if (DIAG && i + 1 < nx) add(b.NW, k - nx + 1, k, false, sx, sy, sz);
    }
    if (i > 0) add(KE(j), k - 1, k, false, sx, sy, sz);
    if (i + 1 < nx) add(KE(j), k, k + 1, true, sx, sy, sz);
    if (j + 1 < ny) {
      add(KN, k, k + nx, true, sx, sy, sz);
      if (DIAG && i + 1 < nx) add(b.NE, k, k + nx + 1, true, sx, sy, sz);
      if (DIAG && i > 0) add(b.NW, k, k + nx - 1, true, sx, sy, sz);
    }
    fx[k] = sx, fy[k] = sy, fz[k] = sz;
  };
  for (int i = 0; i < nx; ++i) ring(i, 0), ring(i, ny - 1);
  for (int j = 1; j + 1 < ny; ++j) ring(0, j), ring(nx - 1, j);
}

template <class T, InvSqrt I, Stretch S>
void nc_diag(const ModelParams& p, const T* x, T* f) {
  if (p.diagonals) nc_impl<T, I, S, true>(p, x, f);
  else nc_impl<T, I, S, false>(p, x, f);
}

}  // namespace

template <class T>
bool node_centric_spring_forces(const ModelParams& p, const T* x, T* f) {
  if (!fast_supported(p) || p.periodic_x() || p.periodic_y()) return false;
  with_formula<InvSqrt::exact, InvSqrt::fast1, InvSqrt::fast2>(
      formula_of(p), [&](auto fm) { nc_diag<T, decltype(fm)::inv, decltype(fm)::stretch>(p, x, f); });
  return true;
}

template bool node_centric_spring_forces<float>(const ModelParams&, const float*, float*);
template bool node_centric_spring_forces<double>(const ModelParams&, const double*, double*);

}  // namespace wavetank::kernels
