// Output paths and atomic, exclusive, non-destructive writing (output_dir.hpp).
// One file on purpose (over the ~400-line guide): the path rules, the lock,
// the marked partials, the commit by rename/exchange and the manifests are
// one protocol whose invariants (never delete what wavetank did not write)
// are easier to audit read together than split across files.
#include "io/output_dir.hpp"

#include "io/interrupt.hpp"

#include <fcntl.h>
#include <pwd.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>  // renameat2, RENAME_EXCHANGE, RENAME_NOREPLACE (g++ defines _GNU_SOURCE)
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <utility>

namespace fs = std::filesystem;

namespace wavetank::io {

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// "'shown' (resolves to canon)" when they differ, for every message.
std::string name(const std::string& shown, const std::string& canon) {
  if (canon.empty() || canon == shown) return quoted(shown);
  return quoted(shown) + " (resolves to " + canon + ")";
}

[[noreturn]] void refuse(const std::string& shown, const std::string& canon, const std::string& why) {
  throw OutputRefused(name(shown, canon) + " " + why);
}

std::string errno_text(int e) { return std::strerror(e); }

// true when `a` is a proper ancestor of `b` (both canonical, absolute).
bool is_ancestor(const fs::path& a, const fs::path& b) {
  auto ia = a.begin(), ib = b.begin();
  for (; ia != a.end(); ++ia, ++ib) {
    if (ib == b.end() || *ia != *ib) return false;
  }
  return ib != b.end();
}

fs::path canonical_or_empty(const std::string& p) {
  if (p.empty()) return {};
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::path{} : c;
}

std::vector<fs::path> home_folders() {
  std::vector<fs::path> out;
  if (const char* h = std::getenv("HOME")) {
    const fs::path c = canonical_or_empty(h);
    if (!c.empty()) out.push_back(c);
  }
  std::vector<char> buf(16384);
  struct passwd pw {};
  struct passwd* res = nullptr;
  if (getpwuid_r(getuid(), &pw, buf.data(), buf.size(), &res) == 0 && res && res->pw_dir) {
    const fs::path c = canonical_or_empty(res->pw_dir);
    if (!c.empty()) out.push_back(c);
  }
  return out;
}

bool pid_alive(long pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

std::string random_hex() {
  std::random_device rd;
  const unsigned long long v = (static_cast<unsigned long long>(rd()) << 32) ^ rd() ^
                               static_cast<unsigned long long>(
                                   std::chrono::steady_clock::now().time_since_epoch().count());
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", v);
  return buf;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// Is `suffix` "<digits>-<16 hex digits>" (the part after TARGET.partial-)?
// Returns the pid or -1.
long parse_partial_suffix(const std::string& suffix) {
  const auto dash = suffix.find('-');
  if (dash == std::string::npos || dash == 0 || suffix.size() - dash - 1 != 16) return -1;
  for (std::size_t k = 0; k < dash; ++k)
    if (!std::isdigit(static_cast<unsigned char>(suffix[k]))) return -1;
  for (std::size_t k = dash + 1; k < suffix.size(); ++k)
    if (!std::isxdigit(static_cast<unsigned char>(suffix[k]))) return -1;
  try {
    return std::stol(suffix.substr(0, dash));
  } catch (...) {
    return -1;
  }
}

struct Meta {
  bool readable = false;  // a regular meta.json holding a JSON object
  bool marked = false;    // "written_by": "wavetank"
  bool manifest_ok = false;
  bool legacy = false;    // provenance.git_revision, no marker
  std::vector<std::string> files;
  std::string problem;
};

bool safe_relative(const std::string& r) {
  if (r.empty() || r.front() == '/') return false;
  for (const auto& part : fs::path(r))
    if (part == ".." || part == ".") return false;
  return true;
}

Meta read_meta(const fs::path& dir) {
  Meta m;
  const fs::path p = dir / "meta.json";
  std::error_code ec;
  const auto st = fs::symlink_status(p, ec);
  if (ec || !fs::exists(st)) {
    m.problem = "has no meta.json";
    return m;
  }
  if (!fs::is_regular_file(st)) {
    m.problem = "has a meta.json that is not a regular file";
    return m;
  }
  nlohmann::json j;
  try {
    std::ifstream f(p);
    j = nlohmann::json::parse(f);
  } catch (const std::exception&) {
    m.problem = "has a meta.json that is not valid JSON";
    return m;
  }
  if (!j.is_object()) {
    m.problem = "has a meta.json that is not a JSON object";
    return m;
  }
  m.readable = true;
  const auto wb = j.find("written_by");
  if (wb != j.end() && wb->is_string() && wb->get<std::string>() == kWrittenBy) {
    m.marked = true;
    const auto fl = j.find("files");
    if (fl == j.end() || !fl->is_array()) {
      m.problem = "has a meta.json marked as wavetank's but without a \"files\" manifest";
      return m;
    }
    for (const auto& e : *fl) {
      if (!e.is_string() || !safe_relative(e.get<std::string>())) {
        m.problem = "has a meta.json whose \"files\" manifest is malformed";
        return m;
      }
      m.files.push_back(e.get<std::string>());
    }
    m.manifest_ok = true;
    return m;
  }
  if (wb == j.end()) {
    const auto pv = j.find("provenance");
    if (pv != j.end() && pv->is_object()) {
      const auto gr = pv->find("git_revision");
      if (gr != pv->end() && gr->is_string()) {
        m.legacy = true;
        return m;
      }
    }
  }
  m.problem = "has a meta.json that wavetank did not write (no \"written_by\": \"wavetank\")";
  return m;
}

const char* type_word(const fs::file_status& st) {
  if (fs::is_symlink(st)) return "a symbolic link";
  if (fs::is_regular_file(st)) return "a file";
  if (fs::is_directory(st)) return "a directory";
  return "a special file";
}

// The directory rules on an existing or absent canonical target.
Existing inspect_dir(const std::string& shown, const std::string& canon, bool force) {
  std::error_code ec;
  const auto st = fs::symlink_status(canon, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) refuse(shown, canon, "cannot be inspected: " + ec.message());
  if (!fs::exists(st)) return Existing::none;
  if (!fs::is_directory(st))
    refuse(shown, canon,
           std::string("exists and is ") + type_word(st) +
               ", not a wavetank result directory; wavetank never replaces what it did not write");
  const Meta m = read_meta(canon);
  if (m.legacy) {
    if (!force)
      refuse(shown, canon,
             "is an existing wavetank result (written before result manifests); pass --force to replace it");
    return Existing::legacy;
  }
  if (!m.marked || !m.manifest_ok) {
    if (!m.readable && fs::is_empty(canon, ec))
      refuse(shown, canon, "exists and is an empty directory, not a wavetank result directory; remove it or "
                           "choose a new path");
    refuse(shown, canon, "exists and is not a wavetank result directory: it " + m.problem +
                             "; wavetank never replaces what it did not write");
  }
  const auto foreign = foreign_entries(canon, m.files);
  if (!foreign.empty())
    refuse(shown, canon,
           "is a wavetank result but holds " + quoted(foreign.front()) +
               (foreign.size() > 1 ? " (and " + std::to_string(foreign.size() - 1) + " more)" : std::string()) +
               ", which wavetank did not write (not in its meta.json manifest); refused even with --force: move "
               "it away first");
  if (!force) refuse(shown, canon, "is an existing wavetank result; pass --force to replace it");
  return Existing::wavetank;
}

// Creates the target's parent directories (after the rules allowed the target).
void make_parent(const std::string& shown, const std::string& canon) {
  std::error_code ec;
  fs::create_directories(fs::path(canon).parent_path(), ec);
  if (ec) refuse(shown, canon, "cannot create its parent directory: " + ec.message());
}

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

std::string read_small(const std::string& path, std::size_t limit = 4096) {
  std::ifstream f(path, std::ios::binary);
  std::string s(limit, '\0');
  f.read(s.data(), static_cast<std::streamsize>(limit));
  s.resize(static_cast<std::size_t>(f.gcount()));
  return s;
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

// Removes marked partials of `canon` left by dead runs; mentions the others.
// A partial directory as a killed run leaves it before its marker is
// complete: empty, or holding only a marker file without its last line.
bool unfinished_partial(const fs::path& dir, const std::string& marker) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename() != kPartialMarker) return false;
  if (ec) return false;
  const auto mst = fs::symlink_status(marker, ec);
  if (!fs::exists(mst)) return true;
  if (!fs::is_regular_file(mst) || fs::file_size(marker, ec) > 4096 || ec) return false;
  return read_small(marker).find("\ntarget ") == std::string::npos;
}

void remove_stale_partials(const std::string& canon) {
  const fs::path target(canon);
  const std::string prefix = target.filename().string() + kPartialInfix;
  std::error_code ec;
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string fname = it->path().filename().string();
    if (fname.rfind(prefix, 0) != 0) continue;
    const std::string p = it->path().string();
    std::error_code e2;
    const auto st = fs::symlink_status(it->path(), e2);
    if (!fs::is_directory(st)) continue;  // a temporary file of OutputFile, or not ours: not a partial directory
    const long name_pid = parse_partial_suffix(fname.substr(prefix.size()));
    const std::string marker = p + "/" + kPartialMarker;
    const auto mst = fs::symlink_status(marker, e2);
    long pid = -1;
    std::string marked_target;
    if (name_pid > 0 && fs::is_regular_file(mst)) {
      std::istringstream in(read_small(marker));
      std::string line;
      while (std::getline(in, line)) {
        if (line.rfind("pid ", 0) == 0) pid = std::atol(line.c_str() + 4);
        if (line.rfind("target ", 0) == 0) marked_target = line.substr(7);
      }
    }
    if (marked_target.empty() && name_pid > 0 && name_pid != static_cast<long>(::getpid()) && !pid_alive(name_pid) &&
        unfinished_partial(it->path(), marker)) {
      // a run killed between making its partial and writing the marker: nothing in it to lose
      fs::remove(marker, e2);
      if (fs::remove(it->path(), e2) && !e2) {
        std::cerr << "wavetank: removed stale partial directory " << p << " left by pid " << name_pid
                  << " (killed before it was marked)\n";
        continue;
      }
    }
    if (pid <= 0 || pid != name_pid || marked_target != canon) {
      std::cerr << "wavetank: left " << p << " in place: not marked as a wavetank partial directory of this target\n";
      continue;
    }
    if (pid == static_cast<long>(::getpid()) || pid_alive(pid)) {
      std::cerr << "wavetank: left partial directory " << p << " in place: its run (pid " << pid
                << ") is still alive\n";
      continue;
    }
    fs::remove_all(it->path(), e2);
    if (e2)
      std::cerr << "wavetank: could not remove stale partial directory " << p << ": " << e2.message() << "\n";
    else
      std::cerr << "wavetank: removed stale partial directory " << p << " left by pid " << pid << "\n";
  }
}

// Removes temporary files of `canon` (TARGET.partial-<pid>-<random>) left by
// dead runs when `kind` recognises them; mentions the others.
void remove_stale_temp_files(const std::string& canon, const FileKind& kind) {
  const fs::path target(canon);
  const std::string prefix = target.filename().string() + kPartialInfix;
  std::error_code ec;
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string fname = it->path().filename().string();
    if (fname.rfind(prefix, 0) != 0) continue;
    std::error_code e2;
    if (!fs::is_regular_file(fs::symlink_status(it->path(), e2))) continue;
    const long pid = parse_partial_suffix(fname.substr(prefix.size()));
    const std::string p = it->path().string();
    if (pid <= 0 || !kind.recognise(p)) {
      std::cerr << "wavetank: left " << p << " in place: not recognised as " << kind.what << "\n";
      continue;
    }
    if (pid == static_cast<long>(::getpid()) || pid_alive(pid)) continue;
    if (fs::remove(it->path(), e2))
      std::cerr << "wavetank: removed stale partial file " << p << " left by pid " << pid << "\n";
  }
}

Existing inspect_file(const std::string& shown, const std::string& canon, bool force, const FileKind& kind) {
  std::error_code ec;
  const auto st = fs::symlink_status(canon, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) refuse(shown, canon, "cannot be inspected: " + ec.message());
  if (!fs::exists(st)) return Existing::none;
  if (!fs::is_regular_file(st))
    refuse(shown, canon, std::string("exists and is ") + type_word(st) + ", not " + kind.what);
  if (!kind.recognise(canon))
    refuse(shown, canon, "exists and is not " + kind.what + "; wavetank never replaces what it did not write");
  if (!force) refuse(shown, canon, "exists (" + kind.what + "); pass --force to replace it");
  return Existing::wavetank;
}

}  // namespace

std::string resolve_target(const std::string& path, bool is_file) {
  if (path.empty()) throw OutputRefused("the output path is empty");
  std::string s = path;
  const bool trailing_slash = s.size() > 1 && s.back() == '/';
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  if (s == "/") refuse(path, "/", "is the filesystem root");
  const std::string last = fs::path(s).filename().string();
  if (s == ".") refuse(path, "", "is the current directory");
  if (s == "..") refuse(path, "", "is the parent of the current directory");
  if (last == "." || last == "..")
    refuse(path, "", "ends in '" + last + "', which names an existing directory by relation; give the result its own "
                     "new name");
  if (is_file && trailing_slash) refuse(path, "", "ends in '/', which names a directory; give a file name");
  std::error_code ec;
  const fs::path canon = fs::weakly_canonical(fs::absolute(s, ec), ec);
  if (ec || canon.empty()) refuse(path, "", "cannot be resolved: " + ec.message());
  const std::string c = canon.string();
  if (canon == canon.root_path()) refuse(path, c, "is the filesystem root");
  for (const auto& home : home_folders()) {
    if (canon == home) refuse(path, c, "is the home folder");
    if (is_ancestor(canon, home)) refuse(path, c, "contains the home folder " + home.string());
  }
  const fs::path cwd = canonical_or_empty(fs::current_path(ec).string());
  if (!cwd.empty()) {
    if (canon == cwd) refuse(path, c, "is the current directory");
    if (is_ancestor(canon, cwd)) refuse(path, c, "contains the current directory " + cwd.string());
  }
  return c;
}

Existing check_output_dir(const std::string& path, bool force) {
  const std::string canon = resolve_target(path, false);
  return inspect_dir(path, canon, force);
}

std::vector<std::string> list_files(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  const fs::path root(dir);
  for (fs::recursive_directory_iterator it(root, fs::directory_options::none, ec), end; !ec && it != end;
       it.increment(ec)) {
    std::error_code e2;
    if (fs::is_directory(it->symlink_status(e2))) continue;
    out.push_back(it->path().lexically_relative(root).generic_string());
  }
  if (ec) throw std::runtime_error("cannot list " + dir + ": " + ec.message());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> foreign_entries(const std::string& dir, const std::vector<std::string>& manifest) {
  const std::set<std::string> files(manifest.begin(), manifest.end());
  std::set<std::string> dirs;
  for (const auto& f : manifest)
    for (fs::path p = fs::path(f).parent_path(); !p.empty(); p = p.parent_path()) dirs.insert(p.generic_string());
  std::vector<std::string> out;
  std::error_code ec;
  const fs::path root(dir);
  fs::recursive_directory_iterator it(root, fs::directory_options::none, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string rel = it->path().lexically_relative(root).generic_string();
    std::error_code e2;
    const auto st = it->symlink_status(e2);
    if (fs::is_directory(st)) {
      if (!dirs.count(rel)) {
        out.push_back(rel + "/");
        it.disable_recursion_pending();
      }
    } else if (!fs::is_regular_file(st) || !files.count(rel)) {
      out.push_back(rel);
    }
  }
  std::sort(out.begin(), out.end());
  if (ec) out.push_back("(unreadable: " + ec.message() + ")");
  return out;
}

// ---- TargetLock --------------------------------------------------------------

TargetLock::TargetLock(const std::string& target, const std::string& shown) : path_(target + kLockSuffix) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) {
      const int e = errno;
      refuse(shown, target, "cannot be locked: cannot open " + path_ + ": " + errno_text(e));
    }
    struct stat fst {};
    if (::fstat(fd, &fst) != 0 || !S_ISREG(fst.st_mode)) {
      ::close(fd);
      refuse(shown, target, "cannot be locked: " + path_ + " is not a regular file");
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      std::string content = read_small(path_, 64);
      ::close(fd);
      if (e != EWOULDBLOCK) refuse(shown, target, "cannot be locked: " + path_ + ": " + errno_text(e));
      const long pid = std::atol(content.c_str());
      refuse(shown, target,
             "is being written by another wavetank run (pid " + (pid > 0 ? std::to_string(pid) : std::string("unknown")) +
                 "); wait for it to finish");
    }
    struct stat pst {};
    if (::stat(path_.c_str(), &pst) != 0 || pst.st_ino != fst.st_ino || pst.st_dev != fst.st_dev) {
      ::close(fd);  // the holder before us unlinked it between our open and flock: take the new one
      continue;
    }
    // An existing lock file must be one of ours (empty, or a pid line): a
    // user's file of that name is neither overwritten nor unlinked.
    const std::string content = read_small(path_, 64);
    bool ours = true;
    for (std::size_t k = 0; k < content.size(); ++k)
      if (!std::isdigit(static_cast<unsigned char>(content[k])) && !(content[k] == '\n' && k + 1 == content.size()))
        ours = false;
    if (!ours) {
      ::close(fd);
      refuse(shown, target, "cannot be locked: " + path_ + " is a file wavetank did not write");
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
      const int e = errno;
      ::unlink(path_.c_str());
      ::close(fd);
      refuse(shown, target, "cannot be locked: cannot write " + path_ + ": " + errno_text(e));
    }
    fd_ = fd;
    return;
  }
  refuse(shown, target, "cannot be locked: " + path_ + " keeps changing");
}

TargetLock::TargetLock(TargetLock&& o) noexcept : path_(std::move(o.path_)), fd_(std::exchange(o.fd_, -1)) {}

void TargetLock::release() {
  if (fd_ < 0) return;
  struct stat fst {}, pst {};
  if (::fstat(fd_, &fst) == 0 && ::stat(path_.c_str(), &pst) == 0 && pst.st_ino == fst.st_ino &&
      pst.st_dev == fst.st_dev)
    ::unlink(path_.c_str());  // still holding it: nobody can have taken it in between
  ::close(fd_);
  fd_ = -1;
}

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
                   "pid " + std::to_string(::getpid()) + "\nstarted " + utc_now() + "\ntarget " + target_ + "\n");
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
