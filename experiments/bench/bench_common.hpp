// What the spring-mass benchmark files share (wavetank_bench.cpp: the
// stepping and force-pass rows; fast_inv_error_bench.cpp: the error of the
// fast 1/l; height_fields_bench.cpp: the grid sizes): the scene at N x N,
// the counters, the untimed restart and the set-up of a kicked model.
#pragma once
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>
#include <vector>

#include "integrators/fused/fused_euler.hpp"
#include "models/aligned.hpp"
#include "models/grid.hpp"
#include "models/scene.hpp"
#include "models/spring_mass.hpp"

namespace wavetank::bench {

// --scene_set=KEY=VALUE overrides (the timing experiment's --set), applied
// to every grid_scene; set once by main before any benchmark runs.
std::vector<std::string>& scene_set();
// The TSC rate (GHz) cycles_per_spring divides by; measured once by main.
double& tsc_ghz();
double measure_tsc_ghz();

// scenes/grid.toml at N x N with the kick at the centre, exact or fast 1/l,
// stable or the paper's stretch (scene_set() applied first).
Scene grid_scene(int N, bool fast_inv, bool paper_stretch = false);
std::size_t count_springs(const ModelParams& p);
void set_counters(benchmark::State& st, std::size_t springs, double bytes_per_step, int threads);

// Grids 50^2 .. 1024^2 (2048^2 with --wavetank_big) times the `extra` argument
// lists, real time, microseconds: every row of both benchmark files.
void grid_sizes(benchmark::internal::Benchmark* b, const std::vector<std::vector<int64_t>>& extra, bool big);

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

// One fused step of dt 0.4 per iteration, restarted every kRefresh, and the
// step counters (x and v read and written): every fused row times this loop.
template <class T>
void time_fused_steps(benchmark::State& st, Setup<T>& s, kernels::FusedSymplecticEuler<T>& f, int threads) {
  for (auto _ : st) {
    f.step(s.x(), s.v(), 0.4, 1);
    s.refresh(st);
  }
  set_counters(st, count_springs(s.model.params()), 4.0 * s.model.ndof() * sizeof(T), threads);
}

}  // namespace wavetank::bench
