// Force-pass cost of the height-field models (models/wave_equation.hpp,
// models/iwave.hpp) next to the spring-mass rows of wavetank_bench, per
// node-step (ns_per_node), float and double, 50^2 .. 1024^2 (2048^2 with
// --wavetank_big):
//   BM_WaveEquation<T>/N/fast/threads  9-point Laplacian, flat depth (the
//        uniform interior loop) or a bar (bar = 1: the weighted loop);
//        fast = 0 is the clear bond-by-bond pass (threads 1 only)
//   BM_Iwave<T>/N/fast/threads         Tessendorf's P = 6 kernel, fixed edges
//        and no island; fast = 0 the clear node-by-node, tap-by-tap pass
//   BM_IwaveSpectral<T>/N              the FFTW operator (periodic), one thread
// The ratio clear / fast of the same row and size is the fast path's speed-up.
#include <benchmark/benchmark.h>

#include <string>

#include "experiments/bench/bench_common.hpp"
#include "io/scene_io.hpp"
#include "models/aligned.hpp"
#include "models/iwave.hpp"
#include "models/wave_equation.hpp"

namespace wavetank::bench {

namespace {

Scene height_scene(int N, const std::string& model, const std::string& edges, const std::string& bathy = "") {
  return parse_scene("[grid]\nnx = " + std::to_string(N) + "\nny = " + std::to_string(N) + "\nh = 0.1\n[model]\n" +
                         model + "\n[boundary]\nkind = \"" + edges + "\"\n[bathymetry]\ndepth = 0.5\n" + bathy,
                     "height_fields_bench.toml");
}

template <class T>
AlignedVector<T> ripple(std::size_t n) {
  AlignedVector<T> z(n);
  for (std::size_t k = 0; k < n; ++k) z[k] = T(0.01) * T((k * 2654435761u) % 1000) / T(1000);
  return z;
}

void counters(benchmark::State& st, std::size_t nodes, int threads) {
  using C = benchmark::Counter;
  st.counters["ns_per_node"] = C(double(nodes) * 1e-9, C::kIsIterationInvariantRate | C::kInvert);
  st.counters["ns_per_step"] = C(1e-9, C::kIsIterationInvariantRate | C::kInvert);
  st.counters["nodes"] = double(nodes);
  st.counters["threads"] = threads;
}

// The force pass of model m on a fixed ripple, clear (reference) or fast, on
// `threads` threads: the loop every clear/fast row times.
template <class T, class M>
void time_force_pass(benchmark::State& st, M& m, bool fast, int threads) {
  m.set_threads(threads);
  auto z = ripple<T>(m.nodes());
  AlignedVector<T> f(m.nodes());
  for (auto _ : st) {
    if (fast) m.fast_spring_forces(z.data(), f.data());
    else m.reference_spring_forces(z.data(), f.data());
    benchmark::DoNotOptimize(f.data());
  }
  counters(st, m.nodes(), threads);
}

template <class T>
void BM_WaveEquation(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0)), threads = static_cast<int>(st.range(3));
  const bool fast = st.range(1) != 0, bar = st.range(2) != 0;
  const std::string bathy = bar ? "kind = \"bar\"\ncenter = 2.0\nwidth = 1.0\nshallow = 0.2\n" : "";
  WaveEquationModel<T> m(height_scene(N, "kind = \"wave_equation\"\nlaplacian = \"nine_point\"", "vertical", bathy));
  time_force_pass<T>(st, m, fast, threads);
}

template <class T>
void BM_Iwave(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0)), threads = static_cast<int>(st.range(2));
  const bool fast = st.range(1) != 0;
  IwaveModel<T> m(height_scene(N, "kind = \"iwave\"\nP = 6", "fixed"));
  time_force_pass<T>(st, m, fast, threads);
}

template <class T>
void BM_IwaveSpectral(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0));
  IwaveModel<T> m(height_scene(N, "kind = \"iwave\"\noperator = \"spectral\"\ndispersion = \"finite_depth\"",
                               "periodic"));
  auto z = ripple<T>(m.nodes());
  AlignedVector<T> f(m.nodes());
  for (auto _ : st) {
    m.spring_forces(z.data(), f.data());
    benchmark::DoNotOptimize(f.data());
  }
  counters(st, m.nodes(), 1);
}

}  // namespace

void register_height_field_benchmarks(bool big) {
  // the clear rows run one thread; the fast rows one and two
  grid_sizes(benchmark::RegisterBenchmark("BM_WaveEquation<float>", BM_WaveEquation<float>), {{0}, {0, 1}, {1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_WaveEquation<float>", BM_WaveEquation<float>), {{1}, {0, 1}, {1, 2}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_WaveEquation<double>", BM_WaveEquation<double>), {{0}, {0, 1}, {1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_WaveEquation<double>", BM_WaveEquation<double>), {{1}, {0, 1}, {1, 2}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_Iwave<float>", BM_Iwave<float>), {{0}, {1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_Iwave<float>", BM_Iwave<float>), {{1}, {1, 2}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_Iwave<double>", BM_Iwave<double>), {{0}, {1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_Iwave<double>", BM_Iwave<double>), {{1}, {1, 2}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_IwaveSpectral<float>", BM_IwaveSpectral<float>), {}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_IwaveSpectral<double>", BM_IwaveSpectral<double>), {}, big);
}

}  // namespace wavetank::bench
