// Per-step cost of the paper's spring-mass step against grid size N x N
// (fixed edges, Table 1 parameters, central velocity kick, dt 0.4):
//   textbook   AoS double spring-list baseline (textbook.hpp)
//   reference  clear forces (reference_spring_forces) + symplectic Euler loop
//   fused      kernels::FusedSymplecticEuler (one pass per step), 1/2 threads
//   rhs        the generic right-hand side Model::accel (fast spring_forces)
//   force      the fast force pass alone: edge-centric sweep / node-centric
//   height     the height model's fast force pass
//   shaded     the single-pass step plus the float normals and diffuse
//              colours (kernels::FastShade): the paper's whole per-node pass,
//              which its 4.8 ms included; shade: that pass alone
//   height fields  the wave-equation and iWave force passes, clear and
//              fast (height_fields_bench.cpp)
// Counters: ns_per_step, ns_per_spring, cycles_per_spring (cycles = ns x the
// TSC rate measured at start-up against steady_clock; the context also has
// /proc/cpuinfo's MHz), bytes_per_second of state traffic (the minimum a
// step must move: x and v read and written, 4 x ndof values; the force
// passes: x read and f written, 2 x ndof).
// Grids 50^2 .. 1024^2 by default; --wavetank_big adds 2048^2 to every variant;
// the fused float steps also run at 2048^2 and 4096^2 (bandwidth_grids);
// --scene_set=KEY=VALUE (repeatable) overrides a scene key. The scene is
// experiments/bench/scenes/grid.toml ($WAVETANK_SOURCE or the source tree
// built from). Every row shares the set-up and counters of bench_common.hpp
// (so that its ratios are fair) and one registration list; the error of the
// fast 1/l (not a timing) is fast_inv_error_bench.cpp.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>
#include <fstream>
#include <string>

#include "experiments/bench/bench_common.hpp"
#include "experiments/bench/textbook.hpp"
#include "experiments/common/source_root.hpp"
#include "models/aligned.hpp"
#include "models/kernels/fast_forces.hpp"
#include "integrators/fused/fused_euler.hpp"
#include "surface/kernels/fast_shade.hpp"
#include "models/spring_mass.hpp"
#include "io/scene_io.hpp"

namespace wavetank::bench {
void register_height_field_benchmarks(bool big);  // height_fields_bench.cpp
void register_shallow_water_benchmarks(bool big);  // shallow_water_bench.cpp
}

namespace {

using namespace wavetank;
using namespace wavetank::bench;

void BM_Textbook(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0));
  bench::Textbook tb(N, N, 1.0, 4.0, 7.0, 0.05);
  tb.kick(1.0, 2.0);
  Restart<bench::Textbook> restart{tb};  // the same restart as Setup::refresh
  for (auto _ : st) {
    tb.step(0.4);
    restart.tick(st, tb);
  }
  benchmark::DoNotOptimize(tb.height(N * N / 2));
  set_counters(st, tb.springs(), 4.0 * 3 * N * N * sizeof(double), 1);
}

template <class T>
void BM_Reference(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0));
  Setup<T> s(grid_scene(N, false));
  const auto& m = s.model;
  const std::size_t nd = m.ndof();
  AlignedVector<T> a(nd);
  const T dt = T(0.4), gamma = T(m.params().gamma), inv_m = T(1.0 / m.params().m);
  for (auto _ : st) {
    m.reference_spring_forces(s.x(), a.data());
    T *x = s.x(), *v = s.v();
    for (std::size_t d = 0; d < nd; ++d) a[d] = m.is_free(d) ? (a[d] - gamma * v[d]) * inv_m : T(0);
    for (std::size_t d = 0; d < nd; ++d) {
      v[d] += a[d] * dt;
      x[d] += v[d] * dt;
    }
    m.project(0.0, x, v);
    s.refresh(st);
  }
  set_counters(st, count_springs(m.params()), 4.0 * nd * sizeof(T), 1);
}

template <class T>
void BM_Fused(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0)), threads = static_cast<int>(st.range(1));
  const bool fast = st.range(2) != 0;
  Setup<T> s(grid_scene(N, fast));
  kernels::FusedSymplecticEuler<T> f;
  f.init(s.model, threads);
  time_fused_steps(st, s, f, threads);
}

// the single-pass kernel of approx_step.hpp (float, exact-1/l model):
// arithmetic approximate (rsqrt/rcp + Newton) or estimate (no Newton step),
// stable or paper stretch; args N / threads
template <bool PAPER, kernels::Arithmetic A>
void BM_FusedSinglePass(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0)), threads = static_cast<int>(st.range(1));
  Setup<float> s(grid_scene(N, false, PAPER));
  kernels::FusedSymplecticEuler<float> f;
  f.init(s.model, threads, A);
  time_fused_steps(st, s, f, threads);
}

// the paper's whole per-node pass (its 4.8 ms included it): the single-pass
// step, then the float vertex normals and diffuse colours of the new state
// (kernels::FastShade); one thread (args N / 1)
template <bool PAPER, kernels::Arithmetic A>
void BM_FusedShaded(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0));
  Setup<float> s(grid_scene(N, false, PAPER));
  kernels::FusedSymplecticEuler<float> f;
  f.init(s.model, 1, A);
  const kernels::FastShade shade(s.model.params());
  AlignedVector<float> nrm(3 * s.model.nodes()), rgb(3 * s.model.nodes());
  for (auto _ : st) {
    f.step(s.x(), s.v(), 0.4, 1);
    shade.run(s.x(), 3, nrm.data(), rgb.data());
    s.refresh(st);
  }
  benchmark::DoNotOptimize(rgb.data());
  set_counters(st, count_springs(s.model.params()), 4.0 * s.model.ndof() * sizeof(float), 1);
}

// the normals-and-colours pass alone (x read, 6 values a node written)
void BM_Shade(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0));
  Setup<float> s(grid_scene(N, false, true));
  kernels::FusedSymplecticEuler<float> f;
  f.init(s.model, 1, kernels::Arithmetic::approximate);
  f.step(s.x(), s.v(), 0.4, 20);  // a rippled state
  const kernels::FastShade shade(s.model.params());
  AlignedVector<float> nrm(3 * s.model.nodes()), rgb(3 * s.model.nodes());
  for (auto _ : st) {
    shade.run(s.x(), 3, nrm.data(), rgb.data());
    benchmark::ClobberMemory();
  }
  set_counters(st, count_springs(s.model.params()), 9.0 * s.model.nodes() * sizeof(float), 1);
}

// the paper's own model and arithmetic: stretch c (1 - s|D|/l), the bit-trick
// 1/l with 1 Newton step; fused, float (equal to the reference as values)
void BM_FusedPaperModel(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0)), threads = static_cast<int>(st.range(1));
  Setup<float> s(grid_scene(N, true, true));
  kernels::FusedSymplecticEuler<float> f;
  f.init(s.model, threads);
  time_fused_steps(st, s, f, threads);
}

// fused float, exact arithmetic, the first pass's per-row sweep (before/after)
void BM_FusedRowSweep(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0)), threads = static_cast<int>(st.range(1));
  Setup<float> s(grid_scene(N, false));
  kernels::FusedSymplecticEuler<float> f;
  f.init(s.model, threads);
  f.set_row_sweep(true);
  time_fused_steps(st, s, f, threads);
}

template <class T>
void BM_GenericRhs(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0));
  Setup<T> s(grid_scene(N, st.range(1) != 0));
  AlignedVector<T> a(s.model.ndof());
  for (auto _ : st) {
    s.model.accel(0.5, s.x(), s.v(), a.data());
    benchmark::DoNotOptimize(a.data());
  }
  set_counters(st, count_springs(s.model.params()), 3.0 * s.model.ndof() * sizeof(T), 1);
}

template <class T>
void BM_ForcePass(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0));
  const bool node_centric = st.range(2) != 0;
  Setup<T> s(grid_scene(N, st.range(1) != 0));
  AlignedVector<T> f(s.model.ndof());
  for (auto _ : st) {
    if (node_centric) kernels::node_centric_spring_forces(s.model.params(), s.x(), f.data());
    else kernels::fast_spring_forces(s.model.params(), s.x(), f.data(), 1);
    benchmark::DoNotOptimize(f.data());
  }
  set_counters(st, count_springs(s.model.params()), 2.0 * s.model.ndof() * sizeof(T), 1);
}

template <class T>
void BM_HeightForces(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0));
  const ModelParams p = grid_scene(N, st.range(1) != 0).params;
  AlignedVector<T> z(p.nodes(), T(0.01)), f(p.nodes());
  for (std::size_t k = 0; k < z.size(); k += 7) z[k] = T(-0.02);
  for (auto _ : st) {
    kernels::fast_height_forces(p, z.data(), f.data(), 1);
    benchmark::DoNotOptimize(f.data());
  }
  set_counters(st, count_springs(p), 2.0 * p.nodes() * sizeof(T), 1);
}

// The bandwidth rows past the last-level cache: the fused float steps at
// 2048^2 (unless --wavetank_big already has it) and 4096^2 (100 and 400 MB
// of state), beside BM_StreamTriadSized over the same bytes; three
// repetitions whatever --benchmark_repetitions says (a 4096^2 setup takes
// seconds).
void bandwidth_grids(benchmark::internal::Benchmark* b, const std::vector<int64_t>& threads, bool with_fast,
                     bool big) {
  std::vector<int64_t> ns = {4096};
  if (!big) ns.insert(ns.begin(), 2048);
  std::vector<std::vector<int64_t>> args = {ns, threads};
  if (with_fast) args.push_back({0});
  b->ArgsProduct(args)->UseRealTime()->MinTime(0.05)->Repetitions(3)->Unit(benchmark::kMicrosecond);
}

void register_all(bool big) {
  using kernels::Arithmetic;
  grid_sizes(benchmark::RegisterBenchmark("BM_Textbook", BM_Textbook), {}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_Reference<float>", BM_Reference<float>), {}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_Reference<double>", BM_Reference<double>), {}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_Fused<float>", BM_Fused<float>), {{1, 2}, {0, 1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_FusedApprox<float>", BM_FusedSinglePass<false, Arithmetic::approximate>),
             {{1, 2}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_FusedApproxPaper<float>", BM_FusedSinglePass<true, Arithmetic::approximate>),
             {{1, 2}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_FusedEstimate<float>", BM_FusedSinglePass<false, Arithmetic::estimate>),
             {{1, 2}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_FusedEstimatePaper<float>", BM_FusedSinglePass<true, Arithmetic::estimate>),
             {{1, 2}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_FusedApproxPaperShaded<float>",
                                     BM_FusedShaded<true, Arithmetic::approximate>), {{1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_FusedEstimatePaperShaded<float>",
                                     BM_FusedShaded<true, Arithmetic::estimate>), {{1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_Shade<float>", BM_Shade), {{1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_FusedPaperModel<float>", BM_FusedPaperModel), {{1, 2}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_FusedRowSweep<float>", BM_FusedRowSweep), {{1, 2}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_Fused<double>", BM_Fused<double>), {{1, 2}, {0, 1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_GenericRhs<float>", BM_GenericRhs<float>), {{0, 1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_GenericRhs<double>", BM_GenericRhs<double>), {{0, 1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_ForcePass<float>", BM_ForcePass<float>), {{0, 1}, {0, 1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_ForcePass<double>", BM_ForcePass<double>), {{0, 1}, {0, 1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_HeightForces<float>", BM_HeightForces<float>), {{0, 1}}, big);
  grid_sizes(benchmark::RegisterBenchmark("BM_HeightForces<double>", BM_HeightForces<double>), {{0, 1}}, big);
  bandwidth_grids(benchmark::RegisterBenchmark("BM_Fused<float>", BM_Fused<float>), {1, 2}, true, big);
  bandwidth_grids(benchmark::RegisterBenchmark("BM_FusedApprox<float>",
                                               BM_FusedSinglePass<false, Arithmetic::approximate>), {2}, false, big);
  bandwidth_grids(benchmark::RegisterBenchmark("BM_FusedApproxPaper<float>",
                                               BM_FusedSinglePass<true, Arithmetic::approximate>), {2}, false, big);
  bandwidth_grids(benchmark::RegisterBenchmark("BM_FusedEstimatePaper<float>",
                                               BM_FusedSinglePass<true, Arithmetic::estimate>), {2}, false, big);
}

std::string cpuinfo_mhz() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("cpu MHz", 0) == 0) return line.substr(line.find(':') + 2);
  return "?";
}

}  // namespace

int main(int argc, char** argv) {
  bool big = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--wavetank_big") == 0) big = true;
    else if (std::strncmp(argv[i], "--scene_set=", 12) == 0) scene_set().emplace_back(argv[i] + 12);
    else args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  // spinning waits at a step's barriers (the tests use passive waits, which
  // put a thread to sleep at every barrier); libgomp reads the variable when
  // it loads, so set it and re-run ourselves once. An explicit setting wins.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "active", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: go on passive
  }
  benchmark::AddCustomContext("omp_wait_policy", std::getenv("OMP_WAIT_POLICY"));
  tsc_ghz() = measure_tsc_ghz();
  benchmark::AddCustomContext("tsc_ghz", std::to_string(tsc_ghz()));
  benchmark::AddCustomContext("cpuinfo_mhz", cpuinfo_mhz());
  benchmark::AddCustomContext("cycles_from", "TSC rate measured against steady_clock over 100 ms");
  try {  // the scene, before any benchmark: a missing or bad scene file is a message, not an abort
    grid_scene(16, false);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "wavetank_bench: scene error: %s (scenes under %s)\n", e.what(), exp::source_root().c_str());
    return 2;
  }
  register_all(big);
  wavetank::bench::register_height_field_benchmarks(big);
  wavetank::bench::register_shallow_water_benchmarks(big);
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
