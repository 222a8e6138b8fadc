// TargetLock (output_dir.hpp): TARGET.wavetank-lock beside the target, held
// with flock(LOCK_EX | LOCK_NB) for the whole run (the kernel drops it when
// the process dies), holding the writer's pid, unlinked on release only while
// it is still the file this run locked.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <string>
#include <utility>

#include "io/output_dir.hpp"
#include "io/output_dir_detail.hpp"

namespace wavetank::io {

using namespace detail;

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

}  // namespace wavetank::io
