// Writing a result directory or file (output_dir.hpp): the rules are
// checked (output_rules.cpp) and the lock taken (output_lock.cpp) before
// anything is created; the run writes into its own marked partial
// (output_partials.cpp names it and clears dead runs' ones), and commit()
// stamps the manifests and renames or atomically swaps the partial into
// place, then removes only what the old result's manifest names. The
// invariant of all four files: never delete or replace what wavetank did not
// write.
#include "io/output_dir.hpp"

#include "io/interrupt.hpp"
#include "io/output_dir_detail.hpp"
#include "io/provenance.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>  // renameat2, RENAME_EXCHANGE, RENAME_NOREPLACE (g++ defines _GNU_SOURCE)
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <utility>

namespace fs = std::filesystem;

namespace wavetank::io {

using namespace detail;

namespace {

// Removes what the manifest names under `dir`, then the directories left
// empty; anything else stays and is reported.
void remove_owned_tree(const fs::path& dir, const std::vector<std::string>& manifest) {
  for (const auto& rel : manifest) {
    // every folder on the way must be a real folder inside `dir`: never
    // follow a symlink out of the tree
    bool inside = true;
    fs::path at = dir;
    const fs::path r(rel);
    for (auto part = r.begin(); part != r.end() && std::next(part) != r.end(); ++part) {
      at /= *part;
      std::error_code ec;
      if (!fs::is_directory(fs::symlink_status(at, ec))) inside = false;
    }
    if (!inside) continue;
    const fs::path p = dir / rel;
    std::error_code ec;
    const auto st = fs::symlink_status(p, ec);
    if (!ec && fs::is_regular_file(st)) fs::remove(p, ec);
  }
  std::vector<fs::path> dirs;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, fs::directory_options::none, ec), end; !ec && it != end;
       it.increment(ec))
    if (it->is_directory(ec) && !it->is_symlink(ec)) dirs.push_back(it->path());
  std::sort(dirs.begin(), dirs.end(), [](const fs::path& a, const fs::path& b) {
    return std::distance(a.begin(), a.end()) > std::distance(b.begin(), b.end());
  });
  dirs.push_back(dir);
  for (const auto& d : dirs) ::rmdir(d.c_str());
  if (fs::exists(fs::symlink_status(dir, ec)))
    std::cerr << "wavetank: left " << dir.string()
              << " in place: it still holds files wavetank did not write (the old result's own files are gone)\n";
}

// Writes `text` to a new file (O_EXCL); throws on failure.
void write_new_file(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw std::runtime_error("cannot create " + path + ": " + errno_text(errno));
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  ::close(fd);
  if (!ok) throw std::runtime_error("cannot write " + path);
}

// rename(from, to) only if `to` does not exist (RENAME_NOREPLACE, or a
// check-then-rename where the filesystem lacks it). false: `to` exists.
bool rename_noreplace(const std::string& from, const std::string& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return true;
  if (errno == EEXIST || errno == ENOTEMPTY) return false;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw std::runtime_error("cannot rename " + from + " to " + to + ": " + errno_text(errno));
  struct stat st {};
  if (::lstat(to.c_str(), &st) == 0) return false;
  if (::rename(from.c_str(), to.c_str()) != 0)
    throw std::runtime_error("cannot rename " + from + " to " + to + ": " + errno_text(errno));
  return true;
}

// Swaps two existing paths atomically (RENAME_EXCHANGE; where the filesystem
// lacks it, two renames through `aside`, undone if the second fails).
void swap_paths(const std::string& a, const std::string& b) {
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw std::runtime_error("cannot exchange " + a + " and " + b + ": " + errno_text(errno));
  const std::string aside = a + "-exchange";
  if (::rename(b.c_str(), aside.c_str()) != 0)
    throw std::runtime_error("cannot move " + b + " aside: " + errno_text(errno));
  if (::rename(a.c_str(), b.c_str()) != 0) {
    const int e = errno;
    ::rename(aside.c_str(), b.c_str());
    throw std::runtime_error("cannot rename " + a + " to " + b + ": " + errno_text(e));
  }
  if (::rename(aside.c_str(), a.c_str()) != 0)
    throw std::runtime_error("cannot move the old " + b + " from " + aside + " to " + a + ": " + errno_text(errno));
}

// Writes "written_by" and the manifest into every meta.json under root
// (each one lists the files under its own directory); the top one must exist.
void stamp_meta(const fs::path& root) {
  std::vector<fs::path> metas;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(root, fs::directory_options::none, ec), end; !ec && it != end;
       it.increment(ec))
    if (it->path().filename() == "meta.json" && it->is_regular_file(ec) && !it->is_symlink(ec))
      metas.push_back(it->path());
  if (ec) throw std::runtime_error("cannot list " + root.string() + ": " + ec.message());
  if (std::find(metas.begin(), metas.end(), root / "meta.json") == metas.end())
    throw std::logic_error("commit: " + root.string() + " has no meta.json (every wavetank result has one)");
  for (const auto& mp : metas) {
    nlohmann::json j;
    {
      std::ifstream f(mp);
      j = nlohmann::json::parse(f);
    }
    if (!j.is_object()) throw std::logic_error(mp.string() + " is not a JSON object");
    std::vector<std::string> files = list_files(mp.parent_path().string());
    if (mp.parent_path() == root) files.erase(std::remove(files.begin(), files.end(), kPartialMarker), files.end());
    j["written_by"] = kWrittenBy;
    j["files"] = files;
    std::ofstream f(mp, std::ios::trunc);
    f << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    if (!f) throw std::runtime_error("cannot write " + mp.string());
  }
}

}  // namespace

// ---- OutputDir ---------------------------------------------------------------

namespace {
// The rules before anything is created; then the parent directory.
std::string prepare_dir(const std::string& path, bool force) {
  // from here SIGINT/SIGTERM unwind: no lock or partial is ever left by them (interrupt.hpp)
  install_interrupt_handlers();
  const std::string canon = resolve_target(path, false);
  inspect_dir(path, canon, force);
  make_parent(path, canon);
  return canon;
}
}  // namespace

OutputDir::OutputDir(const std::string& path, bool force)
    : shown_(path), target_(prepare_dir(path, force)), force_(force), lock_(target_, shown_) {
  inspect_dir(shown_, target_, force_);  // again, under the lock: a run may have committed in between
  remove_stale_partials(target_);
  for (int attempt = 0;; ++attempt) {
    partial_ = target_ + kPartialInfix + std::to_string(::getpid()) + "-" + random_hex();
    if (::mkdir(partial_.c_str(), 0755) == 0) break;
    if (errno != EEXIST || attempt > 10)
      refuse(shown_, target_, "cannot create the partial directory " + partial_ + ": " + errno_text(errno));
  }
  try {
    write_new_file(partial_ + "/" + kPartialMarker,
                   "pid " + std::to_string(::getpid()) + "\nstarted " + utc_now_iso() + "\ntarget " + target_ + "\n");
  } catch (...) {
    std::error_code ec;
    fs::remove_all(partial_, ec);  // our own, just made
    throw;
  }
}

OutputDir::OutputDir(OutputDir&& o) noexcept
    : shown_(std::move(o.shown_)),
      target_(std::move(o.target_)),
      partial_(std::move(o.partial_)),
      force_(o.force_),
      lock_(std::move(o.lock_)),
      committed_(o.committed_),
      active_(std::exchange(o.active_, false)) {}

OutputDir::~OutputDir() {
  if (!active_) return;
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(partial_, ec);  // this run's own directory (unique name), nothing else
  }
  lock_.release();
}

std::string OutputDir::path(const std::string& rel) const {
  if (!safe_relative(rel)) throw std::logic_error("output path '" + rel + "' leaves the result directory");
  const fs::path p = fs::path(partial_) / rel;
  fs::create_directories(p.parent_path());
  return p.string();
}

void OutputDir::commit() {
  if (!active_ || committed_) throw std::logic_error("OutputDir::commit: " + target_ + " already committed");
  throw_if_interrupted();  // an interrupted run never commits
  stamp_meta(partial_);
  fs::remove(fs::path(partial_) / kPartialMarker);
  const Existing there = inspect_dir(shown_, target_, force_);  // may have changed while we ran
  if (there == Existing::none) {
    if (!rename_noreplace(partial_, target_))
      refuse(shown_, target_, "appeared while this run was writing; nothing replaced");
    committed_ = true;
    lock_.release();
    return;
  }
  swap_paths(partial_, target_);  // the new result is in place; the old one is at partial_
  committed_ = true;
  const Meta old = read_meta(partial_);
  if (there == Existing::wavetank) {
    const auto foreign = old.manifest_ok ? foreign_entries(partial_, old.files)
                                         : std::vector<std::string>{"meta.json (manifest gone)"};
    if (!foreign.empty()) {  // a file was added in the instant between the check and the swap
      swap_paths(partial_, target_);
      committed_ = false;
      refuse(shown_, target_,
             "was given " + quoted(foreign.front()) + " while this run was writing; the old result is left as it "
                                                     "was and nothing was replaced");
    }
    remove_owned_tree(partial_, old.files);
  } else {
    std::error_code ec;
    fs::remove_all(partial_, ec);  // legacy result, replaced with --force
    if (ec) std::cerr << "wavetank: could not remove the old result at " << partial_ << ": " << ec.message() << "\n";
  }
  lock_.release();
}

// ---- OutputFile --------------------------------------------------------------

namespace {
std::string prepare_file(const std::string& path, bool force, const FileKind& kind) {
  install_interrupt_handlers();
  const std::string canon = resolve_target(path, true);
  inspect_file(path, canon, force, kind);
  make_parent(path, canon);
  return canon;
}
}  // namespace

OutputFile::OutputFile(const std::string& path, bool force, FileKind kind)
    : shown_(path), target_(prepare_file(path, force, kind)), force_(force), kind_(std::move(kind)),
      lock_(target_, shown_) {
  inspect_file(shown_, target_, force_, kind_);
  remove_stale_temp_files(target_, kind_);
  for (int attempt = 0;; ++attempt) {
    temp_ = target_ + kPartialInfix + std::to_string(::getpid()) + "-" + random_hex();
    const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd >= 0) {
      ::close(fd);
      break;
    }
    if (errno != EEXIST || attempt > 10)
      refuse(shown_, target_, "cannot create the temporary file " + temp_ + ": " + errno_text(errno));
  }
}

OutputFile::~OutputFile() {
  if (!committed_) ::unlink(temp_.c_str());
}

void OutputFile::commit() {
  if (committed_) throw std::logic_error("OutputFile::commit: " + target_ + " already committed");
  throw_if_interrupted();
  const Existing there = inspect_file(shown_, target_, force_, kind_);
  if (there == Existing::none) {
    if (!rename_noreplace(temp_, target_))
      refuse(shown_, target_, "appeared while this run was writing; nothing replaced");
  } else if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    throw std::runtime_error("cannot rename " + temp_ + " to " + target_ + ": " + errno_text(errno));
  }
  committed_ = true;
  lock_.release();
}

}  // namespace wavetank::io
