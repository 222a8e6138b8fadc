// What every experiment program shares: its command line (CLI11, kept to
// experiment.cpp: --help with the defaults, --quick, --out DIR, --force,
// --root REPO, --set KEY=VALUE, --quiet and the experiment's own options),
// the guard around its main (a scene error exits 2, SIGINT/SIGTERM 128 + the
// signal with nothing written, any other error 1, never an abort), its scenes (.toml files in its folder, varied by typed overrides),
// an output directory written through io::OutputDir (io/output_dir.hpp: the
// output rules, a lock for the whole run, this run's own
// DIR.partial-<pid>-<random> renamed or swapped into place at the end, so a
// failed run leaves nothing that looks finished and never loses what was
// there), progress lines, tidy CSV tables and meta.json with provenance.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "io/output_dir.hpp"
#include "models/keys.hpp"
#include "models/scene.hpp"

namespace wavetank::exp {

struct Args {
  std::string name;       // the experiment, for messages and its folder experiments/NAME
  bool quick = false;
  bool force = false;     // replace an existing wavetank result at `out`
  std::string out;        // REPO/results/NAME by default
  std::string root;       // repository root: --root, else $WAVETANK_SOURCE, else the source tree built from
  std::vector<std::string> set;  // --set KEY=VALUE, applied to every scene the experiment loads
};

// An experiment's own command-line options, declared before parse_args; the
// targets hold the defaults --help shows.
class Options {
 public:
  using Target = std::variant<bool*, std::string*, double*>;
  struct Entry {
    std::string name, help;
    Target target;
  };
  Options& flag(std::string name, bool& target, std::string help) { return add(std::move(name), &target, std::move(help)); }
  Options& option(std::string name, std::string& target, std::string help) {
    return add(std::move(name), &target, std::move(help));
  }
  Options& option(std::string name, double& target, std::string help) {
    return add(std::move(name), &target, std::move(help));
  }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  Options& add(std::string name, Target t, std::string help) {
    entries_.push_back({std::move(name), std::move(help), t});
    return *this;
  }
  std::vector<Entry> entries_;
};

// Parses argv: --help prints the options with their defaults and exits 0; a
// bad flag or value exits 2 with a message. Then checks --out against the
// output rules (io::check_output_dir) and exits 2 with the rule when it is
// refused, before the experiment does any work.
Args parse_args(int argc, char** argv, const std::string& name, const std::string& description,
                const Options& options = {});

// Every experiment's main is `return exp::guarded_main(NAME, argc, argv, run);`
// with run(argc, argv) the experiment: a SceneError exits 2 ("NAME: scene
// error: KEY: ..."), a refused output 2, any other exception 1 with its
// message, never an abort; an uncommitted Output removes its partial
// directory on the way out.
int guarded_main(const std::string& name, int argc, char** argv, int (*run)(int, char**));

// Scenes, with --set (text, first) and then `typed` applied, so a key the
// experiment varies keeps the experiment's value (a note says so when a
// --set names it). Every file loaded is listed in meta.json.
// This experiment's own scene: experiments/NAME/scenes/FILE.
Scene own_scene(const Args& a, const std::string& file, const Overrides& typed = {});
// A shared paper scene: experiments/scenes/FILE.
Scene shared_scene(const Args& a, const std::string& file, const Overrides& typed = {});
// Any scene file (a path given on the command line).
Scene scene_at(const Args& a, const std::string& path, const Overrides& typed = {});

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
// A number as a stream prints it (shortest natural form), for messages.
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
// The experiment's meta.json: the provenance block every meta.json carries
// (io/provenance.hpp), the experiment, its mode, the --set overrides, the
// scene files it loaded, and whatever `extra` holds.
void write_meta(const Args& a, const Output& out, const nlohmann::json& extra);
// Runs /usr/bin/python3-or-equivalent ($WAVETANK_PYTHON) on REPO/script_rel with `dir`; returns its exit status.
int run_plot_script(const Args& a, const std::string& script_rel, const std::string& dir);
// The end of every experiment: in the default mode experiments/NAME/plot.py on
// the partial directory (a failing script leaves nothing written: exit 1),
// then commit; the exit status is 0 when every check passed, else 1.
int finish(const Args& a, Output& out, const Checks& check);

}  // namespace wavetank::exp
