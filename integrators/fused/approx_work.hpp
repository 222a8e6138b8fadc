// The buffers of one worker of the single-pass approximate kernel
// (approx_step.hpp): the ring of Q sums, the row-end masks, a chunk's last
// row's up-springs, and where they lie relative to the state (place()).
// Values never depend on the placement, only the speed.
#pragma once
#include <algorithm>
#include <bit>
#include <cstdint>

#include "models/aligned.hpp"
#include "models/kernels/approx_simd.hpp"

namespace wavetank::kernels {

#if defined(__AVX512F__) || defined(__AVX2__)
// Ring and masks of one worker. ring[c][q], q in [-front, cap): Q of the row
// below the block at [-nx, 0), then the block's own rows.
struct ApproxWork {
  AlignedVector<float> mem;
  float* ring[3] = {};
  float* last[3][3] = {};  // a chunk's last row's up-springs N, NE, NW (threads > 1)
  float* mE = nullptr;     // all-ones where E / NE exist (i < nx - 1), else 0
  float* mW = nullptr;     // all-ones where NW exists (i > 0)
  // the block being stepped writes Q at wr[c][q] and reads the row below's at
  // dn[c][t]: dn = wr - nx inside a block; one-row blocks alternate two rows
  // instead (no copy)
  float* wr[3] = {};
  const float* dn[3] = {};
  int nx_ = -1, len_ = -1;
  std::size_t front_ = 0, cap_ = 0, stride_ = 0, lstride_ = 0;
  std::uintptr_t placed_x_ = 1, placed_v_ = 1, placed_n_ = 0;  // the state that place() last saw
  void resize(int nx, int len) {
    if (nx == nx_ && len == len_) return;
    nx_ = nx, len_ = len;
    const std::size_t W = kVW;
    front_ = (static_cast<std::size_t>(nx) + 2 + W - 1) / W * W;
    cap_ = (static_cast<std::size_t>(len) + 2 * W - 1) / W * W;
    stride_ = front_ + cap_, lstride_ = (static_cast<std::size_t>(nx) + W - 1) / W * W + W;
    // room for place(): the ring and masks may start up to kPage floats in
    // and each ring component up to kPage floats further apart
    mem.assign(3 * (stride_ + kPage) + 9 * lstride_ + 2 * cap_ + kPage, 0.0f);
    placed_x_ = 1;
    lay_out(0, 0);
  }
  // Where the ring and the masks lie relative to the state x, v (in 4 KiB
  // pages): a load whose address agrees with an earlier, still-buffered
  // store's in the low 12 bits waits as if it depended on it. In A/B runs of
  // the 50 x 50 step the ring's place alone moved the step by -6 % to +19 %,
  // and the allocator decides it. So for the state x, v (components n floats
  // apart) this picks, deterministically, the ring start
  // and component spacing (64-byte steps over a page) whose loads (x at the
  // four neighbours, v, the row below's Q, the masks) and stores (x, v, Q)
  // one to four vectors apart overlap in a page the least. Values do not
  // depend on it; only where the buffers lie.
  void place(const float* x, const float* v, std::size_t n) {
    const std::uintptr_t xa = reinterpret_cast<std::uintptr_t>(x), va = reinterpret_cast<std::uintptr_t>(v);
    if (xa % 4096 == placed_x_ && va % 4096 == placed_v_ && n % 1024 == placed_n_) return;
    placed_x_ = xa % 4096, placed_v_ = va % 4096, placed_n_ = n % 1024;
    const long P = 4096, nxb = 4L * nx_;
    auto circ = [&](long a) {
      a %= P;
      if (a < 0) a += P;
      return std::min(a, P - a);
    };
    const long mem0 = static_cast<long>(reinterpret_cast<std::uintptr_t>(mem.data()) % 4096);
    const long X = static_cast<long>(placed_x_), V = static_cast<long>(placed_v_), S = static_cast<long>(4 * (n % 1024));
    long fixed_loads[18], fixed_stores[6];
    int nl = 0;
    for (int c = 0; c < 6; ++c) {
      const long b = c < 3 ? X + c * S : V + (c - 3) * S;
      fixed_stores[c] = b;
      if (c < 3)
        for (const long o : {0L, 4L, nxb - 4, nxb, nxb + 4}) fixed_loads[nl++] = b + o;
      else fixed_loads[nl++] = b;
    }
    long best = -1, best_b = 0, best_p = 0;
    for (long b = 0; b < P / 64 && best != 0; ++b)
      for (long pp = 0; pp < P / 64 && best != 0; ++pp) {
        const long ring0 = mem0 + 4 * static_cast<long>(front_) + 64 * b, rs = 4 * static_cast<long>(stride_) + 64 * pp;
        const long mEa = mem0 + 64 * b + 3 * rs + 36 * static_cast<long>(lstride_), mWa = mEa + 4 * static_cast<long>(cap_);
        long bad = 0;
        auto pair = [&](long ld, long st) {
          for (long d = 1; d <= 4; ++d) {
            const long dd = circ(ld - st + 64 * d);
            if (dd < 64) bad += 64 - dd;
          }
        };
        for (int c = 0; c < 3; ++c) {
          const long q = ring0 + c * rs - 4, dnl = ring0 + c * rs - nxb;
          for (int k = 0; k < nl; ++k) pair(fixed_loads[k], q);
          for (int k = 0; k < 6; ++k) pair(dnl, fixed_stores[k]);
          for (int e = 0; e < 3; ++e)
            if (e != c) pair(dnl, ring0 + e * rs - 4);  // the same component's is a true dependency
          pair(mEa, q), pair(mWa, q);
        }
        for (int k = 0; k < 6; ++k) pair(mEa, fixed_stores[k]), pair(mWa, fixed_stores[k]);
        if (best < 0 || bad < best) best = bad, best_b = b, best_p = pp;
      }
    lay_out(static_cast<std::size_t>(best_b) * 16, static_cast<std::size_t>(best_p) * 16);
  }
  static constexpr std::size_t kPage = 1024;  // floats
  void lay_out(std::size_t start, std::size_t pad) {
    float* p = mem.data() + start;
    for (int c = 0; c < 3; ++c, p += stride_ + pad) ring[c] = p + front_;
    for (int f = 0; f < 3; ++f)
      for (int c = 0; c < 3; ++c, p += lstride_) last[f][c] = p;
    mE = p, mW = p + cap_;
    const float ones = std::bit_cast<float>(0xFFFFFFFFu);
    for (int t = 0; t < len_; ++t) {
      mE[t] = (t % nx_) < nx_ - 1 ? ones : 0.0f;
      mW[t] = (t % nx_) > 0 ? ones : 0.0f;
    }
  }
  void at_ring(int nx) {
    for (int c = 0; c < 3; ++c) wr[c] = ring[c], dn[c] = ring[c] - nx;
  }
  void ping_pong(int nx, bool odd) {  // one-row blocks: rows [-nx, 0) and [0, nx) in turn
    for (int c = 0; c < 3; ++c) {
      wr[c] = odd ? ring[c] - nx : ring[c];
      dn[c] = odd ? ring[c] : ring[c] - nx;
    }
  }
};
#endif

}  // namespace wavetank::kernels
