// `wavetank sweep`: a sweep file (a base scene plus axes of scene keys) as
// data, expanded into runs, each a normal result directory under the sweep's
// output directory. Shared by sweep_spec.cpp (the file, its expansion and
// validation), sweep.cpp (running: local jobs, shards, the Slurm script) and
// sweep_merge.cpp (one table of every run). The format is documented in
// docs/sweeps.md.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "models/keys.hpp"
#include "models/scene.hpp"
#include "run/sweep_plan.hpp"

namespace wavetank::sweep {

// SweepError, Axis (one [[axis]]: one key or several zipped keys, values
// typed as the typed overrides of io/scene_io.hpp) and Run (one run: id,
// index, overrides, axis values) are the engine's plan types, shared with the
// experiments: run/sweep_plan.hpp.

struct Spec {
  std::string file;         // the sweep file as given
  std::string name, description;
  std::string scene_path;   // the base scene file (absolute), or empty for an inline [scene]
  std::string scene_text;   // the base scene's TOML text (the file's, or the inline table's)
  Overrides set;            // [set]
  std::vector<Axis> axes;
  std::string reference;    // [compare] reference kind, empty for none
  std::string plan_hash;    // of the sweep file's and the base scene's text: a run belongs to this plan
  std::vector<Run> runs;

  std::vector<std::string> axis_keys() const;
};

// Reads and expands a sweep file; throws SweepError (unknown key, wrong type,
// an empty axis, zipped values of the wrong length, a duplicate key, two runs
// with the same id) naming the file and the key.
Spec read_spec(const std::string& path);
// The resolved, checked scene of one run (check_runnable, the output size
// limit, the reference's own refusals); throws SweepError naming the run and
// its axis values.
Scene run_scene_of(const Spec& spec, const Run& run, double max_output_bytes);

// A shard "i/n": 0 <= i < n; false after saying why.
bool parse_shard(const std::string& text, std::size_t& i, std::size_t& n);
// The runs of shard i of n: every run whose index is i modulo n (round robin,
// so each shard gets a share of every axis).
std::vector<const Run*> shard_runs(const Spec& spec, std::size_t i, std::size_t n);

// Under a sweep's output directory.
inline constexpr const char* kPlanFile = "sweep.json";
inline constexpr const char* kRunsDir = "runs";
inline constexpr const char* kMergedFile = "merged.csv";
inline constexpr const char* kErrorsFile = "errors.csv";  // inside a run, with [compare]

// The plan as written to DIR/sweep.json (and read back by --merge).
nlohmann::json plan_json(const Spec& spec);

// One run, in this process: writes DIR/runs/ID through io::OutputDir; the
// exit status of `wavetank simulate` (0, 2, 3, 1).
int run_one(const Spec& spec, const Run& run, const std::string& out_dir, double max_output_bytes, int threads);

// --merge DIR: every run's meta (and errors) into DIR/merged.csv; 0, or 3 when
// a run is missing or did not complete, 2 for a bad directory.
int merge(const std::string& dir);

}  // namespace wavetank::sweep
