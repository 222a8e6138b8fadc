// Cost of the shallow-water model's right-hand side (models/shallow_water.hpp)
// against grid size N x N, float and double (BM_SweRhs<T>/N/variant/threads):
//   variant 0: reference_rhs, the clear scalar line sweeps (one thread; the
//              straightforward row the fast path is measured against)
//   variant 1: rhs, the fast pass (models/shallow_water_fast.cpp) with its own
//              thread choice (threads_for: one thread below kThreadedNodes
//              cells) under an OpenMP maximum of `threads`
//   variant 2: fast_rhs on exactly `threads` threads at every size: where a
//              second thread starts to pay (the kThreadedNodes crossover)
// Equal values (tests/models/shallow_water_fast_test.cpp). A bar with a dry
// crest and a bump on it, walls in x, periodic in y: wet and dry cells both.
// Counter: ns_per_cell (one rhs evaluation). The ratio clear / fast of the
// same N and type is the fast path's speed-up (experiments/bench/summarize.py).
// Registered in wavetank_bench too (the timing experiment's kernel run); this
// file's own main is wavetank_swe_bench's.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "io/scene_io.hpp"
#include "models/aligned.hpp"
#include "models/shallow_water.hpp"

#ifdef WAVETANK_SWE_BENCH_MAIN
#include <unistd.h>
#endif

namespace wavetank::bench {

namespace {

Scene swe_bench_scene(int N) {
  const double h = 10.0 / N;
  return parse_scene("[grid]\nnx = " + std::to_string(N) + "\nny = " + std::to_string(N) + "\nh = " +
                         std::to_string(h) +
                         "\n[model]\nkind = \"shallow_water\"\nlimiter = \"mc\"\n[boundary]\nkind = \"vertical\"\n"
                         "south = \"periodic\"\nnorth = \"periodic\"\n[bathymetry]\nkind = \"bar\"\ndepth = 0.5\n"
                         "shallow = -0.05\ncenter = 7.0\nwidth = 1.5\n[time]\nintegrator = \"ssp_rk3\"\n",
                     "bench.toml");
}

template <class T>
void BM_SweRhs(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0));
  const int variant = static_cast<int>(st.range(1));
  const int threads = static_cast<int>(st.range(2));
  const Scene sc = swe_bench_scene(N);
  auto base = make_model<T>(sc);
  const auto& m = static_cast<const ShallowWaterModel<T>&>(*base);
  const std::size_t n = m.nodes();
  AlignedVector<T> y(3 * n, T(0)), f(3 * n);
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      const double x = 10.0 * i / N - 3.0, yy = 10.0 * j / N - 5.0;
      y[static_cast<std::size_t>(j) * N + i] = static_cast<T>(0.1 * std::exp(-(x * x + yy * yy)));
    }
  m.project(0, y.data());
  omp_set_num_threads(threads);
  for (auto _ : st) {
    if (variant == 0) m.reference_rhs(0, y.data(), f.data());
    else if (variant == 1) m.rhs(0, y.data(), f.data());
    else m.fast_rhs(0, y.data(), f.data(), threads);
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
  using C = benchmark::Counter;
  st.counters["ns_per_cell"] = C(static_cast<double>(n) * 1e-9, C::kIsIterationInvariantRate | C::kInvert);
  st.counters["threads"] = variant == 1 ? ShallowWaterModel<T>::threads_for(n) : threads;
}

void swe_grids(benchmark::internal::Benchmark* b, bool big) {
  std::vector<int64_t> ns = {50, 128, 256, 512, 1024};
  if (big) ns.push_back(2048);
  for (const int64_t N : ns)  // the clear pass on one thread; rhs under 1 and 2; fast_rhs forced to 1 and 2
    for (const auto& v : std::vector<std::vector<int64_t>>{{N, 0, 1}, {N, 1, 1}, {N, 1, 2}, {N, 2, 1}, {N, 2, 2}})
      b->Args(v);
  b->UseRealTime()->MinTime(0.05)->Unit(benchmark::kMicrosecond);
}

}  // namespace

void register_shallow_water_benchmarks(bool big) {
  swe_grids(benchmark::RegisterBenchmark("BM_SweRhs<float>", BM_SweRhs<float>), big);
  swe_grids(benchmark::RegisterBenchmark("BM_SweRhs<double>", BM_SweRhs<double>), big);
}

}  // namespace wavetank::bench

#ifdef WAVETANK_SWE_BENCH_MAIN
int main(int argc, char** argv) {
  // spinning waits at the parallel region's barriers, as wavetank_bench (an
  // explicit setting wins; libgomp reads it at load, so re-run ourselves)
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "active", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: go on passive
  }
  bool big = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--wavetank_big") big = true;
    else args.push_back(argv[i]);
  int n = static_cast<int>(args.size());
  benchmark::AddCustomContext("omp_wait_policy", std::getenv("OMP_WAIT_POLICY"));
  wavetank::bench::register_shallow_water_benchmarks(big);
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
#endif
