// The subcommands of `wavetank`. Each returns the process exit status:
// 0 success, 2 bad input or a refused output path (nothing written), 3 run
// unstable or failed (result written with its status), 1 other errors.
#pragma once
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/output_dir.hpp"
#include "models/keys.hpp"
#include "models/scene.hpp"

namespace wavetank {

// Loads and validates a scene (integrator name and precision included); on
// error prints "wavetank: scene error: KEY: problem" and returns false.
// `typed` (a flag's value: --dt, --integrator) is applied after the text
// overrides, with no decimal round trip.
bool load_checked(const std::string& path, const std::vector<std::string>& overrides, Scene& out,
                  const Overrides& typed = {});
// --max-output SIZE (io/output_budget.hpp): the bytes, or false after
// printing why the text is not a size.
bool parse_max_output(const std::string& text, double& bytes);
// Runs a command body and maps what it throws to the exit statuses above:
// SceneError -> "wavetank: scene error: KEY: ..." and 2; io::OutputRefused ->
// "wavetank: refused: PATH: rule" and 2; a bad input file (NpyError,
// ResultError) -> "wavetank: bad file: FILE: ..." and 2; io::Interrupted
// (SIGINT, SIGTERM) -> 128 + the signal, nothing written; any other
// exception -> "wavetank: error: ..." and 1.
int run_guarded(const std::function<int()>& body);
// Opens a result directory under the output rules (io/output_dir.hpp) before
// any work; on refusal prints "wavetank: refused: PATH: rule" and returns
// nothing (the caller exits 2).
std::optional<io::OutputDir> open_output_dir(const std::string& out, bool force);
// The same for one output file of `kind` (io::OutputFile, emplaced into
// `file`): false after printing "wavetank: refused: ..." (the caller exits 2).
bool open_output_file(std::optional<io::OutputFile>& file, const std::string& path, bool force, io::FileKind kind);

struct SimulateArgs {
  std::string scene;
  std::vector<std::string> set;            // key=value overrides
  std::optional<std::string> integrator;   // none: the scene's (an empty name is refused)
  std::optional<double> dt, rtol, atol;    // none: the scene's (NaN and infinities are refused)
  std::string out;
  bool force = false;  // replace an existing wavetank result at `out`
  bool quiet = false;
  std::string max_output = "2GiB";  // refuse runs that would write more (io/output_budget.hpp)
};
int cmd_simulate(const SimulateArgs& a);
int cmd_validate(const std::string& scene, const std::vector<std::string>& set);
int cmd_integrators(bool json);
int cmd_models(bool json);
// Prints the scene key table; with a file: checks (check_file) or rewrites
// (update_file) its generated section.
int cmd_keys(const std::string& check_file, const std::string& update_file);
int cmd_mesh(const std::string& result, long snapshot, const std::string& out, bool ascii, bool force);

struct ExportArgs {
  std::string result;
  std::string xdmf, glb;          // exactly one: OUT.xdmf (+ OUT.h5) or OUT.glb
  std::optional<long> snapshot;   // none: every snapshot
  bool force = false;             // replace files wavetank wrote (never anything else)
};
int cmd_export(const ExportArgs& a);

struct RenderArgs {
  std::string result;
  std::string mp4;
  int width = 800, height = 600, fps = 10;
  bool force = false;  // replace an .mp4 wavetank wrote (never anything else)
};
// Every snapshot rendered off-screen (OSMesa) and encoded by ffmpeg.
int cmd_render(const RenderArgs& a);

struct ReferenceArgs {
  std::string scene;
  std::vector<std::string> set;
  std::string kind = "lattice";  // lattice | scheme | membrane | water | ocean
  std::string out;
  bool force = false;
  bool quiet = false;
  // water / ocean: grid units -> metres and seconds (reference/linear_reference.hpp)
  double metres_per_h = 0.01;
  double seconds_per_unit = 0;   // 0: water matched to the lattice; ocean: 1
  double depth_m = 0;            // 0: the scene's bathymetry.depth
  double match_wavelength_h = 0; // 0: 2 pi x first disturbance radius
  // ocean
  std::string spectrum = "phillips";
  double wind_speed = 5.0, wind_dir_deg = 0.0, fetch_m = 10000.0;
  unsigned long seed = 1;
  std::string max_output = "2GiB";
};
int cmd_reference(const ReferenceArgs& a);
// Prints (and with out non-empty writes CSV through io::OutputFile: a new
// file, or with force one whose first line is compare's header) per-snapshot
// errors of a vs b.
int cmd_compare(const std::string& a, const std::string& b, const std::string& out, bool force);

struct AdviseArgs {
  std::string scene;
  std::vector<std::string> set;
  double error = 0.05;        // relative l2 error the user accepts
  std::string results_root;   // where results/timing and results/models are read (empty: the repository)
  bool json = false;
};
// Prints (or as JSON) each model setup's support, predicted error, measured
// cost and the cheapest meeting the error (reference/model_advice.hpp).
int cmd_advise(const AdviseArgs& a);

struct SweepArgs {
  std::string file;               // the sweep file (docs/sweeps.md)
  std::string out;                // the sweep's directory: sweep.json, runs/ID/ (one result each)
  std::string merge;              // --merge DIR: every run's meta and errors into DIR/merged.csv
  std::string shard;              // "i/n": run only the runs whose index is i modulo n
  std::string run_one;            // one run by id (how --jobs starts its runs)
  std::size_t jobs = 1;           // runs at once, each its own process
  int threads = 1;                // OpenMP threads of each run (--slurm: the array's --cpus-per-task)
  bool slurm = false;             // write DIR/sweep.sbatch (a job array of --shards shards) instead of running
  std::size_t shards = 0;         // --slurm: array size (0: one shard per run)
  std::vector<std::string> sbatch;  // --slurm: extra #SBATCH lines, e.g. --partition=debug
  bool list = false;              // print the expanded runs (validated) and stop
  bool quiet = false;
  std::string max_output = "2GiB";  // per run, as simulate's
};
// `wavetank sweep` (app/cli/sweep.cpp): 0 all runs completed, 2 bad input
// (nothing run), 3 a run unstable or failed (its result written), 1 errors.
int cmd_sweep(const SweepArgs& a);

}  // namespace wavetank
