// `wavetank sweep SWEEP.toml --out DIR`: every run validated first, then the
// runs not yet complete (a run is complete when DIR/runs/ID is a committed
// result of this plan: io::OutputDir commits atomically, so a killed run
// leaves nothing that counts) run as child processes of this program, --jobs
// at a time, each `sweep --run-one ID` (its own process: a crash, a signal or
// a library's global state stays in that run). --shard i/n takes one slice;
// --slurm writes the job array that runs the slices; --merge gathers them.
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "app/cli/commands.hpp"
#include "app/cli/sweep.hpp"
#include "io/interrupt.hpp"
#include "io/output_dir.hpp"
#include "io/progress.hpp"

namespace fs = std::filesystem;

namespace wavetank {

namespace {

using sweep::Run;
using sweep::Spec;
using Clock = std::chrono::steady_clock;

// The plan hash in DIR/sweep.json, empty when the file is not a sweep plan
// wavetank wrote.
// A small JSON file wavetank wrote, read only after its size is checked;
// anything else (too large, not JSON) reads as discarded.
nlohmann::json small_json(const fs::path& p) {
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  if (ec || size > (64u << 20)) return nlohmann::json(nlohmann::json::value_t::discarded);
  std::ifstream f(p);
  return nlohmann::json::parse(f, nullptr, false);
}

std::string plan_hash_in(const fs::path& plan) {
  const auto j = small_json(plan);
  if (j.is_discarded() || !j.is_object() || j.value("written_by", "") != io::kWrittenBy ||
      j.value("kind", "") != "sweep" || !j.contains("plan_hash") || !j["plan_hash"].is_string())
    return "";
  return j["plan_hash"].get<std::string>();
}

// The sweep directory: new (created, with sweep.json), or one holding this
// plan's sweep.json (resumed); refuses anything else, naming the rule.
// Shards starting together race here: the plan file is written through
// io::OutputFile (never replacing one), and a shard finding the directory
// without it yet waits for the one writing it.
std::string prepare_dir(const Spec& spec, const std::string& out) {
  const fs::path target = io::resolve_target(out, false);  // ., .., /, home, cwd: refused
  const fs::path plan = target / sweep::kPlanFile;
  bool created = false;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::error_code ec;
    if (fs::exists(plan, ec)) {
      const std::string h = plan_hash_in(plan);
      if (h == spec.plan_hash) return target.string();
      if (h.empty() && attempt < 20) {  // being renamed into place right now, or not ours
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        continue;
      }
      throw io::OutputRefused("'" + out + "': " + (h.empty() ? "its sweep.json was not written by wavetank sweep"
                                                             : "holds another sweep (plan " + h + ", this file's " +
                                                                   spec.plan_hash + "); give a new --out"));
    }
    if (fs::exists(target, ec) || fs::is_symlink(target, ec)) {
      if (!fs::is_directory(target, ec)) throw io::OutputRefused("'" + out + "': exists and is not a directory");
      // a shard starting here holds only sweep.json's lock and temporary file for a moment
      bool foreign = false;
      for (const auto& e : fs::directory_iterator(target, ec))
        foreign = foreign || e.path().filename().string().rfind(sweep::kPlanFile, 0) != 0;
      if (!created && (foreign || attempt >= 50))
        throw io::OutputRefused("'" + out + "': is a directory wavetank sweep did not write (no sweep.json)");
    } else {
      fs::create_directories(target.parent_path(), ec);
      if (!fs::create_directory(target, ec)) continue;  // another shard made it: look again
      created = true;
    }
    if (created) {
      try {
        io::OutputFile f(plan.string(), false, {"a sweep plan", [](const std::string&) { return false; }});
        std::ofstream(f.temp_path()) << sweep::plan_json(spec).dump(1) << "\n";
        f.commit();
        continue;
      } catch (const io::OutputRefused&) {  // another shard is writing it
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  throw io::OutputRefused("'" + out + "': no sweep.json appeared (another sweep starting here did not finish)");
}

// A committed result of this plan's run: what a rerun skips.
bool complete(const std::string& dir, const Spec& spec, const Run& run) {
  const auto j = small_json(fs::path(dir) / sweep::kRunsDir / run.id / "meta.json");
  return !j.is_discarded() && j.is_object() && j.value("written_by", "") == io::kWrittenBy && j.contains("sweep") &&
         j["sweep"].is_object() && j["sweep"].value("plan_hash", "") == spec.plan_hash &&
         j["sweep"].value("run_id", "") == run.id;
}

std::string quoted(const std::string& s) {  // for a shell script, in single quotes
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string self_exe() {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program (/proc/self/exe): " + ec.message());
  return p.string();
}

// What --slurm refuses before anything is made: #SBATCH lines are split at
// whitespace and expand %-patterns in file names.
void check_slurm(const SweepArgs& a) {
  const std::string dir = io::resolve_target(a.out, false);
  if (dir.find_first_of(" \t\n\r%") != std::string::npos)
    throw sweep::SweepError("--out '" + dir + "': a Slurm job's log path may not hold whitespace or '%'");
  for (const auto& o : a.sbatch)
    if (o.find_first_of("\n\r") != std::string::npos || o.empty())
      throw sweep::SweepError("--sbatch '" + o + "': one non-empty option line, e.g. --partition=debug");
}

// The job array: task k runs `sweep FILE --out DIR --shard k/n`.
int write_slurm(const Spec& spec, const SweepArgs& a, const std::string& dir) {
  const std::size_t n = a.shards ? std::min(a.shards, spec.runs.size()) : spec.runs.size();
  std::string job = "wavetank-sweep-";
  for (char c : spec.name) job += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' ? c : '_';
  fs::create_directories(fs::path(dir) / "slurm");
  const std::string tag = "# written by wavetank sweep";
  auto ours = [tag](const std::string& p) {
    std::ifstream f(p);
    std::string l1, l2;
    return std::getline(f, l1) && std::getline(f, l2) && l2 == tag;
  };
  const std::string script = dir + "/sweep.sbatch";
  io::OutputFile f(script, true, {"a job script written by wavetank sweep", ours});
  {
    std::ofstream s(f.temp_path());
    s << "#!/bin/bash\n" << tag << ": the Slurm job array of " << fs::absolute(spec.file).string() << "\n"
      << "#SBATCH --job-name=" << job << "\n"
      << "#SBATCH --array=0-" << n - 1 << "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" << a.threads << "\n"
      << "#SBATCH --output=" << dir << "/slurm/shard-%a.log\n";
    for (const auto& o : a.sbatch) s << "#SBATCH " << o << "\n";
    s << "set -euo pipefail\n"
      << "exec " << quoted(self_exe()) << " sweep " << quoted(fs::absolute(spec.file).string()) << " --out "
      << quoted(dir) << " --shard \"${SLURM_ARRAY_TASK_ID}/" << n << "\" --max-output " << quoted(a.max_output)
      << " --threads " << a.threads << " --quiet\n";
    if (!s) throw std::runtime_error("cannot write " + f.temp_path());
  }
  ::chmod(f.temp_path().c_str(), 0755);
  f.commit();
  std::cout << script << "\n";
  if (!a.quiet)
    std::cerr << "[sweep] " << spec.name << ": " << spec.runs.size() << " runs in " << n
              << " shards; submit with: sbatch " << script << "  (then: wavetank sweep --merge " << dir << ")\n";
  return 0;
}

struct Tally {
  std::size_t total = 0, skipped = 0, done = 0, failed = 0, running = 0;
  int worst = 0;  // 0 < 3 (unstable) < 2 (refused) < 1 (error) < signal
};

int rank(int code) { return code == 0 ? 0 : code == 3 ? 1 : code == 2 ? 2 : code == 1 ? 3 : 4; }

void draw(const std::string& name, const Tally& t, Clock::time_point start, bool final) {
  if (!io::progress_enabled()) return;
  if (final) {
    std::fputs("\r\033[K", stderr);
    return;
  }
  const double s = std::chrono::duration<double>(Clock::now() - start).count();
  std::fprintf(stderr, "\r\033[K[sweep] %s: %zu/%zu runs done (%zu skipped, %zu failed), %zu running, %.0fs",
               name.c_str(), t.done + t.skipped, t.total, t.skipped, t.failed, t.running, s);
  std::fflush(stderr);
}

// Runs `todo` as child processes, `jobs` at a time; on SIGINT/SIGTERM stops
// starting runs, passes the signal on and waits for the running ones (each
// removes its own partial directory).
int run_local(const Spec& spec, const SweepArgs& a, const std::string& dir, const std::vector<const Run*>& todo,
              Tally& t) {
  const std::string exe = self_exe();
  std::map<pid_t, const Run*> running;
  std::size_t next = 0;
  bool forwarded = false;
  const auto start = Clock::now();
  auto last = start - std::chrono::seconds(1);
  while ((next < todo.size() && !io::interrupt_signal()) || !running.empty()) {
    const int sig = io::interrupt_signal();
    if (sig && !forwarded) {
      for (const auto& [pid, r] : running) ::kill(pid, sig);
      forwarded = true;
      // the watchdog (io/interrupt.hpp) is for a run that does not look in
      // time; this loop looks every few milliseconds and only waits for the
      // runs, each ended by its own watchdog at the latest
      ::alarm(0);
    }
    while (!sig && running.size() < a.jobs && next < todo.size()) {
      const Run* r = todo[next++];
      std::vector<std::string> args = {exe,       "sweep",   spec.file,    "--out", dir,
                                       "--run-one", r->id, "--max-output", a.max_output, "--threads",
                                       std::to_string(a.threads), "--quiet"};
      std::vector<char*> argv;
      for (auto& s : args) argv.push_back(s.data());
      argv.push_back(nullptr);
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error("cannot start a run (fork failed)");
      if (pid == 0) {
        ::execv(exe.c_str(), argv.data());
        std::_Exit(127);
      }
      running[pid] = r;
    }
    t.running = running.size();
    int st = 0;
    const pid_t pid = ::waitpid(-1, &st, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const Run* r = running[pid];
      running.erase(pid);
      const int code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      if (code == 0) ++t.done;
      else {
        ++t.failed;
        if (io::progress_enabled()) std::fputs("\r\033[K", stderr);
        std::cerr << "[sweep] run " << r->id << ": "
                  << (code == 3 ? "unstable or failed (result written)" : "exit status " + std::to_string(code))
                  << "\n";
      }
      if (rank(code) > rank(t.worst)) t.worst = code;
      continue;
    }
    if (Clock::now() - last > std::chrono::milliseconds(250)) {
      draw(spec.name, t, start, false);
      last = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  draw(spec.name, t, start, true);
  if (const int sig = io::interrupt_signal()) return 128 + sig;
  return t.worst;
}

int sweep_body(const SweepArgs& a) {
  double max_output = 0;
  if (!parse_max_output(a.max_output, max_output)) return 2;
  if (!a.merge.empty()) {
    if (!a.file.empty() || !a.out.empty() || a.slurm || !a.shard.empty()) {
      std::cerr << "wavetank: sweep: --merge DIR takes no sweep file, --out, --shard or --slurm\n";
      return 2;
    }
    return sweep::merge(a.merge);
  }
  if (a.file.empty()) {
    std::cerr << "wavetank: sweep: a sweep file is required (or --merge DIR)\n";
    return 2;
  }
  if (a.jobs < 1 || a.threads < 1) {
    std::cerr << "wavetank: sweep: " << (a.jobs < 1 ? "--jobs" : "--threads") << " must be at least 1\n";
    return 2;
  }
  std::size_t si = 0, sn = 1;
  if (!a.shard.empty() && !sweep::parse_shard(a.shard, si, sn)) {
    std::cerr << "wavetank: sweep: --shard: '" << a.shard << "' is not i/n with 0 <= i < n (e.g. 0/4)\n";
    return 2;
  }
  if (a.slurm && !a.shard.empty()) {
    std::cerr << "wavetank: sweep: --slurm writes the job array of every shard; it takes no --shard\n";
    return 2;
  }
  const Spec spec = sweep::read_spec(a.file);
  if (!a.run_one.empty()) {  // a child of run_local or of a shard: the parent validated the others
    for (const auto& r : spec.runs)
      if (r.id == a.run_one) return sweep::run_one(spec, r, prepare_dir(spec, a.out), max_output, a.threads);
    std::cerr << "wavetank: sweep: " << a.file << ": no run '" << a.run_one << "'\n";
    return 2;
  }
  for (const auto& r : spec.runs) sweep::run_scene_of(spec, r, max_output);  // every run refused up front
  if (a.list) {
    for (const auto& r : spec.runs) {
      std::cout << r.id;
      for (const auto& [k, v] : r.values) std::cout << "\t" << k << "=" << v;
      std::cout << "\n";
    }
    return 0;
  }
  if (a.out.empty()) {
    std::cerr << "wavetank: sweep: --out DIR is required\n";
    return 2;
  }
  io::install_interrupt_handlers();
  if (a.slurm) check_slurm(a);
  const std::string dir = prepare_dir(spec, a.out);
  if (a.slurm) return write_slurm(spec, a, dir);
  io::enable_progress("sweep", a.quiet);
  Tally t;
  std::vector<const Run*> todo;
  for (const Run* r : sweep::shard_runs(spec, si, sn)) {
    ++t.total;
    if (complete(dir, spec, *r)) ++t.skipped;
    else todo.push_back(r);
  }
  const int rc = run_local(spec, a, dir, todo, t);
  if (!a.quiet)
    std::cerr << "[sweep] " << spec.name << (a.shard.empty() ? "" : " shard " + a.shard) << ": " << t.total
              << " runs: " << t.done << " completed, " << t.skipped << " already complete, " << t.failed
              << " not completed" << (io::interrupt_signal() ? " (interrupted)" : "") << " -> " << a.out << "\n";
  return rc;
}

}  // namespace

int cmd_sweep(const SweepArgs& a) {
  try {
    return sweep_body(a);
  } catch (const sweep::SweepError& e) {
    std::cerr << "wavetank: sweep: " << e.what() << "\n";
    return 2;
  } catch (const io::OutputRefused& e) {
    std::cerr << "wavetank: refused: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wavetank: sweep: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace wavetank
