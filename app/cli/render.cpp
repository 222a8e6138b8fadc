// `wavetank render RESULT --mp4 OUT.mp4`: every snapshot of a result drawn
// off-screen with the OSMesa renderer (app/render/offscreen.hpp: the paper's
// full triangulation, diffuse shading from the normals, the live viewer's
// camera) and encoded to H.264 by Debian's ffmpeg, run as a child process
// with the frames piped to it as raw RGB (no temporary frame files). OUT goes
// through io::OutputFile: ffmpeg writes the temporary file beside it, which
// is renamed into place when ffmpeg succeeds and removed otherwise; an
// existing OUT is replaced only with --force and only when it carries the
// comment wavetank gives its videos.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>

#include "app/cli/commands.hpp"
#include "app/cli/result_surface.hpp"
#include "app/render/offscreen.hpp"
#include "io/interrupt.hpp"
#include "surface/shading.hpp"

extern char** environ;

namespace wavetank {

namespace {

constexpr const char* kComment = "written by wavetank";

// The comment ffmpeg stores in the file's metadata (-movflags +faststart
// puts the moov box, which holds it, at the front).
bool is_wavetank_mp4(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string head(16u << 20, '\0');
  f.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(f.gcount()));
  return head.size() > 8 && head.compare(4, 4, "ftyp") == 0 && head.find(kComment) != std::string::npos;
}

bool on_path(const std::string& exe) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t a = 0; a <= dirs.size();) {
    const std::size_t b = std::min(dirs.find(':', a), dirs.size());
    const std::string d = b > a ? dirs.substr(a, b - a) : ".";
    if (::access((d + "/" + exe).c_str(), X_OK) == 0) return true;
    a = b + 1;
  }
  return false;
}

// ffmpeg reading raw RGB frames on its stdin. Destroyed unfinished (an
// error, an interrupt), it is stopped and reaped, never left running.
class Encoder {
 public:
  Encoder(const RenderArgs& a, const std::string& out) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot create a pipe for ffmpeg");
    const std::string size = std::to_string(a.width) + "x" + std::to_string(a.height);
    std::vector<std::string> args{"ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                  "-pix_fmt", "rgb24", "-s", size, "-framerate", std::to_string(a.fps), "-i", "-",
                                  "-an", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
                                  "-metadata", std::string("comment=") + kComment, "-f", "mp4", out};
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[0], 0);
    // ffmpeg gets SIGPIPE back at its default (we ignore it while writing frames)
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t dflt;
    sigemptyset(&dflt);
    sigaddset(&dflt, SIGPIPE);
    posix_spawnattr_setsigdefault(&attr, &dflt);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
    const int rc = ::posix_spawnp(&pid_, "ffmpeg", &fa, &attr, argv.data(), environ);
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&fa);
    ::close(fds[0]);
    if (rc != 0) {
      ::close(fds[1]);
      throw std::runtime_error(std::string("cannot start ffmpeg: ") + std::strerror(rc));
    }
    fd_ = fds[1];
  }
  ~Encoder() {
    if (fd_ >= 0) ::close(fd_);
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int st;
      ::waitpid(pid_, &st, 0);
    }
  }
  void frame(const Image& img) {
    const auto* p = img.rgb.data();
    for (std::size_t left = img.rgb.size(); left > 0;) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        io::throw_if_interrupted();  // a terminal's Ctrl-C stops ffmpeg too
        throw std::runtime_error("ffmpeg stopped reading frames (see its message above)");
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }
  // Closes ffmpeg's input and waits for it; false when it failed.
  bool finish() {
    ::close(fd_);
    fd_ = -1;
    int st = 0;
    while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return WIFEXITED(st) && WEXITSTATUS(st) == 0;
  }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
};

}  // namespace

int cmd_render(const RenderArgs& a) {
  // yuv420p, what players expect of H.264, halves both axes: even sizes only
  if (a.width < 16 || a.width > 7680 || a.height < 16 || a.height > 4320 || a.width % 2 || a.height % 2) {
    std::cerr << "wavetank: render: --width " << a.width << " --height " << a.height
              << ": the frame must be even sizes in 16..7680 x 16..4320\n";
    return 2;
  }
  if (a.fps < 1 || a.fps > 240) {
    std::cerr << "wavetank: render: --fps " << a.fps << " is not in 1..240\n";
    return 2;
  }
  if (!on_path("ffmpeg")) {
    std::cerr << "wavetank: render: ffmpeg is not on PATH (Debian: apt-get install ffmpeg); nothing written\n";
    return 2;
  }
  std::optional<io::OutputFile> file;
  if (!open_output_file(file, a.mp4, a.force, {"an MP4 video written by wavetank", is_wavetank_mp4})) return 2;
  return run_guarded([&] {
    const ResultSurface surf(a.result);  // refuses a result without snapshots
    const auto& p = surf.params();
    // the live viewer's framing (app/view/view.cpp): the grid's centre seen from the south-west, above
    const double cxm = 0.5 * (p.nx - 1) * p.h, cym = 0.5 * (p.ny - 1) * p.h, ext = std::max(p.nx, p.ny) * p.h;
    Camera cam;
    cam.target = {cxm, cym, 0};
    cam.eye = {cxm - 0.44 * ext, cym - 1.12 * ext, 0.8 * ext};
    OffscreenRenderer renderer(a.width, a.height);
    const TriMesh mesh = full_triangulation(p.nx, p.ny);
    // a frame written to a closed pipe must fail as an error, not kill the program
    struct sigaction ignore{}, old{};
    ignore.sa_handler = SIG_IGN;
    ::sigaction(SIGPIPE, &ignore, &old);
    struct Restore {
      struct sigaction* old;
      ~Restore() { ::sigaction(SIGPIPE, old, nullptr); }
    } restore{&old};
    Encoder enc(a, file->temp_path());
    for (std::size_t k = 0; k < surf.frames(); ++k) {
      io::throw_if_interrupted();
      const auto pos = surf.positions(k);
      const auto rgb = diffuse_colours(surf.normals(k, pos).data(), surf.nodes());
      enc.frame(renderer.render(mesh, pos.data(), rgb.data(), cam, DrawOptions{}));
    }
    if (!enc.finish()) throw std::runtime_error("ffmpeg failed (see its message above); nothing written");
    file->commit();
    std::cerr << "[render] " << surf.frames() << " snapshots of " << a.result << " at " << a.fps << " fps -> "
              << a.mp4 << "\n";
    return 0;
  });
}

}  // namespace wavetank
