// Partial names and stale partials (output_dir.hpp): each run writes into its
// own TARGET.partial-<pid>-<random>; a run holding the target's lock removes
// those a dead run of the same target left (a marked directory, or a
// temporary file its FileKind recognises) and says so; anything else named so
// is left in place and mentioned.
#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>
#include <string>

#include "io/output_dir.hpp"
#include "io/output_dir_detail.hpp"

namespace fs = std::filesystem;

namespace wavetank::io::detail {

namespace {

bool pid_alive(long pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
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

// Calls fn(entry, pid of its name or -1) for every entry beside
// `canon` named TARGET.partial-*: directories and temporary files alike.
template <class Fn>
void for_each_partial_name(const std::string& canon, Fn fn) {
  const fs::path target(canon);
  const std::string prefix = target.filename().string() + kPartialInfix;
  std::error_code ec;
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string fname = it->path().filename().string();
    if (fname.rfind(prefix, 0) != 0) continue;
    fn(*it, parse_partial_suffix(fname.substr(prefix.size())));
  }
}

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

}  // namespace

std::string random_hex() {
  std::random_device rd;
  const unsigned long long v = (static_cast<unsigned long long>(rd()) << 32) ^ rd() ^
                               static_cast<unsigned long long>(
                                   std::chrono::steady_clock::now().time_since_epoch().count());
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", v);
  return buf;
}

void remove_stale_partials(const std::string& canon) {
  for_each_partial_name(canon, [&](const fs::directory_entry& entry, long name_pid) {
    const std::string p = entry.path().string();
    std::error_code e2;
    const auto st = fs::symlink_status(entry.path(), e2);
    if (!fs::is_directory(st)) return;  // a temporary file of OutputFile, or not ours: not a partial directory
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
        unfinished_partial(entry.path(), marker)) {
      // a run killed between making its partial and writing the marker: nothing in it to lose
      fs::remove(marker, e2);
      if (fs::remove(entry.path(), e2) && !e2) {
        std::cerr << "wavetank: removed stale partial directory " << p << " left by pid " << name_pid
                  << " (killed before it was marked)\n";
        return;
      }
    }
    if (pid <= 0 || pid != name_pid || marked_target != canon) {
      std::cerr << "wavetank: left " << p << " in place: not marked as a wavetank partial directory of this target\n";
      return;
    }
    if (pid == static_cast<long>(::getpid()) || pid_alive(pid)) {
      std::cerr << "wavetank: left partial directory " << p << " in place: its run (pid " << pid
                << ") is still alive\n";
      return;
    }
    fs::remove_all(entry.path(), e2);
    if (e2)
      std::cerr << "wavetank: could not remove stale partial directory " << p << ": " << e2.message() << "\n";
    else
      std::cerr << "wavetank: removed stale partial directory " << p << " left by pid " << pid << "\n";
  });
}

void remove_stale_temp_files(const std::string& canon, const FileKind& kind) {
  for_each_partial_name(canon, [&](const fs::directory_entry& entry, long pid) {
    std::error_code e2;
    if (!fs::is_regular_file(fs::symlink_status(entry.path(), e2))) return;
    const std::string p = entry.path().string();
    if (pid <= 0 || !kind.recognise(p)) {
      std::cerr << "wavetank: left " << p << " in place: not recognised as " << kind.what << "\n";
      return;
    }
    if (pid == static_cast<long>(::getpid()) || pid_alive(pid)) return;
    if (fs::remove(entry.path(), e2))
      std::cerr << "wavetank: removed stale partial file " << p << " left by pid " << pid << "\n";
  });
}

}  // namespace wavetank::io::detail
