// `wavetank compare A B`: per-snapshot error norms of A against B (B is the
// reference) and the radial arrival shift; refuses mismatched grids/times.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "app/cli/commands.hpp"
#include "reference/compare.hpp"

namespace wavetank {

namespace {
// A table written by compare: its first line is compare_csv's header.
bool is_compare_table(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  return std::getline(f, line) && line + "\n" == compare_csv({});
}
}  // namespace

int cmd_compare(const std::string& a, const std::string& b, const std::string& out, bool force) {
  // the output rules and the lock first: a refused --out costs no work
  std::optional<io::OutputFile> file;
  if (!out.empty() && !open_output_file(file, out, force, {"a table written by wavetank compare", is_compare_table}))
    return 2;
  ResultData ra, rb;
  try {
    ra = read_result(a);
    rb = read_result(b);
  } catch (const std::exception& e) {
    std::cerr << "wavetank: compare: " << e.what() << "\n";
    return 2;
  }
  std::vector<SnapshotError> rows;
  try {
    rows = compare_results(ra, rb);
  } catch (const CompareError& e) {
    std::cerr << "wavetank: compare: cannot compare: " << e.what() << "\n";
    return 2;
  }
  std::printf("%5s %12s %13s %13s %13s %14s\n", "index", "t", "err_max", "err_l2", "rel_l2", "radial_shift");
  for (const auto& r : rows)
    std::printf("%5zu %12.6g %13.6e %13.6e %13.6e %14.6e\n", r.index, r.t, r.err_max, r.err_l2, r.rel_l2,
                r.radial_shift);
  if (file) {
    {
      std::ofstream f(file->temp_path(), std::ios::trunc);
      f << compare_csv(rows);
      if (!f) {
        std::cerr << "wavetank: compare: cannot write " << file->temp_path() << "\n";
        return 1;
      }
    }
    return run_guarded([&] {
      file->commit();
      return 0;
    });
  }
  return 0;
}

}  // namespace wavetank
