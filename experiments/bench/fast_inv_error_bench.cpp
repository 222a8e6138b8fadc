// Not a timing: the error the fast 1/l introduces, beside the timing rows of
// wavetank_bench.cpp (the same scenes and set-up, bench_common.hpp), so that
// one benchmark run reports both the speed and what it costs in accuracy.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "experiments/bench/bench_common.hpp"
#include "integrators/fused/fused_euler.hpp"
#include "models/inv_sqrt.hpp"
#include "models/kernels/approx_simd.hpp"
#include "models/spring_mass.hpp"

namespace wavetank::bench {

namespace {

// The error the fast 1/l introduces. Paper scene (50 x 50,
// float), 100 fused steps with fast 1/l (1 Newton step) against exact 1/l,
// for both stretch forms; plus the rest tension c (1 - |D| il) a side
// spring carries under the paper's form (the hidden pre-tension).
void BM_FastInvSqrtError(benchmark::State& st) {
  double err[2] = {0, 0}, zmax = 0;
  for (auto _ : st) {
    for (int paper = 0; paper < 2; ++paper) {
      Setup<float> ex(grid_scene(50, false, paper)), fa(grid_scene(50, true, paper));
      kernels::FusedSymplecticEuler<float> fe, ff;
      fe.init(ex.model, 1);
      ff.init(fa.model, 1);
      fe.step(ex.x(), ex.v(), 0.4, 100);
      ff.step(fa.x(), fa.v(), 0.4, 100);
      const std::size_t n = ex.model.nodes();
      double e = 0;
      for (std::size_t k = 0; k < n; ++k) {
        e = std::max(e, std::abs(double(fa.x()[2 * n + k]) - double(ex.x()[2 * n + k])));
        zmax = std::max(zmax, std::abs(double(ex.x()[2 * n + k])));
      }
      err[paper] = e;
    }
  }
  // the single-pass kernel's arithmetics against exact 1/l, same scene and steps
  double aerr[2][2] = {{0, 0}, {0, 0}};  // [approximate, estimate][stable, paper]
  for (int paper = 0; paper < 2; ++paper)
    for (int e = 0; e < 2; ++e) {
      Setup<float> ex(grid_scene(50, false, paper)), ap(grid_scene(50, false, paper));
      kernels::FusedSymplecticEuler<float> fe, fa;
      fe.init(ex.model, 1);
      fa.init(ap.model, 1, e ? kernels::Arithmetic::estimate : kernels::Arithmetic::approximate);
      fe.step(ex.x(), ex.v(), 0.4, 100);
      fa.step(ap.x(), ap.v(), 0.4, 100);
      const std::size_t n = ex.model.nodes();
      for (std::size_t k = 0; k < n; ++k)
        aerr[e][paper] = std::max(aerr[e][paper], std::abs(double(ap.x()[2 * n + k]) - double(ex.x()[2 * n + k])));
    }
  st.counters["height_err_approx_stable"] = aerr[0][0];
  st.counters["height_err_approx_paper"] = aerr[0][1];
  st.counters["height_err_estimate_stable"] = aerr[1][0];
  st.counters["height_err_estimate_paper"] = aerr[1][1];
#if defined(__AVX512F__) || defined(__AVX2__)
  {
    alignas(64) float y1[kernels::kVW], y2[kernels::kVW];
    kernels::vstore(y1, kernels::vrsqrt(kernels::vset(1.0f)));
    kernels::vstore(y2, kernels::vrsqrt(kernels::vset(2.0f)));
    st.counters["rest_tension_side_estimate"] = 7.0 * (1.0 - double(y1[0]));
    st.counters["rest_tension_diag_estimate"] = 7.0 * (1.0 - std::sqrt(2.0) * double(y2[0]));
  }
#endif
  st.counters["height_err_stable"] = err[0];
  st.counters["height_err_paper"] = err[1];
  st.counters["height_max"] = zmax;
  st.counters["rest_tension_side_float"] = 7.0 * (1.0 - double(fast_inv_sqrt(1.0f, 1)));
  st.counters["rest_tension_diag_float"] = 7.0 * (1.0 - std::sqrt(2.0) * double(fast_inv_sqrt(2.0f, 1)));
}
// one repetition even under --benchmark_repetitions: the aggregates of these
// constant counters (stddev, cv = 0/0) would be NaN, which JSON cannot hold
BENCHMARK(BM_FastInvSqrtError)->Iterations(1)->Repetitions(1);

}  // namespace

}  // namespace wavetank::bench
