// The fused stepper's single-pass approximate arithmetic (float, full
// model, flat grids at least 2 SIMD widths wide): ApproxStep of
// approx_step.hpp over blocks of rows, chunked over threads, held components
// kept by the update's masks (AVX-512) or re-imposed after each block (AVX2).
// Within a bound of the exact pass, not bitwise (tests/kernels/approx_test.cpp).
// Internal to fused_euler.cpp.
#pragma once
#include <algorithm>
#include <vector>

#include "integrators/fused/approx_step.hpp"
#include "integrators/fused/step_parts.hpp"
#include "models/grid.hpp"
#include "models/kernels/flat_block.hpp"

namespace wavetank::kernels::fused {

#if defined(__AVX512F__) || defined(__AVX2__)
// the grids the single pass runs (others take the two-pass sweep, exact_pass.hpp)
inline bool approx_pass_applies(const ModelParams& p) {
  return flat_supports(Geom(p)) && !has_half_cell(p) && p.nx >= 2 * kVW;
}

// Approximate arithmetic, float, full model, flat grids at least 2 W wide:
// the single-pass loop of approx_step.hpp, blocks of about kBlockNodes nodes.
template <Stretch S, InvSqrt A>
struct ApproxFlatImpl final : FusedSymplecticEuler<float>::Impl {
  ApproxStep<S, A> st;
  int nx, ny;
  float gamma, inv_m, c;
  HeldRows<3> held;  // re-imposed after each block unless kHoldInPass
  std::vector<ApproxWork> works;
  std::vector<unsigned char> free_xy, free_z;  // bit arrays (kHoldInPass)
  bool top_row_fixed = true;                    // every node of row ny-1 fixed
  static constexpr int kBlockNodes = 4096;  // whole rows; larger blocks measured faster (fewer tails and rolls)

  explicit ApproxFlatImpl(const SecondOrderModel<float>& m) {
    const ModelParams& p = m.params();
    const Bonds<float> b(p);
    nx = p.nx, ny = p.ny;
    st = ApproxStep<S, A>(nx, p.diagonals, b.E, b.N, b.NE, b.NW);
    gamma = static_cast<float>(p.gamma);
    inv_m = static_cast<float>(1.0 / p.m);
    c = b.E.c;  // the same c for E, N, NE, NW (no half-cell edges here)
    if constexpr (!kHoldInPass) held = HeldRows<3>(m);
    const std::size_t n = static_cast<std::size_t>(nx) * ny;
    free_xy.assign(n / 8 + 8, 0);
    free_z.assign(n / 8 + 8, 0);
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * nx + i;
        const NodeKind kd = m.constraints().kind(static_cast<int>(k));
        if (kd != NodeKind::fixed) free_z[k / 8] |= static_cast<unsigned char>(1u << (k % 8));
        if (j == ny - 1 && kd != NodeKind::fixed) top_row_fixed = false;
        if (kd == NodeKind::free) free_xy[k / 8] |= static_cast<unsigned char>(1u << (k % 8));
      }
    }
  }

  void hold_rows(float* const* x, float* const* v, int j0, int j1) const {
    if constexpr (!kHoldInPass) held.hold(x, v, j0, j1);  // else done by the update's masks
  }

  void chunk(ApproxWork& w, float* const* xc, float* const* vc, int j0, int j1, int rpb, float a0, float a1,
             float dt) const {
    auto at = [&](float* const* a, int j, float** o) {
      for (int cc = 0; cc < 3; ++cc) o[cc] = a[cc] + static_cast<std::size_t>(j) * nx;
    };
    float *xb[3], *vb[3];
    const unsigned char* free_bits[2] = {free_xy.data(), free_z.data()};
    int prev_len = 0;  // the block before: its last row's up-springs become the front
    bool odd = false;
    for (int b0 = j0; b0 < j1 - 1; b0 += rpb) {  // rows with their up-springs formed from x
      const int b1 = std::min(j1 - 1, b0 + rpb);
      if (rpb == 1) {
        w.ping_pong(nx, odd);
        odd = !odd;
      } else {
        if (prev_len > 0) st.roll(w, prev_len);
        w.at_ring(nx);
      }
      at(xc, b0, xb), at(vc, b0, vb);
      prev_len = (b1 - b0) * nx;
      st.template block<0>(w, free_bits, static_cast<std::size_t>(b0) * nx, xb, vb, prev_len, a0, a1, dt);
      hold_rows(xc, vc, b0, b1);
    }
    if (rpb == 1) {
      w.ping_pong(nx, odd);
    } else {
      if (prev_len > 0) st.roll(w, prev_len);
      w.at_ring(nx);
    }
    at(xc, j1 - 1, xb), at(vc, j1 - 1, vb);
    const std::size_t kl = static_cast<std::size_t>(j1 - 1) * nx;
    if (j1 < ny) {
      st.template block<1>(w, free_bits, kl, xb, vb, nx, a0, a1, dt);
    } else if (top_row_fixed) {
      // the grid's top row, all fixed (the paper's shore): its only springs
      // are its own E springs, so nothing in it can move
      for (int cc = 0; cc < 3; ++cc) std::fill_n(xb[cc], nx, 0.0f), std::fill_n(vb[cc], nx, 0.0f);
    } else {
      st.template block<2>(w, free_bits, kl, xb, vb, nx, a0, a1, dt);
    }
    hold_rows(xc, vc, j1 - 1, j1);
  }

  void step(float* x, float* v, float dt, int nsteps, int threads) override {
    const std::size_t n = static_cast<std::size_t>(nx) * ny;
    float *xc[3], *vc[3];
    for (int cc = 0; cc < 3; ++cc) xc[cc] = x + cc * n, vc[cc] = v + cc * n;
    const int nt = std::max(1, std::min(threads, ny / 2));
    const int rpb = std::max(1, kBlockNodes / nx);
    const float a0 = static_cast<float>(1.0 - double(dt) * gamma * inv_m);
    const float a1 = static_cast<float>(double(dt) * c * inv_m);
    if (static_cast<int>(works.size()) < nt) works.resize(nt);
    chunked_steps(
        ny, nt, nsteps,
        [&](int tid, int j0, int j1) {
          ApproxWork& w = works[tid];
          w.resize(nx, std::max(1, std::min(rpb, j1 - j0 - 1)) * nx);
          w.place(x, v, n);
          st.prepare(w, xc, j0, j1, ny);
        },
        [&](int tid, int j0, int j1) {
          chunk(works[tid], xc, vc, j0, j1, std::min(rpb, std::max(1, j1 - j0 - 1)), a0, a1, dt);
        },
        true);  // subnormals flushed (FlushSubnormals)
  }
};
#endif

}  // namespace wavetank::kernels::fused
