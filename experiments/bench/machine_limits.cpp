// The machine's limits in the same run as the kernels: a STREAM-like triad
// a = b + s c over arrays far larger than the last-level cache (bytes moved
// counted as 3 arrays: 2 read, 1 written; write-allocate traffic not counted,
// as STREAM does), and the in-cache rate of independent vector multiply and
// add (not fused: the kernels are built with -ffp-contract=off).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstddef>

#include "models/aligned.hpp"

namespace {

using wavetank::AlignedVector;

// a = b + s c over the whole arrays on nt threads, timed; bytes counted as 3
// arrays (2 read, 1 written), as STREAM does
void triad(benchmark::State& state, AlignedVector<double>& a, const AlignedVector<double>& b,
           const AlignedVector<double>& c, int nt) {
  const std::size_t n = a.size();
  const double s = 0.5;
  for (auto _ : state) {
#pragma omp parallel for num_threads(nt) schedule(static)
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.counters["bytes_per_second"] =
      benchmark::Counter(double(3 * n * sizeof(double)), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_StreamTriad(benchmark::State& state) {
  const std::size_t n = std::size_t(1) << 25;  // 3 x 256 MiB of double
  const int nt = static_cast<int>(state.range(0));
  static AlignedVector<double> a, b, c;
  if (a.size() != n) {
    a.assign(n, 0.0), b.assign(n, 1.0), c.assign(n, 2.0);
  }
  triad(state, a, b, c, nt);
  state.counters["threads"] = nt;
}
BENCHMARK(BM_StreamTriad)->Arg(1)->Arg(2)->UseRealTime()->MinTime(0.3)->Unit(benchmark::kMillisecond);

// The same triad over arrays whose three together hold as many bytes as the
// float state [x; v] of an N x N full spring-mass grid (2 x 3 N^2 floats):
// the like-for-like baseline of the fused step at that grid, in or out of
// the last-level cache alike. Args N / threads.
void BM_StreamTriadSized(benchmark::State& state) {
  const std::size_t N = static_cast<std::size_t>(state.range(0));
  const std::size_t n = (2 * 3 * N * N * sizeof(float)) / (3 * sizeof(double));
  const int nt = static_cast<int>(state.range(1));
  AlignedVector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  triad(state, a, b, c, nt);
  state.counters["working_set_bytes"] = double(3 * n * sizeof(double));
  state.counters["threads"] = nt;
}
BENCHMARK(BM_StreamTriadSized)
    ->ArgsProduct({{1024, 2048, 4096}, {1, 2}})
    ->UseRealTime()
    ->MinTime(0.2)
    ->Unit(benchmark::kMillisecond);

template <class T>
void BM_InCacheMulAdd(benchmark::State& state) {
  // 8 independent accumulators of 64-byte vectors: x = x * a + b
  typedef T V __attribute__((vector_size(64)));
  constexpr int lanes = 64 / sizeof(T);
  const long reps = 1 << 16;
  for (auto _ : state) {
    V x[8], a, b;
    for (int l = 0; l < lanes; ++l) a[l] = T(0.999), b[l] = T(0.001);
    for (int k = 0; k < 8; ++k)
      for (int l = 0; l < lanes; ++l) x[k][l] = T(k);
    for (long r = 0; r < reps; ++r)
      for (int k = 0; k < 8; ++k) x[k] = x[k] * a + b;
    for (int k = 0; k < 8; ++k) benchmark::DoNotOptimize(x[k]);
  }
  state.counters["flops_per_second"] =
      benchmark::Counter(double(reps) * 8 * lanes * 2, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_InCacheMulAdd<float>)->UseRealTime()->MinTime(0.1);
BENCHMARK(BM_InCacheMulAdd<double>)->UseRealTime()->MinTime(0.1);

}  // namespace
