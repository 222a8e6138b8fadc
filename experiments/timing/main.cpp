// timing: per-step cost against grid size for each model and integrator,
// beside the paper's 4.8 ms per 50 x 50 step (Pentium II 300 MHz), and the
// cost of each part of a step. Runs the Google Benchmark binary timing_bench
// (JSON kept as timing_bench.json) single-threaded, and wavetank_bench (the
// kernel benchmark of the performance issue) for its 50 x 50 rows and the
// machine limits (kernel_bench.json), then tidies both into CSV. Speeds are
// reported as ratios measured in the same run; no timed assertion is made:
// --quick checks only structure (rows present, times positive, counters).
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "experiments/common/session.hpp"
#include "integrators/registry.hpp"

using namespace wavetank;

namespace {

const char* kName = "timing";
constexpr double kPaperStepS = 4.8e-3;  // paper: 50 x 50 step on a Pentium II 300 MHz
// adaptive methods (seconds per step at 512^2 with CVODE) only up to 256^2
constexpr int kAdaptiveMax = 256;

std::vector<std::string> split(const std::string& s, char c) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string p; std::getline(ss, p, c);) out.push_back(p);
  return out;
}

double to_seconds(const nlohmann::json& b, const char* key) {
  const std::string u = b.value("time_unit", "ns");
  const double f = u == "ns" ? 1e-9 : u == "us" ? 1e-6 : u == "ms" ? 1e-3 : 1.0;
  return b.value(key, 0.0) * f;
}

// s in single quotes for the shell
std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int run_command(const std::string& cmd) {
  exp::progress(kName, "running: " + cmd);
  return std::system(cmd.c_str());
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  return nlohmann::json::parse(in);
}

int run(int argc, char** argv) {
  exp::Session session(argc, argv, kName,
                       "per-step cost against grid size for each model and integrator (Google Benchmark), "
                       "the cost of each part of a step, beside the paper's 4.8 ms per 50x50 step");
  auto& [a, out, check] = session;
  // the benchmarks' scenes, read here too: a bad --set is a scene error before
  // any benchmark runs, and meta.json lists the files
  exp::own_scene(a, "grid.toml");
  exp::own_scene(a, "grid_all_vertical.toml");
  exp::scene_at(a, a.root + "/experiments/bench/scenes/grid.toml");
  const std::string sizes = a.quick ? "16,50" : "25,50,100,256,512";
  const std::string tb_json = out.path("timing_bench.json"), kb_json = out.path("kernel_bench.json");
  // single thread for every row (SUNDIALS and GSL are serial; the fused kernel
  // would take both cores at >= 2^16 nodes); OMP passive so idle threads sleep;
  // their scenes from this run's repository (--root or the default)
  const std::string root_env = "WAVETANK_SOURCE=" + shell_quoted(a.root) + " ";
  const std::string env = "OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive " + root_env;
  std::string scene_set;  // --set reaches the benchmarks' scenes
  for (const auto& kv : a.set) scene_set += " --scene_set=" + shell_quoted(kv);
  const int rc = run_command(env + "'" WAVETANK_TIMING_BENCH "' --timing_sizes=" + sizes +
                             (a.quick ? " --timing_quick" : "") + scene_set +
                             " --benchmark_format=console --benchmark_out_format=json --benchmark_out='" + tb_json +
                             "'");
  check(rc == 0, "timing_bench exits 0");
  // wavetank_bench: its 50 x 50 rows and the machine limits (stream triad,
  // in-cache multiply-add), and the errors of the fast arithmetic
  // (FastInvSqrtError: the issue asks for the error beside the speed) --
  // what experiments/bench/summarize.py needs at 50^2; its thread counts are
  // its own (rows name them)
  // and its 1024^2, 2048^2 and 4096^2 rows with the same-size triads (the
  // bandwidth target, past the cache where the triads say so); the default run takes the
  // medians of 5 randomly interleaved repetitions (the VM's clock drifts)
  const int rk = run_command(root_env + "'" WAVETANK_KERNEL_BENCH "' '--benchmark_filter=" +
                     (a.quick ? "(/50/|/50$|StreamTriad/|InCacheMulAdd|FastInvSqrtError)' --benchmark_min_time=0.002"
                              : "(/50/|/50$|/1024/|/2048/|/4096/|StreamTriad|InCacheMulAdd|FastInvSqrtError)' --benchmark_repetitions=5 "
                                "--benchmark_enable_random_interleaving=true") +
                     scene_set +
                     " --benchmark_format=console --benchmark_out_format=json --benchmark_out='" + kb_json + "'");
  check(rk == 0, "wavetank_bench exits 0");

  nlohmann::json tb, kb;
  try {
    tb = read_json(tb_json);
    kb = read_json(kb_json);
  } catch (const std::exception& e) {
    check(false, std::string("benchmark JSON parses: ") + e.what());
    exp::write_meta(a, out, {{"checks", check.json()}});
    out.commit();
    return 1;
  }
  check(true, "benchmark JSON parses");

  exp::Table steps({"model", "integrator", "precision", "n", "nodes", "ndof", "dt", "rtol", "threads",
                    "steps_per_iter", "rhs_per_iter", "sim_time_per_iter", "cpu_s_per_iter", "real_s_per_iter",
                    "cpu_s_per_step", "cpu_s_per_sim_time", "rhs_per_step", "paper_step_over_this_step",
                    "restarts", "status"});
  exp::Table parts({"model", "part", "precision", "n", "nodes", "ndof", "cpu_s_per_call", "real_s_per_call"});
  std::set<std::string> step_keys;  // model/integrator/precision/n seen with a positive time
  bool times_positive = true, counters_present = true;
  int n_steps = 0, n_parts = 0;
  for (const auto& b : tb["benchmarks"]) {
    const std::string name = b.value("name", "");
    const auto f = split(split(name, ':')[0], '/');  // drop "/min_time:..."
    if (f.size() < 5) continue;
    const bool err = b.value("error_occurred", false);
    const std::string status = err ? "failed: " + b.value("error_message", std::string("?")) : "ok";
    const double cpu = to_seconds(b, "cpu_time"), real = to_seconds(b, "real_time");
    const int n = std::stoi(f[4]);
    if (f[0] == "BM_Step") {
      ++n_steps;
      const bool has = b.contains("steps_per_iter") && b.contains("sim_time_per_iter") && b.contains("nodes");
      counters_present = counters_present && (has || err);
      const double spi = b.value("steps_per_iter", 0.0), rpi = b.value("rhs_per_iter", 0.0);
      const double sim = b.value("sim_time_per_iter", 0.0);
      const bool adaptive = f[2] == "cvode_bdf" || f[2] == "arkode_erk_dormand_prince" || f[2] == "gsl_rk8pd";
      const double per_step = spi > 0 ? cpu / spi : std::nan("");
      if (!err) {
        times_positive = times_positive && cpu > 0 && spi > 0;
        step_keys.insert(f[1] + "/" + f[2] + "/" + f[3] + "/" + f[4]);
        if (b.value("nodes", 0.0) != double(n) * n) counters_present = false;
      }
      steps.row().add(f[1]).add(f[2]).add(f[3]).add(n).add(b.value("nodes", 0.0)).add(b.value("ndof", 0.0))
          .add(b.value("dt", 0.0)).add(adaptive ? 1e-6 : std::nan("")).add(1).add(spi).add(rpi).add(sim)
          .add(err ? std::nan("") : cpu).add(err ? std::nan("") : real).add(err ? std::nan("") : per_step)
          .add(err || sim <= 0 ? std::nan("") : cpu / sim).add(spi > 0 ? rpi / spi : std::nan(""))
          .add(err ? std::nan("") : kPaperStepS / per_step).add(b.value("restarts", 0.0)).add(status);
    } else if (f[0] == "BM_Part") {
      ++n_parts;
      if (!err) times_positive = times_positive && cpu > 0;
      parts.row().add(f[1]).add(f[2]).add(f[3]).add(n).add(b.value("nodes", 0.0)).add(b.value("ndof", 0.0))
          .add(err ? std::nan("") : cpu).add(err ? std::nan("") : real);
    }
  }
  steps.write(out.path("steps.csv"));
  parts.write(out.path("parts.csv"));

  exp::Table kern({"benchmark", "cpu_s", "real_s", "ns_per_step", "bytes_per_second", "flops_per_second"});
  int n_kern = 0;
  for (const auto& b : kb["benchmarks"]) {
    if (b.value("run_type", std::string("iteration")) != "iteration") continue;
    ++n_kern;
    kern.row().add(b.value("name", "")).add(to_seconds(b, "cpu_time")).add(to_seconds(b, "real_time"))
        .add(b.value("ns_per_step", std::nan(""))).add(b.value("bytes_per_second", std::nan("")))
        .add(b.value("flops_per_second", std::nan("")));
  }
  kern.write(out.path("kernel_bench.csv"));

  // structural invariants: a row with a positive time for every model x
  // integrator x size asked for, and for every part; counters present
  const char* integs[] = {"symplectic_euler", "symplectic_euler_fused", "velocity_verlet", "rk4", "forward_euler",
                          "cvode_bdf", "arkode_erk_dormand_prince", "gsl_rk8pd"};
  int missing = 0;
  for (const char* mk : {"spring_mass", "height"})
    for (const auto& n : split(sizes, ','))
      for (const char* in : integs) {
        const bool asked = std::stoi(n) <= kAdaptiveMax || !find_integrator(in)->adaptive;
        if (asked && !step_keys.count(std::string(mk) + "/" + in + "/double/" + n)) {
          ++missing;
          exp::progress(kName, std::string("missing or failed: ") + mk + " " + in + " " + n);
        }
      }
  check(missing == 0, "a successful row for every model x integrator x grid size (" + std::to_string(missing) +
                          " missing)");
  check(n_parts == 2 * 8 * static_cast<int>(split(sizes, ',').size()), "a row for every part of a step");
  check(times_positive, "every per-step and per-part time is positive");
  check(counters_present, "steps_per_iter, sim_time_per_iter and nodes = n^2 present on every step row");
  check(n_kern > 0 && kern.rows() > 0, "wavetank_bench rows present (" + std::to_string(n_kern) + ")");

  std::string cpu = "?";
  {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
      if (line.rfind("model name", 0) == 0) {
        cpu = line.substr(line.find(':') + 2);
        break;
      }
  }
  exp::write_meta(a, out,
                  {{"checks", check.json()},
                   {"cpu_model", cpu},
                   {"benchmark_context", tb["context"]},
                   {"kernel_bench_context", kb["context"]},
                   {"sizes", sizes},
                   {"threads", 1},
                   {"paper_step_s", kPaperStepS},
                   {"paper_machine", "Pentium II 300 MHz (paper), 50 x 50"},
                   {"scenes",
                    {{"spring_mass", "Table 1 (h 1, m 4, c 7, gamma 0.05, s 1, diagonals, exact 1/l), fixed edges, "
                                     "central velocity kick radius 2 amplitude 1; full 3-component model"},
                     {"height", "the same with every node vertical-only (paper Fig. 6) on the height-only model"}}},
                   {"iteration",
                    "fixed-step: 10 steps of dt per iteration (forward_euler dt 0.05, others 0.4); adaptive "
                    "(cvode_bdf, arkode_erk_dormand_prince, gsl_rk8pd; rtol 1e-6, atol 1e-9): 4.0 time units per "
                    "iteration, grids up to 256^2 only; start-up to t = 4 untimed; restart from the kick every 100 time units (untimed)"},
                   {"times", "cpu_time of a single-threaded process (the shared machine's other load is not "
                             "counted); real_time kept beside it"}});
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main(kName, argc, argv, run); }
