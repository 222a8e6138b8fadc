// The row sweep shared by the fast force kernel and the fused stepper.
// Edge-centric without scatter: row j computes each spring that starts in it
// once (E: (i,j)->(i+1,j); N, NE, NW: to row j+1) into row buffers; node
// (i,j) then sums, in the reference's spring-enumeration order,
//   f = - NE'[i-1] - N'[i] - NW'[i+1] - E[i-1] + E[i] + N[i] + NE[i] + NW[i]
// (primes: the up-springs of row j-1, kept from the previous row), so no
// spring is computed twice and the sum equals the reference's as values.
// Wrapped nodes (periodic column ends, periodic row 0) are summed by a scalar
// routine that sorts their eight springs into enumeration order.
// Absent springs are exact zeros in the buffers (adding 0 changes no value).
// A chunk of rows [j0, j1) needs the up-springs of row j0-1 and (when x is
// updated in place) a copy of the old row j1: prepare() makes both, so chunks
// can run on different threads after one barrier.
#pragma once
#include <algorithm>
#include <array>
#include <cstring>
#include <type_traits>
#include <utility>

#include "models/aligned.hpp"
#include "models/kernels/approx_simd.hpp"
#include "models/kernels/spring_formula.hpp"

namespace wavetank::kernels {

struct Geom {
  int nx = 0, ny = 0;
  bool px = false, py = false, diag = true;
  bool half_w = false, half_e = false, half_s = false, half_n = false;
  explicit Geom(const ModelParams& p)
      : nx(p.nx), ny(p.ny), px(p.periodic_x()), py(p.periodic_y()), diag(p.diagonals),
        half_w(p.edge(Side::west) == EdgeKind::half_cell), half_e(p.edge(Side::east) == EdgeKind::half_cell),
        half_s(p.edge(Side::south) == EdgeKind::half_cell), half_n(p.edge(Side::north) == EdgeKind::half_cell) {}
  Geom() = default;
};

// The sweep handles grids of at least 3 x 3 nodes (smaller ones go to the
// clear implementation).
inline bool sweep_supports(const ModelParams& p) { return p.nx >= 3 && p.ny >= 3; }

// Row buffers of one worker. Each buffer has one zero pad on either side.
template <class T, int NC>
struct Work {
  AlignedVector<T> mem;
  T *E[NC], *N[NC], *NE[NC], *NW[NC], *pN[NC], *pNE[NC], *pNW[NC], *halo[NC], *frow[NC];
  const T* up_halo[NC];
  int nx_ = -1;
  // (re)allocates zeroed buffers when the row length changes; pads stay zero
  void resize(int nx) {
    if (nx == nx_) return;
    nx_ = nx;
    const std::size_t stride = (static_cast<std::size_t>(nx) + 2 + 15) / 16 * 16;
    mem.assign(9 * NC * stride, T(0));
    T* p = mem.data() + 1;
    auto take = [&](T** a) {
      for (int c = 0; c < NC; ++c, p += stride) a[c] = p;
    };
    take(E); take(N); take(NE); take(NW); take(pN); take(pNE); take(pNW); take(halo); take(frow);
  }
  void swap_up() {
    for (int c = 0; c < NC; ++c) {
      std::swap(N[c], pN[c]);
      std::swap(NE[c], pNE[c]);
      std::swap(NW[c], pNW[c]);
    }
  }
};

// Node i's force in the reference's spring order (top of this file): the
// springs that end at i subtracted (from the row below, whose up-springs bNE,
// bN, bNW are indexed like the node's row: bNE[i-1], bN[i], bNW[i+1]; from
// the west: E[i-1]), then those that start at i added. The row sweep and the
// flat blocks (flat_block.hpp) both sum with it.
template <bool DIAG, class T>
[[gnu::always_inline]] inline T node_sum(const T* bNE, const T* bN, const T* bNW, const T* E, const T* N, const T* NE,
                                         const T* NW, int i) {
  T s = T(0);
  if constexpr (DIAG) s = s - bNE[i - 1];
  s = s - bN[i];
  if constexpr (DIAG) s = s - bNW[i + 1];
  s = s - E[i - 1];
  s = s + E[i];
  s = s + N[i];
  if constexpr (DIAG) {
    s = s + NE[i];
    s = s + NW[i];
  }
  return s;
}

// I: the 1/l (exact, fast1, fast2, or approximate: float full model only,
// approx_simd.hpp's two-pass form); S: the stretch form.
template <class T, int NC, InvSqrt I, Stretch S>
struct Sweep {
  Geom g;
  Bonds<T> b;

  // springs a = ra[i] -> b = rb[i + boff], i in [i0, i1), into out[c][i]
  static void run(const BondK<T>& K0, const T* const* ra, const T* const* rb, int boff, int i0, int i1,
                  T* const* out) {
    const BondK<T> K = K0;
    if constexpr (I == InvSqrt::approximate) {
      static_assert(NC == 3 && std::is_same_v<T, float>, "the approximate arithmetic is float, full model");
      approx_run<S>(K, ra, rb, boff, i0, i1, out);  // rsqrt/rcp + Newton
    } else if constexpr (NC == 3) {
      const T *__restrict ax = ra[0], *__restrict ay = ra[1], *__restrict az = ra[2];
      const T *__restrict bx = rb[0] + boff, *__restrict by = rb[1] + boff, *__restrict bz = rb[2] + boff;
      T *__restrict ox = out[0], *__restrict oy = out[1], *__restrict oz = out[2];
#pragma omp simd
      for (int i = i0; i < i1; ++i) {
        const T dx = bx[i] - ax[i], dy = by[i] - ay[i], dz = bz[i] - az[i];
        T rx, ry;
        const T cf = coef3<T, I, S>(K, dx, dy, dz, rx, ry);
        ox[i] = cf * rx;
        oy[i] = cf * ry;
        oz[i] = cf * dz;
      }
    } else {
      const T *__restrict az = ra[0], *__restrict bz = rb[0] + boff;
      T* __restrict oz = out[0];
#pragma omp simd
      for (int i = i0; i < i1; ++i) {
        const T dz = bz[i] - az[i];
        oz[i] = coef1<T, I, S>(K, dz) * dz;
      }
    }
  }
  // one spring ra[ia] -> rb[ib] into out[c][io]
  static void one(const BondK<T>& K, const T* const* ra, int ia, const T* const* rb, int ib, T* const* out, int io) {
    const T* a[NC];
    const T* bb[NC];
    T* o[NC];
    for (int c = 0; c < NC; ++c) a[c] = ra[c] + ia, bb[c] = rb[c] + ib, o[c] = out[c] + io;
    run(K, a, bb, 0, 0, 1, o);
  }
  static void zero(T* const* out, int i0, int i1) {
    for (int c = 0; c < NC; ++c) std::fill(out[c] + i0, out[c] + i1, T(0));
  }

  // up-springs of row rj (N, NE, NW to row up) into w.N/NE/NW
  void up_springs(Work<T, NC>& w, const T* const* rj, const T* const* up) const {
    const int nx = g.nx;
    if (!up) {
      zero(w.N, 0, nx);
      zero(w.NE, 0, nx);
      zero(w.NW, 0, nx);
      return;
    }
    run(b.N, rj, up, 0, 0, nx, w.N);
    if (g.half_w) one(b.Nh, rj, 0, up, 0, w.N, 0);
    if (g.half_e) one(b.Nh, rj, nx - 1, up, nx - 1, w.N, nx - 1);
    if (!g.diag) {  // read only by node_sorted then
      if (g.px || g.py) {
        zero(w.NE, 0, nx);
        zero(w.NW, 0, nx);
      }
      return;
    }
    run(b.NE, rj, up, 1, 0, nx - 1, w.NE);
    run(b.NW, rj, up, -1, 1, nx, w.NW);
    if (g.px) {
      one(b.NE, rj, nx - 1, up, 0, w.NE, nx - 1);
      one(b.NW, rj, 0, up, nx - 1, w.NW, 0);
    } else {  // absent springs
      zero(w.NE, nx - 1, nx);
      zero(w.NW, 0, 1);
    }
  }

  void row_springs(Work<T, NC>& w, int j, const T* const* rj, const T* const* up) const {
    const int nx = g.nx;
    const bool half = (j == 0 && g.half_s) || (j == g.ny - 1 && g.half_n);
    const BondK<T>& KE = half ? b.Eh : b.E;
    run(KE, rj, rj, 1, 0, nx - 1, w.E);
    if (g.px) one(KE, rj, nx - 1, rj, 0, w.E, nx - 1);
    else zero(w.E, nx - 1, nx);
    up_springs(w, rj, up);
  }

  // standard-order sum over [i0, i1) into f
  template <bool DIAG>
  static void accumulate(const Work<T, NC>& w, T* const* f, int i0, int i1) {
    for (int c = 0; c < NC; ++c) {
      const T *__restrict E = w.E[c], *__restrict N = w.N[c], *__restrict NE = w.NE[c], *__restrict NW = w.NW[c];
      const T *__restrict pN = w.pN[c], *__restrict pNE = w.pNE[c], *__restrict pNW = w.pNW[c];
      T* __restrict o = f[c];
#pragma omp simd
      for (int i = i0; i < i1; ++i) o[i] = node_sum<DIAG>(pNE, pN, pNW, E, N, NE, NW, i);
    }
  }

  // node (i, j) summed in the reference's order: springs sorted by
  // (start node index, slot E N NE NW)
  void node_sorted(const Work<T, NC>& w, int i, int j, T* const* f) const {
    const int nx = g.nx, ny = g.ny;
    const int iw = (i + nx - 1) % nx, ie = (i + 1) % nx, jm = (j + ny - 1) % ny;
    const long k = static_cast<long>(j) * nx + i;
    struct Term {
      long key;
      int which, idx;
      bool plus;
    };
    Term t[8] = {{k * 4 + 0, 0, i, true},
                 {k * 4 + 1, 1, i, true},
                 {k * 4 + 2, 2, i, true},
                 {k * 4 + 3, 3, i, true},
                 {(static_cast<long>(j) * nx + iw) * 4 + 0, 0, iw, false},
                 {(static_cast<long>(jm) * nx + i) * 4 + 1, 4, i, false},
                 {(static_cast<long>(jm) * nx + iw) * 4 + 2, 5, iw, false},
                 {(static_cast<long>(jm) * nx + ie) * 4 + 3, 6, ie, false}};
    std::sort(t, t + 8, [](const Term& a, const Term& bb) { return a.key < bb.key; });
    for (int c = 0; c < NC; ++c) {
      const T* src[7] = {w.E[c], w.N[c], w.NE[c], w.NW[c], w.pN[c], w.pNE[c], w.pNW[c]};
      T s = T(0);
      for (const Term& q : t) {
        const T v = src[q.which][q.idx];
        s = q.plus ? s + v : s - v;
      }
      f[c][i] = s;
    }
  }

  void accumulate_row(const Work<T, NC>& w, int j, T* const* f) const {
    const int nx = g.nx;
    if (j == 0 && g.py) {
      for (int i = 0; i < nx; ++i) node_sorted(w, i, j, f);
      return;
    }
    if (g.diag) accumulate<true>(w, f, 0, nx);
    else accumulate<false>(w, f, 0, nx);
    if (g.px) {
      node_sorted(w, 0, j, f);
      node_sorted(w, nx - 1, j, f);
    }
  }

  void rows(const T* const* x, int j, const T** r) const {
    for (int c = 0; c < NC; ++c) r[c] = x[c] + static_cast<std::size_t>(j) * g.nx;
  }

  // Before a chunk [j0, j1) runs: up-springs of row j0-1 into w.p*, and the
  // old row j1 (wrapped) copied (in_place) or pointed to.
  void prepare(Work<T, NC>& w, const T* const* x, int j0, int j1, bool in_place) const {
    const int ny = g.ny;
    if (j0 > 0 || g.py) {
      const T *rm[NC], *r0[NC];
      rows(x, (j0 + ny - 1) % ny, rm);
      rows(x, j0, r0);
      up_springs(w, rm, r0);
    } else {
      up_springs(w, nullptr, nullptr);
    }
    w.swap_up();
    if (j1 < ny || g.py) {
      const T* r[NC];
      rows(x, j1 % ny, r);
      for (int c = 0; c < NC; ++c) {
        if (in_place) {
          std::memcpy(w.halo[c], r[c], sizeof(T) * static_cast<std::size_t>(g.nx));
          w.up_halo[c] = w.halo[c];
        } else {
          w.up_halo[c] = r[c];
        }
      }
    }
  }

  // Rows [j0, j1): dest(j) gives the force row pointers, post(j, f) consumes
  // them (and may update x's row j in place).
  template <class Dest, class Post>
  void chunk(Work<T, NC>& w, const T* const* x, int j0, int j1, Dest&& dest, Post&& post) const {
    for (int j = j0; j < j1; ++j) {
      const T *rj[NC], *ru[NC];
      rows(x, j, rj);
      const T* const* up = nullptr;
      if (j + 1 < j1) {
        rows(x, j + 1, ru);
        up = ru;
      } else if (j + 1 < g.ny || g.py) {
        up = w.up_halo;
      }
      row_springs(w, j, rj, up);
      T* const* f = dest(j);
      accumulate_row(w, j, f);
      post(j, f);
      w.swap_up();
    }
  }
};

}  // namespace wavetank::kernels
