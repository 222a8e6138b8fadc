// The shared set-up of the spring-mass benchmarks (bench_common.hpp).
#include "experiments/bench/bench_common.hpp"

#include <x86intrin.h>

#include <chrono>
#include <thread>

#include "experiments/common/source_root.hpp"
#include "io/scene_io.hpp"

namespace wavetank::bench {

std::vector<std::string>& scene_set() {
  static std::vector<std::string> s;
  return s;
}

double& tsc_ghz() {
  static double g = 0;
  return g;
}

double measure_tsc_ghz() {
  const auto t0 = std::chrono::steady_clock::now();
  const unsigned long long c0 = __rdtsc();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const unsigned long long c1 = __rdtsc();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return double(c1 - c0) / s * 1e-9;
}

Scene grid_scene(int N, bool fast_inv, bool paper_stretch) {
  const double c = 0.5 * (N - 1);
  return load_scene_with(exp::source_root() + "/experiments/bench/scenes/grid.toml",
                         {{"grid.nx", static_cast<long long>(N)},
                          {"grid.ny", static_cast<long long>(N)},
                          {"disturbance.0.center", std::vector<double>{c, c}},
                          {"model.inv_sqrt", std::string(fast_inv ? "fast" : "exact")},
                          {"model.stretch", std::string(paper_stretch ? "paper" : "stable")}},
                         scene_set());
}

std::size_t count_springs(const ModelParams& p) {
  std::size_t s = 0;
  for_each_spring(p, [&](const Spring&) { ++s; });
  return s;
}

void set_counters(benchmark::State& st, std::size_t springs, double bytes_per_step, int threads) {
  using C = benchmark::Counter;
  st.counters["ns_per_step"] = C(1e-9, C::kIsIterationInvariantRate | C::kInvert);
  st.counters["ns_per_spring"] = C(double(springs) * 1e-9, C::kIsIterationInvariantRate | C::kInvert);
  st.counters["cycles_per_spring"] = C(double(springs) * 1e-9 / tsc_ghz(), C::kIsIterationInvariantRate | C::kInvert);
  st.counters["bytes_per_second"] = C(bytes_per_step, C::kIsIterationInvariantRate);
  st.counters["springs"] = double(springs);
  st.counters["threads"] = threads;
}

void grid_sizes(benchmark::internal::Benchmark* b, const std::vector<std::vector<int64_t>>& extra, bool big) {
  std::vector<int64_t> ns = {50, 128, 256, 512, 1024};
  if (big) ns.push_back(2048);
  std::vector<std::vector<int64_t>> args = {ns};
  for (const auto& e : extra) args.push_back(e);
  b->ArgsProduct(args)->UseRealTime()->MinTime(0.05)->Unit(benchmark::kMicrosecond);
}

}  // namespace wavetank::bench
