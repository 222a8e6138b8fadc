// Dispatch of the fast force kernels over precision, components, 1/l kind and
// stretch form; OpenMP over row chunks (x is read-only here, so chunks need
// no barrier). See sweep.hpp for the scheme and fast_forces.hpp for coverage.
#include "models/kernels/fast_forces.hpp"

#include <omp.h>

#include "models/kernels/dispatch.hpp"
#include "models/kernels/flat_block.hpp"
#include "models/kernels/sweep.hpp"

namespace wavetank::kernels {

bool fast_supported(const ModelParams& p) { return sweep_supports(p) && has_kernel_formula(p); }

int default_threads(const ModelParams& p, int threads) {
  if (threads > 0) return threads;
  return p.nodes() >= (1 << 16) ? omp_get_max_threads() : 1;
}

namespace {

// the buffers of kind W of the calling thread, kept between calls
template <class W>
W& thread_buffers() {
  static thread_local W w;
  return w;
}

// One thread on a grid the flat-block pass supports (no wrapped or half-cell
// edges, rows short enough for two per block): the fused stepper's flat
// blocks (flat_block.hpp) with the sums stored instead of integrated, so the
// generic right-hand side costs what the fused force pass costs. Same values
// as the row sweep: both sum each node in the reference's order.

template <class T, int NC, InvSqrt I, Stretch S>
bool flat_forces(const Sweep<T, NC, I, S>& sw, const T* const* xc, T* const* fc) {
  const Geom& g = sw.g;
  const int rpb = std::min(g.ny, kFlatBlockNodes / g.nx);
  if (!flat_supports(g) || rpb < 2) return false;
  const FlatSweep<T, NC, I, S> fl{g, sw.b, static_cast<std::size_t>(g.nx) * g.ny};
  FlatWork<T, NC>& w = thread_buffers<FlatWork<T, NC>>();
  w.resize(g.nx, rpb * g.nx);
  fl.prepare(w, xc, 0, g.ny);
  for (int b0 = 0; b0 < g.ny; b0 += rpb) {
    const int b1 = std::min(g.ny, b0 + rpb), len = (b1 - b0) * g.nx;
    if (b0 > 0) fl.roll(w, rpb * g.nx);  // the previous block was full
    fl.springs(w, xc, b0, b1, g.ny);
    for (int c = 0; c < NC; ++c) {
      T* __restrict fr = fc[c] + static_cast<std::size_t>(b0) * g.nx;
      auto store = [&](int t, T s) { fr[t] = s; };
      if (g.diag) fl.template sum<true>(w, c, g.nx, len, store);
      else fl.template sum<false>(w, c, g.nx, len, store);
    }
  }
  return true;
}

template <class T, int NC, InvSqrt I, Stretch S>
void forces(const ModelParams& p, const T* x, T* f, int threads) {
  const Sweep<T, NC, I, S> sw{Geom(p), Bonds<T>(p)};
  const std::size_t n = static_cast<std::size_t>(p.nodes());
  const T* xc[NC];
  T* fc[NC];
  for (int c = 0; c < NC; ++c) xc[c] = x + c * n, fc[c] = f + c * n;
  const int nt = std::min(default_threads(p, threads), p.ny);
  if (nt <= 1 && flat_forces(sw, xc, fc)) return;
  auto work = [&](int tid, int nth) {
    const int j0 = static_cast<int>(static_cast<long>(p.ny) * tid / nth);
    const int j1 = static_cast<int>(static_cast<long>(p.ny) * (tid + 1) / nth);
    Work<T, NC>& w = thread_buffers<Work<T, NC>>();
    w.resize(p.nx);
    sw.prepare(w, xc, j0, j1, false);
    T* fr[NC];
    sw.chunk(
        w, xc, j0, j1,
        [&](int j) {
          for (int c = 0; c < NC; ++c) fr[c] = fc[c] + static_cast<std::size_t>(j) * p.nx;
          return static_cast<T* const*>(fr);
        },
        [](int, T* const*) {});
  };
  if (nt <= 1) {
    work(0, 1);
  } else {
#pragma omp parallel num_threads(nt)
    work(omp_get_thread_num(), omp_get_num_threads());
  }
}

template <class T, int NC>
void dispatch(const ModelParams& p, const T* x, T* f, int threads) {
  with_formula<InvSqrt::exact, InvSqrt::fast1, InvSqrt::fast2>(formula_of(p), [&](auto fm) {
    forces<T, NC, decltype(fm)::inv, decltype(fm)::stretch>(p, x, f, threads);
  });
}

}  // namespace

template <class T>
void fast_spring_forces(const ModelParams& p, const T* x, T* f, int threads) {
  dispatch<T, 3>(p, x, f, threads);
}

template <class T>
void fast_height_forces(const ModelParams& p, const T* x, T* f, int threads) {
  dispatch<T, 1>(p, x, f, threads);
}

template <class T>
void family_springs(const ModelParams& p, Family fam, int nc, int n, const T* const* a, const T* const* b,
                    T* const* g) {
  const Bonds<T> bonds(p);
  const BondK<T>* of[] = {&bonds.E, &bonds.Eh, &bonds.N, &bonds.Nh, &bonds.NE, &bonds.NW};
  const BondK<T>& K = *of[static_cast<int>(fam)];
  with_formula<InvSqrt::exact, InvSqrt::fast1, InvSqrt::fast2>(formula_of(p), [&](auto fm) {
    constexpr InvSqrt I = decltype(fm)::inv;
    constexpr Stretch S = decltype(fm)::stretch;
    if (nc == 3) Sweep<T, 3, I, S>::run(K, a, b, 0, 0, n, g);
    else Sweep<T, 1, I, S>::run(K, a, b, 0, 0, n, g);
  });
}

template void fast_spring_forces<float>(const ModelParams&, const float*, float*, int);
template void fast_spring_forces<double>(const ModelParams&, const double*, double*, int);
template void fast_height_forces<float>(const ModelParams&, const float*, float*, int);
template void fast_height_forces<double>(const ModelParams&, const double*, double*, int);
template void family_springs<float>(const ModelParams&, Family, int, int, const float* const*, const float* const*,
                                    float* const*);
template void family_springs<double>(const ModelParams&, Family, int, int, const double* const*,
                                     const double* const*, double* const*);

}  // namespace wavetank::kernels
