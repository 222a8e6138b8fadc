// The fused stepper's approximate-arithmetic pass (float, full model, grids
// without wrapped or half-cell edges): ONE SIMD loop per block of rows that,
// for the W = kVW nodes t..t+W-1 of a vector,
//   1. forms the four springs that start there (E, N, NE, NW) with
//      approx_spring (rsqrt/rcp + one Newton step, or the estimates alone for
//      Arithmetic::estimate; FMAs; stiffness c left out),
//   2. keeps E in registers (E[t-1] is the previous vector shifted in by one
//      lane) and folds N, NE, NW into what the row above will need,
//        Q[q] = N[q] + NE[q-1] + NW[q+1]   (the pull node q + nx gets from below),
//      stored for q = t-1 .. t+W-2 (lane shifts of this and the previous
//      vector), so a row costs 3 ring stores a vector, not 9,
//   3. sums node t's eight springs,
//        s = (E[t] + N[t] + NE[t] + NW[t]) - (E[t-1] + Q[t-nx]),
//   4. updates in place: v <- v (1 - dt gamma/m) + (dt c/m) s,  x <- x + dt v.
// Each node's force needs only springs that start at or before it in the flat
// order, and each spring reads only nodes at or after its start, so x can be
// updated right after its vector: one read and one write of x and v a step,
// with the ring (Q of about two rows) in L1/L2. Compared with the exact pass
// (flat_block.hpp: four spring loops into 12 buffers, then a sum loop reading
// 24 of them a node) this moves 21 instead of 45 loads and 9 instead of 18
// stores a vector, and needs no sqrt or division.
// Row ends: E and NE at i = nx-1, NW at i = 0 do not exist; their coefficient
// is and-ed with a per-block lane mask (exact zeros). A chunk of rows runs
// blocks of R rows with the up-springs formed from x, then its last row with
// the up-springs from last (made before the step's barrier from the old state,
// when another chunk follows) or none (the grid's top row; skipped by the
// caller when all of it is fixed). Held components
// of constrained nodes come out of the update as exact zeros through AVX-512's
// zero-masking FMA (bit arrays of the free components); with AVX2 the caller
// re-imposes them after each block. Needs nx >= 2 W (Q is read one
// row after it is written; narrower grids use the two-pass approximate
// sweep). Not bitwise equal to the exact pass: tests/kernels/approx_test.cpp
// bounds the difference from the method.
#pragma once
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "integrators/fused/approx_work.hpp"
#include "models/kernels/approx_simd.hpp"
#include "models/kernels/spring_formula.hpp"

namespace wavetank::kernels {

#if defined(__AVX512F__) || defined(__AVX2__)
inline constexpr bool kApproxStepAvailable = true;

// A: InvSqrt::approximate (the hardware estimates + one Newton step) or
// InvSqrt::estimate (the estimates alone, Arithmetic::estimate); S: the stretch form.
template <Stretch S, InvSqrt A = InvSqrt::approximate>
struct ApproxStep {
  static_assert(uses_hardware_estimates(A), "the single pass is the hardware-estimate arithmetic");
  int nx = 0;
  bool diag = true;
  ApproxFam E{}, N{}, NE{}, NW{};

  ApproxStep() = default;
  ApproxStep(int nx_, bool diag_, const BondK<float>& e, const BondK<float>& n, const BondK<float>& ne,
             const BondK<float>& nw)
      : nx(nx_), diag(diag_), E(approx_fam(e, S)), N(approx_fam(n, S)), NE(approx_fam(ne, S)), NW(approx_fam(nw, S)) {}

  // up-springs of the W nodes at t (rows of a, neighbours one row up)
  template <bool DIAG, bool MASKED>
  [[gnu::always_inline]] inline void up3(const float* const* a, int t, VM m, VM mne, const float* mE, const float* mW, VF (&g)[3][3]) const {
    auto ld = [&](const float* p, VM mm) { return MASKED ? vload_m(p, mm) : vload(p); };
    const VF x0 = ld(a[0] + t, m), y0 = ld(a[1] + t, m), z0 = ld(a[2] + t, m);
    {
      const VF dx = vsub(ld(a[0] + t + nx, m), x0), dy = vsub(ld(a[1] + t + nx, m), y0);
      const VF dz = vsub(ld(a[2] + t + nx, m), z0);
      approx_spring<false, true, S, A>(N, dx, dy, dz, g[0][0], g[0][1], g[0][2]);
    }
    if constexpr (DIAG) {
      {
        const int o = nx + 1;
        const VF dx = vsub(ld(a[0] + t + o, mne), x0), dy = vsub(ld(a[1] + t + o, mne), y0);
        const VF dz = vsub(ld(a[2] + t + o, mne), z0);
        approx_spring<true, true, S, A, true>(NE, dx, dy, dz, g[1][0], g[1][1], g[1][2], vload(mE + t));
      }
      {
        const int o = nx - 1;
        const VF dx = vsub(ld(a[0] + t + o, m), x0), dy = vsub(ld(a[1] + t + o, m), y0);
        const VF dz = vsub(ld(a[2] + t + o, m), z0);
        approx_spring<true, true, S, A, true>(NW, dx, dy, dz, g[2][0], g[2][1], g[2][2], vload(mW + t));
      }
    } else {
      for (int c = 0; c < 3; ++c) g[1][c] = g[2][c] = vzero();
    }
  }

  // Q[t-1 .. t+W-2] from the up-springs g of the starts t..t+W-1 and of the
  // vector before (pN, pNE), in the lanes m; then g becomes the vector before.
  template <bool DIAG, bool MASKED>
  [[gnu::always_inline]] static inline void q_store(float* const* wr, int t, VM m, const VF (&g)[3][3],
                                                    VF (&pN)[3], VF (&pNE)[3]) {
    for (int c = 0; c < 3; ++c) {
      VF q = vshift_in(pN[c], g[0][c]);  // (N + NE) + NW, as vec() forms it
      if constexpr (DIAG) q = vadd(vadd(q, vshift2_in(pNE[c], g[1][c])), g[2][c]);
      if constexpr (MASKED) vstore_m(wr[c] + t - 1, m, q);
      else vstore(wr[c] + t - 1, q);
      pN[c] = g[0][c];
      pNE[c] = g[1][c];
    }
  }
  // lanes of the vector at t that hold Q of the len nodes: q = t-1+j in [0, len)
  static VM q_lanes(int t, int len) { return vmask_range(t == 0 ? 1 : 0, std::min(kVW, len - t + 1)); }
  // after the last vector at t: Q[len-1] = N[len-1] + NE[len-2] when that
  // vector was full (NW[len] starts a row: zero)
  template <bool DIAG>
  static void q_flush(float* const* wr, int t, int len, VF (&pN)[3], VF (&pNE)[3]) {
    if (len - t != kVW) return;
    const VF z[3][3] = {{vzero(), vzero(), vzero()}, {vzero(), vzero(), vzero()}, {vzero(), vzero(), vzero()}};
    q_store<DIAG, true>(wr, t + kVW, vmask_first(1), z, pN, pNE);
  }

  // Q of one row (nodes a[c][0..nx)) into o[c][-1 + 1 .. nx) (the chunk's
  // front, before the step's barrier)
  template <bool DIAG>
  void q_row(const float* const* a, const ApproxWork& w, float* const* o) const {
    VF pN[3] = {vzero(), vzero(), vzero()}, pNE[3] = {vzero(), vzero(), vzero()};
    int t = 0;
    for (; t < nx; t += kVW) {
      VF g[3][3];
      up3<DIAG, true>(a, t, vmask_first(nx - t), vmask_first(nx - 1 - t), w.mE, w.mW, g);
      q_store<DIAG, true>(o, t, q_lanes(t, nx), g, pN, pNE);
    }
    q_flush<DIAG>(o, t - kVW, nx, pN, pNE);
  }
  // Up-springs of one row (nodes a[c][0..nx)) into o[f][c][0..nx) (a chunk's
  // last row, before the step's barrier)
  template <bool DIAG>
  void up_row(const float* const* a, const ApproxWork& w, float* const (*o)[3]) const {
    for (int t = 0; t < nx; t += kVW) {
      const VM m = vmask_first(nx - t), mne = vmask_first(nx - 1 - t);
      VF g[3][3];
      up3<DIAG, true>(a, t, m, mne, w.mE, w.mW, g);
      for (int f = 0; f < 3; ++f)
        for (int c = 0; c < 3; ++c) vstore_m(o[f][c] + t, m, g[f][c]);
    }
  }

  // One block of len nodes (whole rows) at x[c], v[c] (already offset to the
  // block). UP: 0 up-springs from x (folded into Q), 1 from w.last, 2 none.
  // a0 = 1 - dt gamma / m, a1 = dt c / m.
  // the previous vector's E, N, NE (named members and compile-time component
  // indices so that they stay in registers across the loop)
  struct Carry {
    VF E0, E1, E2, N0, N1, N2, NE0, NE1, NE2;
    template <int c>
    VF& E() {
      if constexpr (c == 0) return E0;
      else if constexpr (c == 1) return E1;
      else return E2;
    }
    template <int c>
    VF& N() {
      if constexpr (c == 0) return N0;
      else if constexpr (c == 1) return N1;
      else return N2;
    }
    template <int c>
    VF& NE() {
      if constexpr (c == 0) return NE0;
      else if constexpr (c == 1) return NE1;
      else return NE2;
    }
  };
  template <class F>
  [[gnu::always_inline]] static inline void for3(F&& f) {
    f(std::integral_constant<int, 0>{});
    f(std::integral_constant<int, 1>{});
    f(std::integral_constant<int, 2>{});
  }
  // the pointers of one block, copied to the stack so that the compiler keeps
  // them in registers (stores through __m512 may alias anything in memory)
  struct Ptrs {
    float *x[3], *v[3], *wr[3];
    const float *dn[3], *last[3][3], *mE, *mW;
    const unsigned char *free_xy, *free_z;  // bit k: node k0 + k's components are free (kHoldInPass)
    std::size_t k0;
  };
  template <int UP, bool DIAG, bool MASKED>
  [[gnu::always_inline]] inline void vec(Ptrs& w, int t, int len, Carry& cr, VF a0, VF a1, VF dt) const {
    float* const* x = w.x;
    float* const* v = w.v;
    const VM m = vmask_first(len - t), m1 = vmask_first(len - 1 - t);
    auto ld = [&](const float* p, VM mm) { return MASKED ? vload_m(p, mm) : vload(p); };
    const VF x0 = ld(x[0] + t, m), y0 = ld(x[1] + t, m), z0 = ld(x[2] + t, m);
    // each spring is folded into the node sums (and Q) as soon as it is
    // formed, so that few vectors are live at once (no spills)
    VF acc[3], q[3];
    {
      const VF dx = vsub(ld(x[0] + t + 1, m1), x0), dy = vsub(ld(x[1] + t + 1, m1), y0);
      const VF dz = vsub(ld(x[2] + t + 1, m1), z0);
      VF gE[3];
      approx_spring<true, false, S, A, true>(E, dx, dy, dz, gE[0], gE[1], gE[2], vload(w.mE + t));
      for3([&](auto ci) {
        constexpr int c = ci;
        acc[c] = vsub(gE[c], vadd(vshift_in(cr.template E<c>(), gE[c]), vload(w.dn[c] + t)));
        cr.template E<c>() = gE[c];
      });
    }
    if constexpr (UP == 0) {
      VF g[3];
      {
        const VF dx = vsub(ld(x[0] + t + nx, m), x0), dy = vsub(ld(x[1] + t + nx, m), y0);
        const VF dz = vsub(ld(x[2] + t + nx, m), z0);
        approx_spring<false, true, S, A>(N, dx, dy, dz, g[0], g[1], g[2]);
        for3([&](auto ci) {
          constexpr int c = ci;
          acc[c] = vadd(acc[c], g[c]);
          q[c] = vshift_in(cr.template N<c>(), g[c]);
          cr.template N<c>() = g[c];
        });
      }
      if constexpr (DIAG) {
        {
          const int o = nx + 1;
          const VF dx = vsub(ld(x[0] + t + o, m1), x0), dy = vsub(ld(x[1] + t + o, m1), y0);
          const VF dz = vsub(ld(x[2] + t + o, m1), z0);
          approx_spring<true, true, S, A, true>(NE, dx, dy, dz, g[0], g[1], g[2], vload(w.mE + t));
          for3([&](auto ci) {
            constexpr int c = ci;
            acc[c] = vadd(acc[c], g[c]);
            q[c] = vadd(q[c], vshift2_in(cr.template NE<c>(), g[c]));
            cr.template NE<c>() = g[c];
          });
        }
        {
          const int o = nx - 1;
          const VF dx = vsub(ld(x[0] + t + o, m), x0), dy = vsub(ld(x[1] + t + o, m), y0);
          const VF dz = vsub(ld(x[2] + t + o, m), z0);
          approx_spring<true, true, S, A, true>(NW, dx, dy, dz, g[0], g[1], g[2], vload(w.mW + t));
          for (int c = 0; c < 3; ++c) {
            acc[c] = vadd(acc[c], g[c]);
            q[c] = vadd(q[c], g[c]);
          }
        }
      }
      const VM mq = (MASKED || t == 0) ? q_lanes(t, len) : m;
      for (int c = 0; c < 3; ++c) {
        if (MASKED || t == 0) vstore_m(w.wr[c] + t - 1, mq, q[c]);
        else vstore(w.wr[c] + t - 1, q[c]);
      }
    } else if constexpr (UP == 1) {
      for (int f = 0; f < (DIAG ? 3 : 1); ++f)
        for (int c = 0; c < 3; ++c) acc[c] = vadd(acc[c], ld(w.last[f][c] + t, m));
    }
    const VF xs[3] = {x0, y0, z0};
    VM keep[3];
    if constexpr (kHoldInPass) {
      keep[0] = keep[1] = bits16(w.free_xy, w.k0 + t);
      keep[2] = bits16(w.free_z, w.k0 + t);
    }
    for (int c = 0; c < 3; ++c) {
      const VF s = acc[c];
      VF vn, xn;
      if constexpr (kHoldInPass) {  // held components come out as exact zeros
        vn = vfma_keep(keep[c], s, a1, vmul(ld(v[c] + t, m), a0));
        xn = vfma_keep(keep[c], vn, dt, xs[c]);
      } else {
        vn = vfma(s, a1, vmul(ld(v[c] + t, m), a0));
        xn = vfma(vn, dt, xs[c]);
      }
      if constexpr (MASKED) {
        vstore_m(v[c] + t, m, vn);
        vstore_m(x[c] + t, m, xn);
      } else {
        vstore(v[c] + t, vn);
        vstore(x[c] + t, xn);
      }
    }
  }

  template <int UP, bool DIAG>
  void block_t(const ApproxWork& aw, const unsigned char* const* held, std::size_t k0, float* const* x, float* const* v,
               int len, VF a0, VF a1, VF dt) const {
    const ApproxStep me = *this;  // the constants, likewise
    Ptrs w;
    for (int c = 0; c < 3; ++c) {
      w.x[c] = x[c], w.v[c] = v[c], w.wr[c] = aw.wr[c], w.dn[c] = aw.dn[c];
      for (int f = 0; f < 3; ++f) w.last[f][c] = aw.last[f][c];
    }
    w.mE = aw.mE, w.mW = aw.mW;
    w.free_xy = held[0], w.free_z = held[1], w.k0 = k0;
    Carry cr;  // E[-1] and the N, NE before the block: row ends / the row below (zero)
    cr.E0 = cr.E1 = cr.E2 = cr.N0 = cr.N1 = cr.N2 = cr.NE0 = cr.NE1 = cr.NE2 = vzero();
    int t = 0;
    for (; t + kVW <= len - 1; t += kVW) me.vec<UP, DIAG, false>(w, t, len, cr, a0, a1, dt);
    for (; t < len; t += kVW) me.vec<UP, DIAG, true>(w, t, len, cr, a0, a1, dt);
    if constexpr (UP == 0) {
      VF pN[3] = {cr.N0, cr.N1, cr.N2}, pNE[3] = {cr.NE0, cr.NE1, cr.NE2};
      q_flush<DIAG>(w.wr, t - kVW, len, pN, pNE);
    }
  }

  template <int UP>
  // held: bit arrays of the free xy / z components over the grid (used when
  // kHoldInPass), k0: the block's first node
  void block(const ApproxWork& w, const unsigned char* const* held, std::size_t k0, float* const* x, float* const* v,
             int len, float a0, float a1, float dt) const {
    if (diag) block_t<UP, true>(w, held, k0, x, v, len, vset(a0), vset(a1), vset(dt));
    else block_t<UP, false>(w, held, k0, x, v, len, vset(a0), vset(a1), vset(dt));
  }

  // before the step's barrier: the front (Q of the row below the chunk, or
  // zeros) and, when another chunk follows, the last row's up-springs
  void prepare(ApproxWork& w, const float* const* x, int j0, int j1, int ny) const {
    float* front[3];
    for (int c = 0; c < 3; ++c) front[c] = w.ring[c] - nx;
    if (j0 > 0) {
      const float* a[3];
      for (int c = 0; c < 3; ++c) a[c] = x[c] + static_cast<std::size_t>(j0 - 1) * nx;
      if (diag) q_row<true>(a, w, front);
      else q_row<false>(a, w, front);
    } else {
      for (int c = 0; c < 3; ++c) std::fill(front[c], front[c] + nx, 0.0f);
    }
    if (j1 < ny) {
      const float* a[3];
      for (int c = 0; c < 3; ++c) a[c] = x[c] + static_cast<std::size_t>(j1 - 1) * nx;
      if (diag) up_row<true>(a, w, w.last);
      else up_row<false>(a, w, w.last);
    }
  }

  // after a block of len nodes formed from x: Q of its last row becomes the front
  void roll(ApproxWork& w, int len) const {
    for (int c = 0; c < 3; ++c) std::memcpy(w.ring[c] - nx, w.ring[c] + len - nx, sizeof(float) * nx);
  }
};
#else
inline constexpr bool kApproxStepAvailable = false;
#endif

}  // namespace wavetank::kernels
