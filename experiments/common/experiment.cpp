// The one translation unit of the experiments that includes CLI11 (it
// compiles slowly): the shared command line, the guard around main, scene
// loading, tables and meta.json.
#include "experiments/common/experiment.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>

#include "experiments/common/source_root.hpp"
#include "io/interrupt.hpp"
#include "io/progress.hpp"
#include "io/provenance.hpp"
#include "io/scene_io.hpp"

namespace wavetank::exp {

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

std::string set_key(const std::string& kv) { return kv.substr(0, kv.find('=')); }

// What the scene loaders saw, for meta.json and the --set notes.
struct SceneLog {
  std::mutex m;
  std::set<std::string> files;
  std::set<std::string> noted;  // --set keys already reported as overridden
};
SceneLog& scene_log() {
  static SceneLog log;
  return log;
}

}  // namespace

Args parse_args(int argc, char** argv, const std::string& name, const std::string& description,
                const Options& options) {
  set_command_line(argc, argv);
  Args a;
  a.name = name;
  a.root = source_root();
  CLI::App app{name + ": " + description, name};
  app.add_flag("--quick", a.quick, "small sizes (the ctest smoke test)");
  app.add_option("--out", a.out,
                 "output directory: a new path, or a wavetank result to replace with --force (the output rules: "
                 "README.md)")
      ->type_name("DIR")
      ->default_str("REPO/results/" + name);
  app.add_flag("--force", a.force, "replace an existing wavetank result at DIR (swapped in atomically at the end)");
  bool quiet = false;
  app.add_flag("--quiet", quiet, "no progress line (there is none when stderr is not a terminal)");
  app.add_option("--root", a.root,
                 "repository root: scenes, plot scripts, results/ ($WAVETANK_SOURCE, else the source tree)")
      ->type_name("REPO")
      ->capture_default_str();
  app.add_option("--set", a.set,
                 "override a key of every scene loaded (repeatable, TOML value); the experiment's own variations win")
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(CLI::Validator(
          [](const std::string& s) {
            const auto eq = s.find('=');
            return eq == std::string::npos || eq == 0 ? std::string("must look like KEY=VALUE") : std::string();
          },
          ""));
  for (const auto& e : options.entries())
    std::visit(Overloaded{[&](bool* b) { app.add_flag(e.name, *b, e.help); },
                          [&](std::string* s) { app.add_option(e.name, *s, e.help)->capture_default_str(); },
                          [&](double* d) { app.add_option(e.name, *d, e.help)->capture_default_str(); }},
               e.target);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    std::exit(0);
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help();
    std::exit(0);
  } catch (const CLI::ParseError& e) {
    std::cerr << name << ": " << e.what() << " (see --help)\n";
    std::exit(2);
  }
  io::enable_progress(name, quiet);  // io/progress.hpp
  if (a.out.empty()) a.out = a.root + "/results/" + name;
  try {  // before any work: a refused --out costs nothing
    io::check_output_dir(a.out, a.force);
  } catch (const io::OutputRefused& e) {
    std::cerr << name << ": refused: " << e.what() << "\n";
    std::exit(2);
  }
  return a;
}

int guarded_main(const std::string& name, int argc, char** argv, int (*run)(int, char**)) {
  try {
    return run(argc, argv);
  } catch (const SceneError& e) {
    std::cerr << name << ": scene error: " << e.what() << "\n";
    return 2;
  } catch (const io::OutputRefused& e) {
    std::cerr << name << ": refused: " << e.what() << "\n";
    return 2;
  } catch (const io::Interrupted& e) {  // SIGINT/SIGTERM: partial removed on the way out (io/interrupt.hpp)
    std::cerr << name << ": " << e.what() << "; nothing written\n";
    return e.exit_status();
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 1;
  }
}

Scene scene_at(const Args& a, const std::string& path, const Overrides& typed) {
  {
    auto& log = scene_log();
    std::lock_guard<std::mutex> lock(log.m);
    const std::string prefix = a.root + "/";
    log.files.insert(path.rfind(prefix, 0) == 0 ? path.substr(prefix.size()) : path);
    for (const auto& kv : a.set) {
      const std::string key = set_key(kv);
      for (const auto& ov : typed)
        if (ov.key == key && log.noted.insert(key).second)
          progress(a.name, "note: --set " + key + " is replaced by the experiment's own value where it varies it");
    }
  }
  return load_scene_with(path, typed, a.set);
}

Scene own_scene(const Args& a, const std::string& file, const Overrides& typed) {
  return scene_at(a, a.root + "/experiments/" + a.name + "/scenes/" + file, typed);
}

Scene shared_scene(const Args& a, const std::string& file, const Overrides& typed) {
  return scene_at(a, a.root + "/experiments/scenes/" + file, typed);
}

namespace {
io::OutputDir open_or_exit(const Args& a) {
  try {
    return io::OutputDir(a.out, a.force);
  } catch (const std::exception& e) {
    std::cerr << a.name << ": refused: " << e.what() << "\n";
    std::exit(2);
  }
}
}  // namespace

Output::Output(const Args& a) : dir_(open_or_exit(a)) {}

Table::Table(std::vector<std::string> columns) : cols_(std::move(columns)) {}
Table& Table::row() {
  rows_.emplace_back();
  return *this;
}
Table& Table::add(double v) {
  char buf[40];
  if (std::isfinite(v)) std::snprintf(buf, sizeof buf, "%.10g", v);
  else std::snprintf(buf, sizeof buf, "%s", "");  // non-finite: empty cell, the status column says why
  rows_.back().push_back(buf);
  return *this;
}
Table& Table::add(long v) {
  rows_.back().push_back(std::to_string(v));
  return *this;
}
Table& Table::add(const std::string& v) {
  std::string s = v;
  if (s.find_first_of(",\"\n") != std::string::npos) {
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
    s = q + "\"";
  }
  rows_.back().push_back(s);
  return *this;
}
void Table::write(const std::string& path) const {
  std::ofstream f(path);
  for (std::size_t k = 0; k < cols_.size(); ++k) f << (k ? "," : "") << cols_[k];
  f << "\n";
  for (const auto& r : rows_) {
    if (r.size() != cols_.size())
      throw std::logic_error(path + ": row has " + std::to_string(r.size()) + " cells, header " +
                             std::to_string(cols_.size()));
    for (std::size_t k = 0; k < r.size(); ++k) f << (k ? "," : "") << r[k];
    f << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

void progress(const std::string& experiment, const std::string& msg) {
  std::cerr << "[" << experiment << "] " << msg << std::endl;
}

void write_meta(const Args& a, const Output& out, const nlohmann::json& extra) {
  nlohmann::json m = extra;
  m["experiment"] = a.name;
  m["mode"] = a.quick ? "quick" : "default";
  m["provenance"] = provenance();
  m["set"] = a.set;
  {
    auto& log = scene_log();
    std::lock_guard<std::mutex> lock(log.m);
    m["scene_files"] = log.files;
  }
  std::ofstream f(out.path("meta.json"));
  f << m.dump(2) << "\n";
  if (!f) throw std::runtime_error("cannot write " + out.path("meta.json"));
}

int run_plot_script(const Args& a, const std::string& script_rel, const std::string& dir) {
  const char* py = std::getenv("WAVETANK_PYTHON");
  const std::string cmd = std::string(py ? py : "/usr/bin/python3") + " '" + a.root + "/" + script_rel + "' '" + dir + "'";
  return std::system(cmd.c_str());
}

int finish(const Args& a, Output& out, const Checks& check) {
  if (!a.quick) {  // plots from the files alone, before the directory is committed
    progress(a.name, "plots");
    if (run_plot_script(a, "experiments/" + a.name + "/plot.py", out.partial_dir()) != 0) {
      progress(a.name, "plot script failed; nothing written");
      return 1;
    }
  }
  out.commit();
  return check.ok() ? 0 : 1;
}

void Checks::operator()(bool cond, const std::string& what) {
  list_.push_back({{"check", what}, {"passed", cond}});
  if (!cond) ok_ = false;
  if (!cond || print_passes_) progress(experiment_, std::string(cond ? "check ok: " : "CHECK FAILED: ") + what);
}

}  // namespace wavetank::exp
