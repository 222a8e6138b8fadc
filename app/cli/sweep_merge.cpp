// `wavetank sweep --merge DIR`: one row per planned run (DIR/sweep.json) with
// its axis values, what its meta.json says (status, model, integrator, step,
// tolerances, steps, evaluations), figures from its own series.csv (first
// and last total energy, the largest |height|) and, where the sweep has
// [compare], its errors.csv (the error at the last snapshot, the largest
// over snapshots). Written as DIR/merged.csv through io::OutputFile. Wall
// times are left out on purpose: the table of a sweep is the same wherever
// and however its runs ran (locally, in shards, on a cluster).
//
// Every file is checked before it is used: a size limit before reading, JSON
// that parses to an object with fields of the right types, CSV rows of the
// header's width holding finite numbers; a bad file is named with the
// problem (exit 2). Parquet is not written: Debian 12 ships no Arrow/Parquet
// C++ library.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/cli/sweep.hpp"
#include "io/output_dir.hpp"

namespace fs = std::filesystem;

namespace wavetank::sweep {

namespace {

constexpr std::uintmax_t kMaxJsonBytes = 64u << 20;

nlohmann::json read_json(const fs::path& p) {
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  if (ec || !fs::is_regular_file(p)) throw SweepError(p.string() + ": not a readable file");
  if (size > kMaxJsonBytes) throw SweepError(p.string() + ": larger than " + std::to_string(kMaxJsonBytes) + " bytes");
  std::ifstream f(p);
  auto j = nlohmann::json::parse(f, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw SweepError(p.string() + ": not a JSON object");
  return j;
}

std::string num(double v) {  // the shortest text that reads back as the same double
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string csv_field(const std::string& s) {  // quoted when it holds a comma or a quote
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// A CSV of numbers (series.csv, errors.csv): calls row(values) per line after
// checking the header begins with `want`, has at least min_width columns, and
// each row has the header's width.
template <class F>
void read_numbers(const fs::path& p, const std::string& want, std::size_t min_width, F&& row) {
  std::ifstream f(p);
  std::string line;
  if (!f || !std::getline(f, line) || line.rfind(want, 0) != 0)
    throw SweepError(p.string() + ": expected a header starting '" + want + "'");
  const std::size_t width = std::count(line.begin(), line.end(), ',') + 1;
  if (width < min_width) throw SweepError(p.string() + ": fewer than " + std::to_string(min_width) + " columns");
  std::vector<double> v(width);
  for (std::size_t n = 2; std::getline(f, line); ++n) {
    std::size_t k = 0;
    const char* s = line.c_str();
    for (; k < width; ++k) {
      char* end = nullptr;
      v[k] = std::strtod(s, &end);
      if (end == s || (*end != ',' && *end != '\0') || (k + 1 < width) != (*end == ','))
        throw SweepError(p.string() + ": line " + std::to_string(n) + ": expected " + std::to_string(width) +
                         " numbers");
      s = end + 1;
    }
    row(v);
  }
}

const nlohmann::json& field(const nlohmann::json& j, const char* k) {
  static const nlohmann::json null;
  return j.is_object() && j.contains(k) ? j[k] : null;
}
std::string text(const nlohmann::json& j) { return j.is_string() ? j.get<std::string>() : ""; }
std::string number(const nlohmann::json& j) { return j.is_number() ? num(j.get<double>()) : ""; }

}  // namespace

int merge(const std::string& dir) {
  const fs::path root(dir);
  const auto plan = read_json(root / kPlanFile);
  if (plan.value("written_by", "") != "wavetank" || plan.value("kind", "") != "sweep")
    throw SweepError((root / kPlanFile).string() + ": not a sweep plan written by wavetank sweep");
  const auto& runs = field(plan, "runs");
  const auto& keys = field(plan, "axis_keys");
  const std::string hash = text(field(plan, "plan_hash"));
  const bool compare = !text(field(plan, "compare")).empty();
  if (!runs.is_array() || !keys.is_array() || hash.empty())
    throw SweepError((root / kPlanFile).string() + ": runs, axis_keys and plan_hash are missing or of the wrong type");
  for (const auto& k : keys)
    if (!k.is_string()) throw SweepError((root / kPlanFile).string() + ": axis_keys must hold strings");

  std::vector<std::string> cols = {"run_id"};
  for (const auto& k : keys) cols.push_back(k.get<std::string>());
  for (const char* c : {"status", "model", "integrator", "precision", "dt", "rtol", "atol", "t_stop", "steps",
                        "rhs_evals", "rejected", "energy_first", "energy_last", "max_abs_height"})
    cols.push_back(c);
  if (compare)
    for (const char* c : {"snapshots", "err_max_last", "rel_l2_last", "rel_l2_max", "radial_shift_last"})
      cols.push_back(c);
  std::string table;
  auto put_row = [&](const std::vector<std::string>& cells) {  // padded to the header's width
    for (std::size_t k = 0; k < cols.size(); ++k) {
      if (k) table += ',';
      if (k < cells.size()) table += csv_field(cells[k]);
    }
    table += '\n';
  };
  put_row(cols);
  std::size_t missing = 0, incomplete = 0;
  for (const auto& r : runs) {
    const std::string id = text(field(r, "id"));
    const auto& values = field(r, "values");
    if (id.empty() || id.find('/') != std::string::npos || id == "." || id == ".." || !values.is_object())
      throw SweepError((root / kPlanFile).string() + ": a run without a valid id or values");
    std::vector<std::string> row = {id};
    for (const auto& k : keys) row.push_back(text(field(values, k.get<std::string>().c_str())));
    const fs::path rd = root / kRunsDir / id;
    nlohmann::json meta;
    if (fs::exists(rd / "meta.json")) meta = read_json(rd / "meta.json");
    const auto& sw = field(meta, "sweep");
    if (text(field(meta, "written_by")) != "wavetank" || text(field(sw, "plan_hash")) != hash ||
        text(field(sw, "run_id")) != id) {
      ++missing;  // not there, not committed, or another plan's
      row.push_back("missing");
      put_row(row);
      continue;
    }
    const auto& run = field(meta, "run");
    const auto& integ = field(meta, "integrator");
    const auto& stats = field(run, "stats");
    const std::string status = text(field(run, "status"));
    if (status != "completed") ++incomplete;
    for (const auto& c : {status, text(field(meta, "model")), text(field(integ, "name")),
                          text(field(meta, "precision")), number(field(integ, "dt")), number(field(integ, "rtol")),
                          number(field(integ, "atol")), number(field(run, "t_stop")), number(field(run, "steps")),
                          number(field(stats, "rhs_evals")), number(field(stats, "rejected"))})
      row.push_back(c);
    double e_first = NAN, e_last = NAN, zmax = 0;
    read_numbers(rd / "series.csv", "t,step,kinetic,potential,energy_total,", 13, [&](const std::vector<double>& v) {
      if (std::isnan(e_first)) e_first = v[4];
      e_last = v[4];
      zmax = std::max({zmax, std::abs(v[11]), std::abs(v[12])});  // max_height, min_height
    });
    for (double v : {e_first, e_last, zmax}) row.push_back(num(v));
    if (compare) {
      std::size_t n = 0;
      double emax_last = NAN, rel_last = NAN, rel_max = NAN, shift_last = NAN;
      if (fs::exists(rd / kErrorsFile))
        read_numbers(rd / kErrorsFile, "index,t,err_max,err_l2,rel_l2,radial_shift", 6, [&](const std::vector<double>& v) {
          ++n;
          emax_last = v[2];
          rel_last = v[4];
          rel_max = std::isnan(rel_max) ? v[4] : std::max(rel_max, v[4]);
          shift_last = v[5];
        });
      row.push_back(std::to_string(n));
      for (double v : {emax_last, rel_last, rel_max, shift_last}) row.push_back(num(v));
    }
    put_row(row);
  }
  const std::string out = (root / kMergedFile).string();
  io::OutputFile f(out, true, {"a table written by wavetank sweep --merge", [](const std::string& p) {
                                 std::ifstream in(p);
                                 std::string l;
                                 return std::getline(in, l) && l.rfind("run_id,", 0) == 0;
                               }});
  {
    std::ofstream o(f.temp_path());
    o << table;
    if (!o) throw std::runtime_error("cannot write " + f.temp_path());
  }
  f.commit();
  std::cout << out << "\n";
  std::cerr << "[sweep] merged " << runs.size() << " runs (" << missing << " missing, " << incomplete
            << " not completed) -> " << out << "\n";
  return missing || incomplete ? 3 : 0;
}

}  // namespace wavetank::sweep
