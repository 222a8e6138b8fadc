// The pieces of the output protocol (output_dir.hpp) that its files share:
// output_rules.cpp (the path and directory rules, reading a result's
// manifest), output_lock.cpp (TargetLock), output_partials.cpp (this run's
// partial names, stale partials of dead runs) and output_dir.cpp (OutputDir,
// OutputFile: writing and the atomic commit). Not an interface: only those
// files include it.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "io/output_dir.hpp"

namespace wavetank::io::detail {

std::string quoted(const std::string& s);
// Throws OutputRefused: "'shown' (resolves to canon) why".
[[noreturn]] void refuse(const std::string& shown, const std::string& canon, const std::string& why);
std::string errno_text(int e);
// At most `limit` bytes of a file (lock and marker files are tiny).
std::string read_small(const std::string& path, std::size_t limit = 4096);

// A relative path that stays inside its directory (no "..", ".", or leading '/').
bool safe_relative(const std::string& r);

// What a directory's meta.json says about who wrote it.
struct Meta {
  bool readable = false;  // a regular meta.json holding a JSON object
  bool marked = false;    // "written_by": "wavetank"
  bool manifest_ok = false;
  bool legacy = false;    // provenance.git_revision, no marker
  std::vector<std::string> files;
  std::string problem;
};
Meta read_meta(const std::filesystem::path& dir);

// The directory and file rules on an existing or absent canonical target.
Existing inspect_dir(const std::string& shown, const std::string& canon, bool force);
Existing inspect_file(const std::string& shown, const std::string& canon, bool force, const FileKind& kind);
// Creates the target's parent directories (after the rules allowed the target).
void make_parent(const std::string& shown, const std::string& canon);

// 16 random hex digits: the <random> part of TARGET.partial-<pid>-<random>.
std::string random_hex();
// Removes marked partial directories of `canon` left by dead runs; mentions the others.
void remove_stale_partials(const std::string& canon);
// Removes temporary files of `canon` left by dead runs when `kind` recognises
// them; mentions the others.
void remove_stale_temp_files(const std::string& canon, const FileKind& kind);

}  // namespace wavetank::io::detail
