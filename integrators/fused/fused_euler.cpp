// The fused symplectic Euler stepper (see fused_euler.hpp): the row sweep of
// sweep.hpp with an update of each row right after its forces are summed.
#include "integrators/fused/fused_euler.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "models/grid.hpp"
#include "integrators/fused/approx_step.hpp"
#include "models/kernels/fast_forces.hpp"
#include "models/kernels/flat_block.hpp"
#include "models/kernels/flush.hpp"
#include "models/kernels/sweep.hpp"

namespace wavetank::kernels {

template <class T>
struct FusedSymplecticEuler<T>::Impl {
  virtual ~Impl() = default;
  virtual void step(T* x, T* v, T dt, int nsteps, int threads) = 0;
  bool row_sweep = false;
};

namespace {

// nsteps steps over rows [0, ny) split into one chunk per thread (nt of
// them): prepare(tid, j0, j1) before each step's barrier (whatever a chunk
// needs from its neighbours' old state), run(tid, j0, j1) after it. flush:
// every thread runs under FlushSubnormals.
template <class Prep, class Run>
void chunked_steps(int ny, int nt, int nsteps, Prep&& prepare, Run&& run, bool flush = false) {
  auto body = [&](int tid, int nth) {
    const FlushSubnormals guard(flush);
    const int j0 = static_cast<int>(static_cast<long>(ny) * tid / nth);
    const int j1 = static_cast<int>(static_cast<long>(ny) * (tid + 1) / nth);
    for (int s = 0; s < nsteps; ++s) {
      prepare(tid, j0, j1);
      if (nth > 1) {
#pragma omp barrier
      }
      run(tid, j0, j1);
      if (nth > 1) {
#pragma omp barrier
      }
    }
  };
  if (nt == 1) {
    body(0, 1);
  } else {
#pragma omp parallel num_threads(nt)
    body(omp_get_thread_num(), omp_get_num_threads());
  }
}

// The held (fixed or vertical-only) nodes by row, CSR, to re-impose after an
// update: fixed nodes hold all NC components, vertical-only ones ux and uy
// (none in the height model, NC = 1).
template <int NC>
struct HeldRows {
  int nx = 0;
  std::vector<int> row_ptr{0}, col;
  std::vector<unsigned char> kind;  // 1 vertical-only, 2 fixed
  HeldRows() = default;
  template <class T>
  explicit HeldRows(const SecondOrderModel<T>& m) : nx(m.params().nx) {
    for (int j = 0; j < m.params().ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const NodeKind kd = m.constraints().kind(j * nx + i);
        if (kd == NodeKind::free || (kd == NodeKind::vertical && NC == 1)) continue;
        col.push_back(i);
        kind.push_back(kd == NodeKind::fixed ? 2 : 1);
      }
      row_ptr.push_back(static_cast<int>(col.size()));
    }
  }
  template <class T>
  void hold(T* const* x, T* const* v, int j0, int j1) const {
    for (int j = j0; j < j1; ++j)
      for (int q = row_ptr[j]; q < row_ptr[j + 1]; ++q) {
        const std::size_t k = static_cast<std::size_t>(j) * nx + col[q];
        const int held = kind[q] == 2 ? NC : 2;
        for (int c = 0; c < held; ++c) x[c][k] = v[c][k] = T(0);
      }
  }
};

template <class T, int NC, int INV, bool PAPER>
struct FusedImpl final : FusedSymplecticEuler<T>::Impl {
  Sweep<T, NC, INV, PAPER> sw;
  std::size_t n;
  T gamma, inv_m;
  AlignedVector<T> mass, damp;      // per node, only with half-cell edges (then a = (f - g_k v) / m_k)
  HeldRows<NC> held;
  std::vector<Work<T, NC>> works;
  FlatSweep<T, NC, INV, PAPER> fl;
  bool flat;
  std::vector<FlatWork<T, NC>> fworks;
  static constexpr bool kFlush = INV == -1;  // the approximate arithmetic flushes subnormals (FlushSubnormals)

  explicit FusedImpl(const SecondOrderModel<T>& m) : sw{Geom(m.params()), Bonds<T>(m.params())} {
    const ModelParams& p = m.params();
    n = static_cast<std::size_t>(p.nodes());
    fl = FlatSweep<T, NC, INV, PAPER>{sw.g, sw.b, n};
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
        for (int i = 0; i < nx; ++i) {
          const T a = (fr[i] - g * vr[i]) * im;
          const T vn = vr[i] + a * dt;
          vr[i] = vn;
          xr[i] = xr[i] + vn * dt;
        }
      } else {
        const T* __restrict mr = mass.data() + off;
        const T* __restrict gr = damp.data() + off;
#pragma omp simd
        for (int i = 0; i < nx; ++i) {
          const T a = (fr[i] - gr[i] * vr[i]) / mr[i];
          const T vn = vr[i] + a * dt;
          vr[i] = vn;
          xr[i] = xr[i] + vn * dt;
        }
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
        auto upd = [&](int t, T s) {
          const T a = (s - g * vr[t]) * im;
          const T vn = vr[t] + a * dt;
          vr[t] = vn;
          xr[t] = xr[t] + vn * dt;
        };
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
    // blocks of about kBlockNodes nodes keep the 4 x NC spring buffers in L1/L2.
    // Rows wider than half a block gain nothing from flat blocks and would pay
    // a copy of each row's up-springs (roll); the row sweep swaps pointers.
    constexpr int kBlockNodes = 512;
    const int rpb = std::max(1, kBlockNodes / sw.g.nx);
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

#if defined(__AVX512F__) || defined(__AVX2__)
// Approximate arithmetic, float, full model, flat grids at least 2 W wide:
// the single-pass loop of approx_step.hpp, blocks of about kBlockNodes nodes.
template <bool PAPER, bool EST>
struct ApproxFlatImpl final : FusedSymplecticEuler<float>::Impl {
  ApproxStep<PAPER, EST> st;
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
    st = ApproxStep<PAPER, EST>(nx, p.diagonals, b.E, b.N, b.NE, b.NW);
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
  static bool applies(const ModelParams& p) {
    return flat_supports(Geom(p)) && !has_half_cell(p) && p.nx >= 2 * kVW;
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

template <class T, int NC>
std::unique_ptr<typename FusedSymplecticEuler<T>::Impl> make_impl(const SecondOrderModel<T>& m, Arithmetic arith) {
  const ModelParams& p = m.params();
  const int inv = p.inv_sqrt == InvSqrtKind::exact ? 0 : p.newton_iterations;
  using U = std::unique_ptr<typename FusedSymplecticEuler<T>::Impl>;
  if constexpr (NC == 3 && std::is_same_v<T, float>) {
    if (arith != Arithmetic::exact && inv == 0) {
#if defined(__AVX512F__) || defined(__AVX2__)
      if (ApproxFlatImpl<true, false>::applies(p)) {
        if (arith == Arithmetic::estimate) {
          if (p.paper_stretch) return U(new ApproxFlatImpl<true, true>(m));
          return U(new ApproxFlatImpl<false, true>(m));
        }
        if (p.paper_stretch) return U(new ApproxFlatImpl<true, false>(m));
        return U(new ApproxFlatImpl<false, false>(m));
      }
#endif
      // narrow grids: the two-pass sweep with Newton-refined estimates (also for estimate)
      if (p.paper_stretch) return U(new FusedImpl<T, NC, -1, true>(m));
      return U(new FusedImpl<T, NC, -1, false>(m));
    }
  }
  if (p.paper_stretch) {
    if (inv == 0) return U(new FusedImpl<T, NC, 0, true>(m));
    if (inv == 1) return U(new FusedImpl<T, NC, 1, true>(m));
    return U(new FusedImpl<T, NC, 2, true>(m));
  }
  if (inv == 0) return U(new FusedImpl<T, NC, 0, false>(m));
  if (inv == 1) return U(new FusedImpl<T, NC, 1, false>(m));
  return U(new FusedImpl<T, NC, 2, false>(m));
}

}  // namespace

template <class T>
FusedSymplecticEuler<T>::FusedSymplecticEuler() = default;
template <class T>
FusedSymplecticEuler<T>::~FusedSymplecticEuler() = default;
template <class T>
FusedSymplecticEuler<T>::FusedSymplecticEuler(FusedSymplecticEuler&&) noexcept = default;
template <class T>
FusedSymplecticEuler<T>& FusedSymplecticEuler<T>::operator=(FusedSymplecticEuler&&) noexcept = default;

template <class T>
bool FusedSymplecticEuler<T>::supports(const SecondOrderModel<T>& model, std::string* why) {
  auto no = [&](const char* w) {
    if (why) *why = w;
    return false;
  };
  if (!fast_supported(model.params())) return no("grid under 3 x 3 or 0/3/4 Newton steps (no fast kernel)");
  if (model.has_objects()) return no("rigid objects need project() every step");
  if (!model.forcing().forces.empty()) return no("force disturbances need f_ext(t)");
  return true;
}

template <class T>
void FusedSymplecticEuler<T>::init(const SecondOrderModel<T>& model, int threads, Arithmetic arith) {
  std::string why;
  if (!supports(model, &why)) throw std::invalid_argument("fused symplectic Euler: " + why);
  impl_ = model.components() == 3 ? make_impl<T, 3>(model, arith) : make_impl<T, 1>(model, arith);
  threads_ = default_threads(model.params(), threads);
}

template <class T>
void FusedSymplecticEuler<T>::set_row_sweep(bool on) {
  if (impl_) impl_->row_sweep = on;
}

template <class T>
void FusedSymplecticEuler<T>::set_threads(int threads) {
  threads_ = std::max(1, threads);
}

template <class T>
void FusedSymplecticEuler<T>::step(T* x, T* v, double dt, int nsteps) const {
  if (!impl_) throw std::logic_error("FusedSymplecticEuler::step before init");
  impl_->step(x, v, static_cast<T>(dt), nsteps, threads_);
}

template class FusedSymplecticEuler<float>;
template class FusedSymplecticEuler<double>;

}  // namespace wavetank::kernels
