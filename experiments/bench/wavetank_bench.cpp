// Per-step cost of the paper's spring-mass step against grid size N x N
// (one file over the ~400-line guide: every kernel row shares the fixtures,
// the counters and the interleaved repetitions that make its ratios fair)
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
// built from). One file for every variant, so that they share one set-up
// and one registration list: hence its length.
#include <benchmark/benchmark.h>
#include <x86intrin.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>
#include <fstream>
#include <string>
#include <thread>

#include "experiments/bench/textbook.hpp"
#include "experiments/common/source_root.hpp"
#include "models/aligned.hpp"
#include "models/grid.hpp"
#include "models/kernels/approx_simd.hpp"
#include "models/kernels/fast_forces.hpp"
#include "integrators/fused/fused_euler.hpp"
#include "surface/kernels/fast_shade.hpp"
#include "models/spring_mass.hpp"
#include "io/scene_io.hpp"

namespace wavetank::bench {
void register_height_field_benchmarks(bool big);  // height_fields_bench.cpp
}

namespace {

using namespace wavetank;

double g_tsc_ghz = 0;

double measure_tsc_ghz() {
  const auto t0 = std::chrono::steady_clock::now();
  const unsigned long long c0 = __rdtsc();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const unsigned long long c1 = __rdtsc();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return double(c1 - c0) / s * 1e-9;
}

// scenes/grid.toml at N x N with the kick at the centre, exact or fast 1/l,
// stable or the paper's stretch.
// (--scene_set=KEY=VALUE, the timing experiment's --set, applied first.)
std::vector<std::string> g_scene_set;
Scene grid_scene(int N, bool fast_inv, bool paper_stretch = false) {
  const double c = 0.5 * (N - 1);
  return load_scene_with(exp::source_root() + "/experiments/bench/scenes/grid.toml",
                         {{"grid.nx", static_cast<long long>(N)},
                          {"grid.ny", static_cast<long long>(N)},
                          {"disturbance.0.center", std::vector<double>{c, c}},
                          {"model.inv_sqrt", std::string(fast_inv ? "fast" : "exact")},
                          {"model.stretch", std::string(paper_stretch ? "paper" : "stable")}},
                         g_scene_set);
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
  st.counters["cycles_per_spring"] = C(double(springs) * 1e-9 / g_tsc_ghz, C::kIsIterationInvariantRate | C::kInvert);
  st.counters["bytes_per_second"] = C(bytes_per_step, C::kIsIterationInvariantRate);
  st.counters["springs"] = double(springs);
  st.counters["threads"] = threads;
}

// The stepping benchmarks restart from the kicked state every kRefresh steps
// (outside the timing): with the paper's damping a free run decays by
// exp(-dt gamma / m) a step, and after ~10^4 steps float products such as
// dz^2 become subnormal, which costs microcode assists and would time a
// state no simulation cares about (a float-only penalty: the double textbook
// baseline would not see it). The fast arithmetic flushes subnormals itself
// (kernels/flush.hpp); the exact float paths keep them, so the restart stays.
constexpr int kRefresh = 500;

// keeps a copy of a state and puts it back every kRefresh calls, untimed
template <class S>
struct Restart {
  S start;
  int since = 0;
  void tick(benchmark::State& st, S& s) {
    if (++since < kRefresh) return;
    since = 0;
    st.PauseTiming();
    s = start;
    st.ResumeTiming();
  }
};

template <class T>
struct Setup {
  SpringMassModel<T> model;
  AlignedVector<T> y;
  Restart<AlignedVector<T>> restart;
  explicit Setup(const Scene& sc) : model(sc), y(2 * model.ndof(), T(0)) {
    model.apply_impulse(0, y.data(), y.data() + model.ndof());
    restart.start = y;
  }
  T* x() { return y.data(); }
  T* v() { return y.data() + model.ndof(); }
  void refresh(benchmark::State& st) { restart.tick(st, y); }
};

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
  for (auto _ : st) {
    f.step(s.x(), s.v(), 0.4, 1);
    s.refresh(st);
  }
  set_counters(st, count_springs(s.model.params()), 4.0 * s.model.ndof() * sizeof(T), threads);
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
  for (auto _ : st) {
    f.step(s.x(), s.v(), 0.4, 1);
    s.refresh(st);
  }
  set_counters(st, count_springs(s.model.params()), 4.0 * s.model.ndof() * sizeof(float), threads);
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
  for (auto _ : st) {
    f.step(s.x(), s.v(), 0.4, 1);
    s.refresh(st);
  }
  set_counters(st, count_springs(s.model.params()), 4.0 * s.model.ndof() * sizeof(float), threads);
}

// fused float, exact arithmetic, the first pass's per-row sweep (before/after)
void BM_FusedRowSweep(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0)), threads = static_cast<int>(st.range(1));
  Setup<float> s(grid_scene(N, false));
  kernels::FusedSymplecticEuler<float> f;
  f.init(s.model, threads);
  f.set_row_sweep(true);
  for (auto _ : st) {
    f.step(s.x(), s.v(), 0.4, 1);
    s.refresh(st);
  }
  set_counters(st, count_springs(s.model.params()), 4.0 * s.model.ndof() * sizeof(float), threads);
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

// Not a timing: the error the fast 1/l introduces. Paper scene (50 x 50,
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

void grids(benchmark::internal::Benchmark* b, const std::vector<std::vector<int64_t>>& extra, bool big) {
  std::vector<int64_t> ns = {50, 128, 256, 512, 1024};
  if (big) ns.push_back(2048);
  std::vector<std::vector<int64_t>> args = {ns};
  for (const auto& e : extra) args.push_back(e);
  b->ArgsProduct(args)->UseRealTime()->MinTime(0.05)->Unit(benchmark::kMicrosecond);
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
  grids(benchmark::RegisterBenchmark("BM_Textbook", BM_Textbook), {}, big);
  grids(benchmark::RegisterBenchmark("BM_Reference<float>", BM_Reference<float>), {}, big);
  grids(benchmark::RegisterBenchmark("BM_Reference<double>", BM_Reference<double>), {}, big);
  grids(benchmark::RegisterBenchmark("BM_Fused<float>", BM_Fused<float>), {{1, 2}, {0, 1}}, big);
  grids(benchmark::RegisterBenchmark("BM_FusedApprox<float>", BM_FusedSinglePass<false, Arithmetic::approximate>),
        {{1, 2}}, big);
  grids(benchmark::RegisterBenchmark("BM_FusedApproxPaper<float>", BM_FusedSinglePass<true, Arithmetic::approximate>),
        {{1, 2}}, big);
  grids(benchmark::RegisterBenchmark("BM_FusedEstimate<float>", BM_FusedSinglePass<false, Arithmetic::estimate>),
        {{1, 2}}, big);
  grids(benchmark::RegisterBenchmark("BM_FusedEstimatePaper<float>", BM_FusedSinglePass<true, Arithmetic::estimate>),
        {{1, 2}}, big);
  grids(benchmark::RegisterBenchmark("BM_FusedApproxPaperShaded<float>",
                                     BM_FusedShaded<true, Arithmetic::approximate>), {{1}}, big);
  grids(benchmark::RegisterBenchmark("BM_FusedEstimatePaperShaded<float>",
                                     BM_FusedShaded<true, Arithmetic::estimate>), {{1}}, big);
  grids(benchmark::RegisterBenchmark("BM_Shade<float>", BM_Shade), {{1}}, big);
  grids(benchmark::RegisterBenchmark("BM_FusedPaperModel<float>", BM_FusedPaperModel), {{1, 2}}, big);
  grids(benchmark::RegisterBenchmark("BM_FusedRowSweep<float>", BM_FusedRowSweep), {{1, 2}}, big);
  grids(benchmark::RegisterBenchmark("BM_Fused<double>", BM_Fused<double>), {{1, 2}, {0, 1}}, big);
  grids(benchmark::RegisterBenchmark("BM_GenericRhs<float>", BM_GenericRhs<float>), {{0, 1}}, big);
  grids(benchmark::RegisterBenchmark("BM_GenericRhs<double>", BM_GenericRhs<double>), {{0, 1}}, big);
  grids(benchmark::RegisterBenchmark("BM_ForcePass<float>", BM_ForcePass<float>), {{0, 1}, {0, 1}}, big);
  grids(benchmark::RegisterBenchmark("BM_ForcePass<double>", BM_ForcePass<double>), {{0, 1}, {0, 1}}, big);
  grids(benchmark::RegisterBenchmark("BM_HeightForces<float>", BM_HeightForces<float>), {{0, 1}}, big);
  grids(benchmark::RegisterBenchmark("BM_HeightForces<double>", BM_HeightForces<double>), {{0, 1}}, big);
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
    else if (std::strncmp(argv[i], "--scene_set=", 12) == 0) g_scene_set.emplace_back(argv[i] + 12);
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
  g_tsc_ghz = measure_tsc_ghz();
  benchmark::AddCustomContext("tsc_ghz", std::to_string(g_tsc_ghz));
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
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
