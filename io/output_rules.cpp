// The output path rules and the directory and file rules of output_dir.hpp:
// what a target may be, whether an existing one is a wavetank result (its
// meta.json marker and manifest) and what in it wavetank did not write.
// Nothing here writes except make_parent; every refusal is an OutputRefused
// naming the path and the rule.
#include <pwd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "io/output_dir.hpp"
#include "io/output_dir_detail.hpp"

namespace fs = std::filesystem;

namespace wavetank::io {

namespace detail {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

namespace {

// "'shown' (resolves to canon)" when they differ, for every message.
std::string name(const std::string& shown, const std::string& canon) {
  if (canon.empty() || canon == shown) return quoted(shown);
  return quoted(shown) + " (resolves to " + canon + ")";
}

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

const char* type_word(const fs::file_status& st) {
  if (fs::is_symlink(st)) return "a symbolic link";
  if (fs::is_regular_file(st)) return "a file";
  if (fs::is_directory(st)) return "a directory";
  return "a special file";
}

}  // namespace

[[noreturn]] void refuse(const std::string& shown, const std::string& canon, const std::string& why) {
  throw OutputRefused(name(shown, canon) + " " + why);
}

std::string errno_text(int e) { return std::strerror(e); }

std::string read_small(const std::string& path, std::size_t limit) {
  std::ifstream f(path, std::ios::binary);
  std::string s(limit, '\0');
  f.read(s.data(), static_cast<std::streamsize>(limit));
  s.resize(static_cast<std::size_t>(f.gcount()));
  return s;
}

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

}  // namespace detail

using namespace detail;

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

}  // namespace wavetank::io
