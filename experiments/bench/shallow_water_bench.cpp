// Cost of the shallow-water model's right-hand side (models/shallow_water.hpp)
// against grid size N x N, float and double: the clear one-thread pass
// (reference_rhs) and rhs on 1 or 2 OpenMP threads over the lines (equal
// values, tests/models/shallow_water_test.cpp). A bar with a dry crest and
// a bump on it, walls in x, periodic in y: wet and dry cells both.
// Counter: ns_per_cell (one rhs evaluation).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/scene_io.hpp"
#include "models/aligned.hpp"
#include "models/shallow_water.hpp"

namespace {

using namespace wavetank;

Scene bench_scene(int N) {
  const double h = 10.0 / N;
  return parse_scene("[grid]\nnx = " + std::to_string(N) + "\nny = " + std::to_string(N) + "\nh = " +
                         std::to_string(h) +
                         "\n[model]\nkind = \"shallow_water\"\nlimiter = \"mc\"\n[boundary]\nkind = \"vertical\"\n"
                         "south = \"periodic\"\nnorth = \"periodic\"\n[bathymetry]\nkind = \"bar\"\ndepth = 0.5\n"
                         "shallow = -0.05\ncenter = 7.0\nwidth = 1.5\n[time]\nintegrator = \"ssp_rk3\"\n",
                     "bench.toml");
}

// args: N, variant (0 = reference_rhs, 1 = rhs), threads
template <class T>
void BM_SweRhs(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0));
  const bool fast = st.range(1) != 0;
  const int threads = static_cast<int>(st.range(2));
  const Scene sc = bench_scene(N);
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
    if (fast) m.rhs(0, y.data(), f.data());
    else m.reference_rhs(0, y.data(), f.data());
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
  st.counters["ns_per_cell"] =
      benchmark::Counter(static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                             benchmark::Counter::kInvert);
}

void grids(benchmark::internal::Benchmark* b) {
  for (const int64_t N : {50, 128, 256, 512, 1024})  // the clear pass on one thread, rhs on 1 and 2
    for (const auto& v : std::vector<std::vector<int64_t>>{{N, 0, 1}, {N, 1, 1}, {N, 1, 2}}) b->Args(v);
  b->UseRealTime()->MinTime(0.05)->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK(BM_SweRhs<float>)->Apply(grids);
BENCHMARK(BM_SweRhs<double>)->Apply(grids);
BENCHMARK_MAIN();
