// The one place that decides where wavetank may write, and writes there
// without ever deleting or replacing anything it did not write itself.
//
// Every writer goes through it: ResultWriter and exp::Output (result
// directories, OutputDir) and `mesh`'s PLY file (OutputFile).
//
// Path rules, checked before any work (OutputRefused: exit 2, nothing written;
// paths compared after std::filesystem::weakly_canonical, so `a/..`, trailing
// slashes and symlinks resolve first):
//   - the path is empty, or its last component is `.` or `..`;
//   - it is the filesystem root `/`;
//   - it is the home folder ($HOME, and the passwd entry's home) or contains it;
//   - it is the current working directory or contains it;
//   - a result directory: it exists and is not a directory, or is a directory
//     that wavetank did not write (no meta.json carrying "written_by":
//     "wavetank", and not a legacy result either, see below);
//   - it is a wavetank result holding anything not in its meta.json manifest
//     (a file a user added; refused even with --force, naming the file);
//   - it is an existing wavetank result and replacing was not asked (--force);
//   - a file (OutputFile): it ends in `/`, or exists and is not a regular file
//     the caller's FileKind recognises as its own, or replacing was not asked;
//   - another wavetank run holds the target's lock.
//
// A wavetank result directory is recognised by its meta.json: commit() adds
// "written_by": "wavetank" and "files": [every file under that directory,
// relative, recursive, sorted] to every meta.json in the tree (a nested result
// such as results/paper_scene/fig4_fixed_shore/ carries its own marker and
// manifest, and is also covered by its parent's recursive manifest). A legacy
// result, written before manifests existed (its meta.json has a "provenance"
// object with a "git_revision" string and no marker), may be replaced with
// --force; nothing can be checked inside it.
//
// Exclusion: TARGET.wavetank-lock beside the target, held with
// flock(LOCK_EX | LOCK_NB) for the whole run (the kernel drops it when the
// process dies) and holding the writer's pid; unlinked on release.
//
// Writing: each run writes into its own TARGET.partial-<pid>-<random> (a
// directory marked by .wavetank-partial inside, holding pid, start time and
// target), and commit() renames it to TARGET (RENAME_NOREPLACE) or, to replace
// an existing result, swaps the two atomically (renameat2 RENAME_EXCHANGE) and
// then removes the old tree now at the partial path -- only the files its
// manifest names and the directories they leave empty -- so an interrupted
// replace never loses the old result. An uncommitted writer removes only its
// own partial. A run holding the lock removes every marked
// TARGET.partial-* left by a dead run of the same target and says so; an
// unmarked one is left in place and mentioned.
#pragma once
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace wavetank::io {

// A refused output path: the message names the path and the rule (exit 2).
class OutputRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kWrittenBy = "wavetank";            // meta.json "written_by"
inline constexpr const char* kPartialMarker = ".wavetank-partial";  // inside a run's partial directory
inline constexpr const char* kLockSuffix = ".wavetank-lock";
inline constexpr const char* kPartialInfix = ".partial-";         // TARGET.partial-<pid>-<random>

// What an existing target is, after the rules allowed writing there.
enum class Existing { none, wavetank, legacy };

// The path rules common to directories and files; returns the canonical
// (weakly_canonical, absolute) target or throws OutputRefused.
std::string resolve_target(const std::string& path, bool is_file);

// The directory rules: throws OutputRefused, or says what is there.
Existing check_output_dir(const std::string& path, bool force);

// Every non-directory entry under dir, relative with '/' separators, sorted
// (symlinks are listed, not followed).
std::vector<std::string> list_files(const std::string& dir);
// Entries under dir that the manifest does not account for: files not listed,
// anything that is not a regular file, directories holding no listed file.
std::vector<std::string> foreign_entries(const std::string& dir, const std::vector<std::string>& manifest);

// The exclusive lock on a target (TARGET.wavetank-lock); used by OutputDir and
// OutputFile, public for tests.
class TargetLock {
 public:
  // `target` canonical; `shown` is what messages call it.
  TargetLock(const std::string& target, const std::string& shown);
  TargetLock(TargetLock&& o) noexcept;
  TargetLock& operator=(TargetLock&&) = delete;
  TargetLock(const TargetLock&) = delete;
  ~TargetLock() { release(); }
  void release();  // unlinks the lock file and closes it (idempotent)
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

// A result directory written atomically under the rules above.
class OutputDir {
 public:
  // Checks the rules, takes the lock, removes stale partials, creates this
  // run's partial directory; throws OutputRefused.
  OutputDir(const std::string& path, bool force);
  OutputDir(OutputDir&& o) noexcept;
  OutputDir& operator=(OutputDir&&) = delete;
  OutputDir(const OutputDir&) = delete;
  ~OutputDir();  // uncommitted: removes this run's partial directory, nothing else

  const std::string& target() const { return target_; }   // canonical
  const std::string& shown() const { return shown_; }     // as the user gave it
  const std::string& partial() const { return partial_; }
  // partial()/rel, creating its parent directories; rel must stay inside.
  std::string path(const std::string& rel) const;
  // Stamps every meta.json (marker + manifest; the top one must exist),
  // removes the partial marker, re-checks the target and renames or swaps
  // the partial into place, then removes the old tree; releases the lock.
  void commit();
  bool committed() const { return committed_; }

 private:
  std::string shown_, target_, partial_;
  bool force_ = false;
  TargetLock lock_;
  bool committed_ = false, active_ = true;
};

// What kind of file an OutputFile writes, so that an existing one can be
// recognised as wavetank's (e.g. a PLY with "comment written by wavetank").
struct FileKind {
  std::string what;                                    // "a PLY file written by wavetank"
  std::function<bool(const std::string& path)> recognise;
};

// One output file, written to a temporary file beside it and renamed into
// place; replaces an existing file only with force and only if `kind`
// recognises it.
class OutputFile {
 public:
  OutputFile(const std::string& path, bool force, FileKind kind);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // uncommitted: removes the temporary file

  const std::string& temp_path() const { return temp_; }  // write here
  const std::string& target() const { return target_; }
  const std::string& shown() const { return shown_; }
  void commit();

 private:
  std::string shown_, target_, temp_;
  bool force_;
  FileKind kind_;
  TargetLock lock_;
  bool committed_ = false;
};

}  // namespace wavetank::io
