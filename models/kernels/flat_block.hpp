// Block-flat variant of the row sweep (sweep.hpp) for the fused stepper on
// grids without wrapped or half-cell edges (the common case, and the
// paper's): a block of R whole rows is one contiguous range of nodes
// k in [k0, k1), so each spring family is ONE flat SIMD loop over the block
//   E[k]  = spring(k, k+1)      NE[k] = spring(k, k+nx+1)
//   N[k]  = spring(k, k+nx)     NW[k] = spring(k, k+nx-1)
// instead of seven short loops per row (the per-row overhead dominated at
// 50 x 50). Springs that do not exist (E, NE at i = nx-1; NW at i = 0; the
// top row's up-springs) are computed or skipped by the flat loop and then
// overwritten with exact zeros. Node k then sums, in the reference's order,
//   f = - NE[k-nx-1] - N[k-nx] - NW[k-nx+1] - E[k-1] + E[k] + N[k] + NE[k] + NW[k]
// with Sweep::accumulate's node_sum, so results equal the reference as values.
// The up-springs of the row below the block (k-nx...) sit in a front region
// copied from the previous block; a chunk's first front region and (with
// several threads) its last row's up-springs are computed before the step's
// barrier from the old state, so a chunk updates x in place without a halo.
#pragma once
#include <algorithm>
#include <cstring>

#include "models/kernels/sweep.hpp"

namespace wavetank::kernels {

// Nodes a block holds at most (whole rows): the 4 x NC spring buffers of a
// block stay in L1/L2. The fused stepper and the one-thread force pass use it.
inline constexpr int kFlatBlockNodes = 512;

inline bool flat_supports(const Geom& g) {
  return !g.px && !g.py && !g.half_w && !g.half_e && !g.half_s && !g.half_n;
}

// Buffers of one worker: 4 families x NC components, each [front | block].
template <class T, int NC>
struct FlatWork {
  AlignedVector<T> mem;
  T* fam[4][NC] = {};   // E, N, NE, NW; fam[f][c][t] is node k0 + t, t >= -front
  T* last[3][NC] = {};  // up-springs N, NE, NW of a chunk's last row (threads > 1)
  int nx_ = -1, len_ = -1;
  void resize(int nx, int len) {
    if (nx == nx_ && len == len_) return;
    nx_ = nx, len_ = len;
    const std::size_t front = (static_cast<std::size_t>(nx) + 1 + 15) / 16 * 16;
    const std::size_t stride = front + (static_cast<std::size_t>(len) + 16 + 15) / 16 * 16;
    const std::size_t lstride = (static_cast<std::size_t>(nx) + 15) / 16 * 16;
    mem.assign(4 * NC * stride + 3 * NC * lstride, T(0));
    T* p = mem.data();
    for (int f = 0; f < 4; ++f)
      for (int c = 0; c < NC; ++c, p += stride) fam[f][c] = p + front;
    for (int f = 0; f < 3; ++f)
      for (int c = 0; c < NC; ++c, p += lstride) last[f][c] = p;
  }
};

template <class T, int NC, InvSqrt I, Stretch S>
struct FlatSweep {
  using Rows = Sweep<T, NC, I, S>;
  Geom g;
  Bonds<T> b;
  std::size_t n;

  static void zero_at(T* const* o, int t) {
    for (int c = 0; c < NC; ++c) o[c][t] = T(0);
  }
  static void shift(const T* const* in, std::size_t k, const T** out) {
    for (int c = 0; c < NC; ++c) out[c] = in[c] + k;
  }
  static void shift(T* const* in, long t, T** out) {
    for (int c = 0; c < NC; ++c) out[c] = in[c] + t;
  }

  // Up-springs (N, NE, NW) of nodes [k0, k0 + len) (whole rows, all below
  // the top row) into o[0..2][c][0..len).
  void up_springs(const T* const* x, std::size_t k0, int len, T* const (*o)[NC]) const {
    const int nx = g.nx;
    const T* a[NC];
    shift(x, k0, a);
    Rows::run(b.N, a, a, nx, 0, len, o[0]);
    if (!g.diag) return;
    // NE of the last node and NW of the first would read past a row: computed
    // only inside [0, len - 1) / [1, len), then zeroed with the row ends
    Rows::run(b.NE, a, a, nx + 1, 0, len - 1, o[1]);
    Rows::run(b.NW, a, a, nx - 1, 1, len, o[2]);
    for (int t = 0; t < len; t += nx) {
      zero_at(o[1], t + nx - 1);
      zero_at(o[2], t);
    }
  }

  // Before the step's barrier: the chunk [j0, j1)'s front region (up-springs
  // of row j0-1) and, when another chunk follows, its last row's up-springs.
  void prepare(FlatWork<T, NC>& w, const T* const* x, int j0, int j1) const {
    const int nx = g.nx;
    T* front[3][NC];
    for (int f = 0; f < 3; ++f) shift(w.fam[f + 1], -static_cast<long>(nx), front[f]);
    if (j0 > 0) {
      up_springs(x, static_cast<std::size_t>(j0 - 1) * nx, nx, front);
    } else {
      for (int f = 0; f < 3; ++f)
        for (int c = 0; c < NC; ++c) std::fill(front[f][c], front[f][c] + nx, T(0));
    }
    if (j1 < g.ny) up_springs(x, static_cast<std::size_t>(j1 - 1) * nx, nx, w.last);
  }

  // Springs of block rows [j0, j1) of a chunk ending at row jend (exclusive).
  void springs(FlatWork<T, NC>& w, const T* const* x, int j0, int j1, int jend) const {
    const int nx = g.nx, ny = g.ny;
    const std::size_t k0 = static_cast<std::size_t>(j0) * nx;
    const int len = (j1 - j0) * nx;
    const T* a[NC];
    shift(x, k0, a);
    Rows::run(b.E, a, a, 1, 0, len - 1, w.fam[0]);
    for (int t = nx - 1; t < len; t += nx) zero_at(w.fam[0], t);
    // rows whose up-springs are computed here: all but the grid's top row and
    // (threads > 1) the chunk's last row, which prepare() computed
    const int jup = (j1 == jend) ? j1 - 1 : j1;
    const int ulen = (std::min(jup, ny - 1) - j0) * nx;
    if (ulen > 0) up_springs(x, k0, ulen, &w.fam[1]);
    if (j1 == jend && jend < ny) {
      for (int f = 0; f < 3; ++f)
        for (int c = 0; c < NC; ++c) std::memcpy(w.fam[f + 1][c] + ulen, w.last[f][c], sizeof(T) * nx);
    } else if (ulen < len) {
      for (int f = 1; f < 4; ++f)
        for (int c = 0; c < NC; ++c) std::fill(w.fam[f][c] + std::max(ulen, 0), w.fam[f][c] + len, T(0));
    }
  }

  // the reference-order sum of component c over t in [0, len) into s(t)
  template <bool DIAG, class Use>
  static void sum(const FlatWork<T, NC>& w, int c, int nx, int len, Use&& use) {
    const T *__restrict E = w.fam[0][c], *__restrict N = w.fam[1][c];
    const T *__restrict NE = w.fam[2][c], *__restrict NW = w.fam[3][c];
#pragma omp simd
    for (int t = 0; t < len; ++t) use(t, node_sum<DIAG>(NE - nx, N - nx, NW - nx, E, N, NE, NW, t));
  }

  // After a block's sums: its last row's up-springs become the next block's front.
  void roll(FlatWork<T, NC>& w, int len) const {
    const int nx = g.nx;
    for (int f = 1; f < 4; ++f)
      for (int c = 0; c < NC; ++c) std::memcpy(w.fam[f][c] - nx, w.fam[f][c] + len - nx, sizeof(T) * nx);
  }
};

}  // namespace wavetank::kernels
