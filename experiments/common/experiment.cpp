#include "experiments/common/experiment.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "io/provenance.hpp"
#include "io/scene_io.hpp"

namespace fs = std::filesystem;

namespace wavetank::exp {

std::string output_help(const std::string& name) {
  return "  --out DIR   output directory (default REPO/results/" + name +
         "): a new path, or an existing wavetank\n"
         "              result (its meta.json says \"written_by\": \"wavetank\") to replace with --force;\n"
         "              refused: '.', '..', '/', the home folder, the current directory or one containing\n"
         "              it, anything wavetank did not write, a result holding files not in its\n"
         "              manifest, a DIR another run is writing\n"
         "  --force     replace an existing wavetank result at DIR (swapped in atomically at the end)\n";
}

Args parse_args(int argc, char** argv, const std::string& name, const std::string& help,
                const std::vector<std::string>& extra_flags, const std::string& usage) {
  set_command_line(argc, argv);
  Args a;
  a.name = name;
  const char* src = std::getenv("WAVETANK_SOURCE");
  a.root = src ? src : fs::current_path().string();
  a.out = a.root + "/results/" + name;
  bool out_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--help" || s == "-h") {
      if (!usage.empty()) {
        std::cout << usage;
        std::exit(0);
      }
      std::cout << name << ": " << help << "\n\nusage: " << name << " [--quick] [--out DIR] [--force] [--root REPO]";
      for (const auto& f : extra_flags) std::cout << " [" << f << "]";
      std::cout << "\n  --quick     small sizes (the ctest smoke test)\n"
                << output_help(name)
                << "  --root REPO repository root (default $WAVETANK_SOURCE or the current directory)\n";
      std::exit(0);
    } else if (s == "--quick") {
      a.quick = true;
    } else if (s == "--force") {
      a.force = true;
    } else if (s == "--out" && i + 1 < argc) {
      a.out = argv[++i];
      out_given = true;
    } else if (s == "--root" && i + 1 < argc) {
      a.root = argv[++i];
      if (!out_given) a.out = a.root + "/results/" + name;
    } else {
      bool known = false;
      for (const auto& f : extra_flags)
        if (f.rfind(s, 0) == 0) known = true;
      if (!known) {
        std::cerr << name << ": unknown option '" << s << "' (see --help)\n";
        std::exit(2);
      }
      a.extra.push_back(s);
      if (i + 1 < argc && argv[i + 1][0] != '-') a.extra.push_back(argv[++i]);
    }
  }
  try {  // before any work: a refused --out costs nothing
    io::check_output_dir(a.out, a.force);
  } catch (const io::OutputRefused& e) {
    std::cerr << name << ": refused: " << e.what() << "\n";
    std::exit(2);
  }
  return a;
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

void write_meta(const Output& out, const std::string& experiment, bool quick, const nlohmann::json& extra) {
  nlohmann::json m = extra;
  m["experiment"] = experiment;
  m["mode"] = quick ? "quick" : "default";
  m["provenance"] = provenance();
  std::ofstream f(out.path("meta.json"));
  f << m.dump(2) << "\n";
}

Scene load_shipped_scene(const Args& a, const std::string& file, const std::vector<std::string>& overrides) {
  return load_scene(a.root + "/experiments/scenes/" + file, overrides);
}

int run_plot_script(const Args& a, const std::string& script_rel, const std::string& dir) {
  const char* py = std::getenv("WAVETANK_PYTHON");
  const std::string cmd = std::string(py ? py : "/usr/bin/python3") + " '" + a.root + "/" + script_rel + "' '" + dir + "'";
  return std::system(cmd.c_str());
}

int finish(const Args& a, Output& out, const std::string& name, const Checks& check) {
  if (!a.quick) {  // plots from the files alone, before the directory is committed
    progress(name, "plots");
    if (run_plot_script(a, "experiments/" + name + "/plot.py", out.partial_dir()) != 0) {
      progress(name, "plot script failed; nothing written");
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
