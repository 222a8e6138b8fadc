// timing_bench: per-step cost of each model and integrator against grid size
// N x N, and the cost of each part of a step, for the timing experiment.
//   BM_Step/<model>/<integrator>/<precision>/<N>: one iteration advances the
//     state by `dt_adv` of simulated time through the one driver
//     (run/driver.hpp: the run stops every dt_adv, where it checks the state
//     and its energy, as every run does); counters give the internal steps, RHS
//     evaluations and simulated time per iteration, so the experiment derives
//     both cost per step and cost per unit of simulated time.
//   BM_Part/<model>/<part>/<precision>/<N>: one call of the part
//     (forces = Model::spring_forces, accel = forces + damping + held
//     components, update = v += a dt, x += v dt, finite = the fixed-step
//     methods' non-finite check, project = constraints, normals, heights,
//     energy).
// Scenes (experiments/timing/scenes/, found through $WAVETANK_SOURCE or the
// source tree built from): "spring_mass" is the paper's (Table 1, fixed edges, central kick of
// radius 2, full 3-component model); "height" is the paper's Fig. 6 setting
// (every node vertical-only) on the height-only model.
// Runs are single-threaded when OMP_NUM_THREADS=1 (the experiment sets it).
// Flags (before Google Benchmark's): --timing_sizes=25,50,... --timing_quick
// --timing_adaptive_max=N (adaptive methods only up to N x N; default 256)
// --scene_set=KEY=VALUE (repeatable: a scene key overridden in every scene)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/common/source_root.hpp"
#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "models/aligned.hpp"
#include "models/second_order_model.hpp"
#include "io/scene_io.hpp"

namespace {

using namespace wavetank;

// --scene_set=KEY=VALUE overrides (the timing experiment's --set), applied first.
std::vector<std::string> g_scene_set;

// scenes/grid.toml ("spring_mass") or grid_all_vertical.toml ("height") at N x N.
Scene grid_scene(const std::string& model, int N) {
  const double c = 0.5 * (N - 1);
  return load_scene_with(exp::source_root() + "/experiments/timing/scenes/" +
                             (model == "height" ? "grid_all_vertical.toml" : "grid.toml"),
                         {{"grid.nx", static_cast<long long>(N)},
                          {"grid.ny", static_cast<long long>(N)},
                          {"disturbance.0.center", std::vector<double>{c, c}}},
                         g_scene_set);
}

struct Method {
  std::string name;
  double dt;      // fixed step, or the adaptive methods' initial-step hint
  double dt_adv;  // simulated time per benchmark iteration
  int max_n = 0;  // largest grid side it runs at (0: every size); the report's time budget
};

// Fixed-step methods: 10 steps per iteration (the driver advances between
// samples, not one step at a time). forward_euler is unstable for undamped
// modes at any dt; dt 0.05 keeps it finite for ~10^4 steps and the state is
// re-initialised when it fails. Adaptive methods: 4.0 of simulated time per
// iteration (10 paper steps) at rtol 1e-6, atol 1e-9.
const std::vector<Method>& methods() {
  static const std::vector<Method> m = {
      {"symplectic_euler", 0.4, 4.0}, {"symplectic_euler_fused", 0.4, 4.0},
      {"velocity_verlet", 0.4, 4.0},  {"rk4", 0.4, 4.0},
      {"forward_euler", 0.05, 0.5},   {"cvode_bdf", 0.4, 4.0},
      {"arkode_erk_dormand_prince", 0.4, 4.0}, {"gsl_rk8pd", 0.4, 4.0},
      // Integrators II (issue 18): the splittings, the real-time methods, the trigonometric one, IMEX
      {"yoshida4", 0.4, 4.0},         {"blanes_moan4", 0.4, 4.0},
      // 20 sweeps a step, a sparse solve a step (factorised once per dt, or per
      // Newton iteration), transforms a step: seconds per iteration at 512^2
      {"xpbd", 0.4, 4.0, 256},        {"xpbd_jacobi", 0.4, 4.0, 256},
      {"local_global", 0.4, 4.0, 100}, {"gautschi", 0.4, 4.0, 256},
      {"arkode_imex_ark436_fixed", 0.4, 4.0, 100},
      // CVODE's BDF with two direct solvers of the same Newton systems, in one
      // run: KLU's LU of the first-order matrix and the velocity Schur
      // complement's LDLT (integrators/sundials_schur.hpp)
      {"cvode_bdf_klu", 0.4, 4.0, 50}, {"cvode_bdf_schur", 0.4, 4.0, 100},
  };
  return m;
}
constexpr double kRtol = 1e-6, kAtol = 1e-9;
// Runs restart from the kick every 100 time units so the waves stay
// comparable (damping would leave a flat surface); the start-up transient
// (adaptive methods' first small steps, t < 4) is run untimed.
constexpr double kRestartTime = 100.0, kWarmTime = 4.0;

template <class T>
void bm_step(benchmark::State& st, const std::string& model_kind, const Method& me, int N) {
  Scene sc = grid_scene(model_kind, N);
  sc.time.t_end = kRestartTime;
  sc.record.series_dt = me.dt_adv;  // the driver's stops: one per iteration
  auto model = make_model<T>(sc);
  IntegratorConfig cfg;
  cfg.dt = me.dt;
  cfg.rtol = kRtol;
  cfg.atol = kAtol;
  cfg.max_steps = 1L << 60;
  auto integ = make_integrator<T>(me.name);
  std::unique_ptr<Driver<T>> run;
  long steps = 0, rhs = 0, restarts = 0, iters = 0;
  IntegratorStats base;
  auto start = [&] {  // untimed: a fresh run from the kick, through the start-up transient
    run = std::make_unique<Driver<T>>(sc, *model, *integ, cfg);
    run->start();
    run->advance_until(kWarmTime);
    base = integ->stats();
    return run->report().status == RunStatus::completed;
  };
  auto restart = [&] {
    steps += integ->stats().steps - base.steps;
    rhs += integ->stats().rhs_evals - base.rhs_evals;
    ++restarts;
    return start();
  };
  if (!start()) {
    st.SkipWithError(("integrator failed in the warm-up: " + run->report().message).c_str());
    return;
  }
  for (auto _ : st) {
    run->advance_until(run->time() + me.dt_adv);
    ++iters;
    if (run->finished()) {  // t_end reached, or the run stopped (forward Euler blows up)
      st.PauseTiming();
      const RunReport& r = run->report();
      if (r.status == RunStatus::failed) {
        st.SkipWithError(("integrator failed: " + r.message).c_str());
        break;
      }
      const bool ok = restart();
      st.ResumeTiming();
      if (!ok) {
        st.SkipWithError(("integrator failed in the warm-up: " + run->report().message).c_str());
        break;
      }
    }
  }
  steps += integ->stats().steps - base.steps;
  rhs += integ->stats().rhs_evals - base.rhs_evals;
  benchmark::DoNotOptimize(run->state());
  using C = benchmark::Counter;
  st.counters["steps_per_iter"] = C(double(steps) / double(std::max(1L, iters)));
  st.counters["rhs_per_iter"] = C(double(rhs) / double(std::max(1L, iters)));
  st.counters["sim_time_per_iter"] = me.dt_adv;
  st.counters["dt"] = me.dt;
  st.counters["restarts"] = double(restarts);
  st.counters["nodes"] = double(model->nodes());
  st.counters["ndof"] = double(model->state_size() / 2);
}

template <class T>
void bm_part(benchmark::State& st, const std::string& model_kind, const std::string& part, int N) {
  const Scene sc = grid_scene(model_kind, N);
  auto model = make_second_order_model<T>(sc);
  const std::size_t nd = model->ndof(), n = model->nodes();
  AlignedVector<T> y(2 * nd, T(0)), a(nd, T(0));
  T* x = y.data();
  T* v = y.data() + nd;
  model->apply_impulse(0, x, v);
  for (std::size_t d = 0; d < nd; ++d) x[d] = v[d] * T(0.4);  // a displaced, moving surface
  model->project(0.0, x, v);
  std::vector<double> out(3 * n);
  const T dt = T(0.4);
  if (part == "forces") {
    for (auto _ : st) {
      model->spring_forces(x, a.data());
      benchmark::DoNotOptimize(a.data());
    }
  } else if (part == "accel") {
    for (auto _ : st) {
      model->accel(0.0, x, v, a.data());
      benchmark::DoNotOptimize(a.data());
    }
  } else if (part == "update") {
    model->accel(0.0, x, v, a.data());
    for (auto& e : a) e *= T(1e-6);  // keep the state bounded over many calls
    for (auto _ : st) {
      for (std::size_t d = 0; d < nd; ++d) {
        v[d] += a[d] * dt;
        x[d] += v[d] * dt;
      }
      benchmark::DoNotOptimize(y.data());
    }
  } else if (part == "finite") {
    // FixedStepIntegrator::finite(): a NaN/Inf test over y after every step,
    // one dependent add per value (a latency chain, not a bandwidth pass)
    for (auto _ : st) {
      T s = T(0);
      for (std::size_t d = 0; d < 2 * nd; ++d) s += y[d] * T(0);
      benchmark::DoNotOptimize(s);
    }
  } else if (part == "project") {
    for (auto _ : st) {
      model->project(0.0, x, v);
      benchmark::DoNotOptimize(y.data());
    }
  } else if (part == "normals") {
    for (auto _ : st) {
      model->normals(x, out.data());
      benchmark::DoNotOptimize(out.data());
    }
  } else if (part == "heights") {
    for (auto _ : st) {
      model->heights(x, out.data());
      benchmark::DoNotOptimize(out.data());
    }
  } else if (part == "energy") {
    for (auto _ : st) {
      const Energy e = model->energy(x, v);
      benchmark::DoNotOptimize(e);
    }
  }
  st.counters["nodes"] = double(n);
  st.counters["ndof"] = double(model->state_size() / 2);
}

bool adaptive(const std::string& name) {
  const auto* i = find_integrator(name);
  return i && i->adaptive;
}

void register_all(const std::vector<int>& sizes, double min_time, int adaptive_max) {
  const char* parts[] = {"forces", "accel", "update", "finite", "project", "normals", "heights", "energy"};
  for (const char* mk : {"spring_mass", "height"}) {
    for (int N : sizes) {
      for (const auto& me : methods()) {
        if (adaptive(me.name) && N > adaptive_max) continue;  // seconds per step there: budget
        if (me.max_n && N > me.max_n) continue;
        const std::string base = std::string("BM_Step/") + mk + "/" + me.name + "/";
        benchmark::RegisterBenchmark((base + "double/" + std::to_string(N)).c_str(),
                                     [mk = std::string(mk), me, N](benchmark::State& s) { bm_step<double>(s, mk, me, N); })
            ->MinTime(min_time)->Unit(benchmark::kMicrosecond);
        if (find_integrator(me.name)->make_float && (me.name == "symplectic_euler" || me.name == "symplectic_euler_fused"))
          benchmark::RegisterBenchmark((base + "float/" + std::to_string(N)).c_str(),
                                       [mk = std::string(mk), me, N](benchmark::State& s) { bm_step<float>(s, mk, me, N); })
              ->MinTime(min_time)->Unit(benchmark::kMicrosecond);
      }
      for (const char* p : parts)
        benchmark::RegisterBenchmark((std::string("BM_Part/") + mk + "/" + p + "/double/" + std::to_string(N)).c_str(),
                                     [mk = std::string(mk), p = std::string(p), N](benchmark::State& s) {
                                       bm_part<double>(s, mk, p, N);
                                     })
            ->MinTime(min_time)->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes = {25, 50, 100, 256, 512};
  double min_time = 0.1;
  int adaptive_max = 256;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--timing_sizes=", 15) == 0) {
      sizes.clear();
      std::stringstream ss(argv[i] + 15);
      for (std::string s; std::getline(ss, s, ',');) sizes.push_back(std::stoi(s));
    } else if (std::strncmp(argv[i], "--timing_adaptive_max=", 22) == 0) {
      adaptive_max = std::stoi(argv[i] + 22);
    } else if (std::strcmp(argv[i], "--timing_quick") == 0) {
      min_time = 0.002;
    } else if (std::strncmp(argv[i], "--scene_set=", 12) == 0) {
      g_scene_set.emplace_back(argv[i] + 12);
    } else {
      args.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(args.size());
  benchmark::AddCustomContext("rtol", "1e-6");
  benchmark::AddCustomContext("atol", "1e-9");
  try {  // the scenes, before any benchmark: a missing or bad scene file is a message, not an abort
    grid_scene("spring_mass", 16);
    grid_scene("height", 16);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "timing_bench: scene error: %s (scenes under %s)\n", e.what(), exp::source_root().c_str());
    return 2;
  }
  register_all(sizes, min_time, adaptive_max);
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
