// Parts shared by the fused steppers of fused_euler.cpp (exact_pass.hpp,
// approx_pass.hpp): the implementation interface, the chunked step loop
// with its barriers, and the held nodes re-imposed after an update.
// Internal to fused_euler.cpp (compiled with -fno-math-errno so that sqrt
// vectorises); not a public header.
#pragma once
#include <omp.h>

#include <vector>

#include "integrators/fused/fused_euler.hpp"
#include "models/kernels/flush.hpp"

namespace wavetank::kernels {

template <class T>
struct FusedSymplecticEuler<T>::Impl {
  virtual ~Impl() = default;
  virtual void step(T* x, T* v, T dt, int nsteps, int threads) = 0;
  bool row_sweep = false;
};

namespace fused {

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

}  // namespace fused
}  // namespace wavetank::kernels
