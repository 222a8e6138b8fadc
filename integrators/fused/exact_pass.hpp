// The fused stepper's pass for the exact arithmetic (and the approximate
// arithmetic on narrow grids): the row sweep of sweep.hpp with an update of
// each row right after its forces are summed, or, on grids without wrapped
// or half-cell edges, the flat blocks of flat_block.hpp. Values equal the
// clear path's (fused_euler.hpp). Internal to fused_euler.cpp.
#pragma once
#include <algorithm>
#include <vector>

#include "integrators/fused/step_parts.hpp"
#include "models/grid.hpp"
#include "models/kernels/flat_block.hpp"
#include "models/kernels/sweep.hpp"

namespace wavetank::kernels::fused {

// The step's update of one value from its acceleration a, in the clear
// SymplecticEuler's order: v += a dt, then x += v dt.
template <class T>
[[gnu::always_inline]] inline void kick_drift(T a, T dt, T& v, T& x) {
  const T vn = v + a * dt;
  v = vn;
  x = x + vn * dt;
}

template <class T, int NC, InvSqrt I, Stretch S>
struct FusedImpl final : FusedSymplecticEuler<T>::Impl {
  Sweep<T, NC, I, S> sw;
  std::size_t n;
  T gamma, inv_m;
  AlignedVector<T> mass, damp;      // per node, only with half-cell edges (then a = (f - g_k v) / m_k)
  HeldRows<NC> held;
  std::vector<Work<T, NC>> works;
  FlatSweep<T, NC, I, S> fl;
  bool flat;
  std::vector<FlatWork<T, NC>> fworks;
  static constexpr bool kFlush = I == InvSqrt::approximate;  // the approximate arithmetic flushes subnormals (FlushSubnormals)

  explicit FusedImpl(const SecondOrderModel<T>& m) : sw{Geom(m.params()), Bonds<T>(m.params())} {
    const ModelParams& p = m.params();
    n = static_cast<std::size_t>(p.nodes());
    fl = FlatSweep<T, NC, I, S>{sw.g, sw.b, n};
    flat = flat_supports(sw.g) && !has_half_cell(p);
    gamma = static_cast<T>(p.gamma);
    inv_m = static_cast<T>(1.0 / p.m);
    if (has_half_cell(p)) {
      mass.resize(n);
      damp.resize(n);
      for (std::size_t k = 0; k < n; ++k) {
        mass[k] = static_cast<T>(m.node_mass(static_cast<int>(k)));
        damp[k] = static_cast<T>(p.gamma * m.mass_factor(static_cast<int>(k)));  // as Model::accel
      }
    }
    held = HeldRows<NC>(m);
  }

  void update_row(T* const* x, T* const* v, int j, T* const* f, T dt) const {
    const std::size_t off = static_cast<std::size_t>(j) * sw.g.nx;
    const int nx = sw.g.nx;
    for (int c = 0; c < NC; ++c) {
      T *__restrict xr = x[c] + off, *__restrict vr = v[c] + off;
      const T* __restrict fr = f[c];
      const T g = gamma, im = inv_m;
      if (mass.empty()) {
#pragma omp simd
        for (int i = 0; i < nx; ++i) kick_drift((fr[i] - g * vr[i]) * im, dt, vr[i], xr[i]);
      } else {
        const T* __restrict mr = mass.data() + off;
        const T* __restrict gr = damp.data() + off;
#pragma omp simd
        for (int i = 0; i < nx; ++i) kick_drift((fr[i] - gr[i] * vr[i]) / mr[i], dt, vr[i], xr[i]);
      }
    }
    held.hold(x, v, j, j + 1);
  }

  // Flat-block path (flat_block.hpp): rows [j0, j1) of one chunk.
  void flat_chunk(FlatWork<T, NC>& w, T* const* xc, T* const* vc, int j0, int j1, int rows_per_block, T dt) const {
    const int nx = sw.g.nx;
    for (int b0 = j0; b0 < j1; b0 += rows_per_block) {
      const int b1 = std::min(j1, b0 + rows_per_block);
      const int len = (b1 - b0) * nx;
      if (b0 > j0) fl.roll(w, rows_per_block * nx);  // previous block was full
      fl.springs(w, xc, b0, b1, j1);
      const std::size_t off = static_cast<std::size_t>(b0) * nx;
      for (int c = 0; c < NC; ++c) {
        T *__restrict xr = xc[c] + off, *__restrict vr = vc[c] + off;
        const T g = gamma, im = inv_m;
        auto upd = [&](int t, T s) { kick_drift((s - g * vr[t]) * im, dt, vr[t], xr[t]); };
        if (sw.g.diag) fl.template sum<true>(w, c, nx, len, upd);
        else fl.template sum<false>(w, c, nx, len, upd);
      }
      held.hold(xc, vc, b0, b1);
    }
  }

  void step(T* x, T* v, T dt, int nsteps, int threads) override {
    T *xc[NC], *vc[NC];
    for (int c = 0; c < NC; ++c) xc[c] = x + c * n, vc[c] = v + c * n;
    const int ny = sw.g.ny;
    const int nt = std::max(1, std::min(threads, ny / 2));
    // blocks of about kFlatBlockNodes nodes keep the 4 x NC spring buffers in L1/L2.
    // Rows wider than half a block gain nothing from flat blocks and would pay
    // a copy of each row's up-springs (roll); the row sweep swaps pointers.
    const int rpb = std::max(1, kFlatBlockNodes / sw.g.nx);
    if (flat && !this->row_sweep && rpb >= 2) {
      if (static_cast<int>(fworks.size()) < nt) fworks.resize(nt);
      chunked_steps(
          ny, nt, nsteps,
          [&](int tid, int j0, int j1) {
            FlatWork<T, NC>& w = fworks[tid];
            w.resize(sw.g.nx, std::min(rpb, j1 - j0) * sw.g.nx);
            fl.prepare(w, xc, j0, j1);
          },
          [&](int tid, int j0, int j1) { flat_chunk(fworks[tid], xc, vc, j0, j1, std::min(rpb, j1 - j0), dt); },
          kFlush);
      return;
    }
    if (static_cast<int>(works.size()) < nt) works.resize(nt);
    chunked_steps(
        ny, nt, nsteps,
        [&](int tid, int j0, int j1) {
          Work<T, NC>& w = works[tid];
          w.resize(sw.g.nx);
          sw.prepare(w, xc, j0, j1, true);
        },
        [&](int tid, int j0, int j1) {
          Work<T, NC>& w = works[tid];
          sw.chunk(
              w, xc, j0, j1, [&](int) { return static_cast<T* const*>(w.frow); },
              [&](int j, T* const* f) { update_row(xc, vc, j, f, dt); });
        },
        kFlush);
  }
};

}  // namespace wavetank::kernels::fused
