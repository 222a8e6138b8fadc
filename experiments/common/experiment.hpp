// What every experiment program shares: its command line (--help, --quick,
// --out DIR, --force), an output directory written through io::OutputDir
// (io/output_dir.hpp: the output rules, a lock for the whole run, this run's
// own DIR.partial-<pid>-<random> renamed or swapped into place at the end, so
// a failed run leaves nothing that looks finished and never loses what was
// there), progress lines, tidy CSV tables and meta.json with provenance.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "io/output_dir.hpp"
#include "models/scene.hpp"

namespace wavetank::exp {

struct Args {
  std::string name;       // the experiment, for messages
  bool quick = false;
  bool force = false;     // replace an existing wavetank result at `out`
  std::string out;        // results/<name> by default
  std::string root;       // repository root (for scenes): WAVETANK_SOURCE or the cwd
  std::vector<std::string> extra;  // unrecognised --flags for the experiment
};

// Parses argv; prints `help` and exits 0 on --help, exits 2 on a bad flag.
// Then checks --out against the output rules (io::check_output_dir) and exits
// 2 with the rule when it is refused, before the experiment does any work.
// `usage`, when given, replaces the generated help text (its own flags).
Args parse_args(int argc, char** argv, const std::string& name, const std::string& help,
                const std::vector<std::string>& extra_flags = {}, const std::string& usage = {});
// The --help lines on --out and --force that every experiment prints.
std::string output_help(const std::string& name);

class Output {
 public:
  // Opens a.out under the rules (lock, stale partials, this run's partial);
  // a refusal prints "NAME: refused: PATH rule" and exits 2.
  explicit Output(const Args& a);
  std::string path(const std::string& name) const { return dir_.path(name); }  // inside the partial dir
  const std::string& final_dir() const { return dir_.target(); }
  const std::string& partial_dir() const { return dir_.partial(); }
  void commit() { dir_.commit(); }  // stamps meta.json, renames or swaps into place

 private:
  io::OutputDir dir_;
};

// A tidy CSV table built in memory, written at once.
class Table {
 public:
  explicit Table(std::vector<std::string> columns);
  Table& row();
  Table& add(double v);
  Table& add(long v);
  Table& add(int v) { return add(static_cast<long>(v)); }
  Table& add(const std::string& v);
  Table& add(const char* v) { return add(std::string(v)); }
  void write(const std::string& path) const;
  std::size_t rows() const { return rows_.size(); }

 private:
  std::vector<std::string> cols_;
  std::vector<std::vector<std::string>> rows_;
};

void progress(const std::string& experiment, const std::string& msg);
// A number as a stream prints it (shortest natural form), for messages and overrides.
std::string fmt(double v);

// The invariants a run checks: each check(cond, what) is one {check, passed}
// entry for meta.json; a failure prints "CHECK FAILED: what" (a pass prints
// "check ok: what" when print_passes) and makes ok() false, so the program
// returns non-zero and ctest sees it.
class Checks {
 public:
  explicit Checks(std::string experiment, bool print_passes = false)
      : experiment_(std::move(experiment)), print_passes_(print_passes) {}
  void operator()(bool cond, const std::string& what);
  bool ok() const { return ok_; }
  const nlohmann::json& json() const { return list_; }

 private:
  std::string experiment_;
  bool print_passes_;
  bool ok_ = true;
  nlohmann::json list_ = nlohmann::json::array();
};
// meta.json: provenance + experiment name + mode + whatever `extra` holds.
void write_meta(const Output& out, const std::string& experiment, bool quick, const nlohmann::json& extra);
// Loads a scene shipped in experiments/scenes/.
Scene load_shipped_scene(const Args& a, const std::string& file, const std::vector<std::string>& overrides = {});
// Runs /usr/bin/python3-or-equivalent on the experiment's plot script; returns its exit status.
int run_plot_script(const Args& a, const std::string& script_rel, const std::string& dir);
// The end of every experiment: in the default mode experiments/NAME/plot.py on
// the partial directory (a failing script leaves nothing written: exit 1),
// then commit; the exit status is 0 when every check passed, else 1.
int finish(const Args& a, Output& out, const std::string& name, const Checks& check);

}  // namespace wavetank::exp
