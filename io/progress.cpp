#include "io/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "io/interrupt.hpp"

namespace wavetank::io {

namespace {

using Clock = std::chrono::steady_clock;

struct State {
  bool on = false;
  std::string label;
  const void* run = nullptr;
  Clock::time_point start, last;
  double t0 = 0, t_last = 0;
  long steps0 = 0, steps_last = 0;
  bool shown = false;
  double after_s = 0.5;  // WAVETANK_PROGRESS_AFTER: the first line after this long
};
State& state() {
  static State s;
  return s;
}

std::string duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s > 99 * 3600.0) return "--";
  const long v = std::lround(s);
  if (v >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", v / 3600, v / 60 % 60);
  else if (v >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", v / 60, v % 60);
  else std::snprintf(buf, sizeof buf, "%lds", v);
  return buf;
}

void erase() {
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
}

}  // namespace

void enable_progress(const std::string& label, bool quiet) {
  const char* term = std::getenv("TERM");
  State& s = state();
  s.label = label;
  s.on = !quiet && ::isatty(STDERR_FILENO) == 1 && !(term && std::strcmp(term, "dumb") == 0);
  if (const char* after = std::getenv("WAVETANK_PROGRESS_AFTER")) {
    char* end = nullptr;
    const double v = std::strtod(after, &end);
    if (end != after && std::isfinite(v) && v >= 0) s.after_s = v;
  }
}

bool progress_enabled() { return state().on; }

std::string progress_line(const std::string& label, const RunProgress& p, double elapsed, double t0,
                          long steps_done) {
  const double frac = p.t_end > t0 ? std::clamp((p.t - t0) / (p.t_end - t0), 0.0, 1.0) : 1.0;
  const double rate = elapsed > 0 ? steps_done / elapsed : 0;
  const double eta = frac > 0 ? elapsed * (1 - frac) / frac : INFINITY;
  char buf[256];
  std::snprintf(buf, sizeof buf, "[%s] step %ld, t = %.6g of %.6g (%.1f%%), %.3g steps/s, ETA %s", label.c_str(),
                p.steps, p.t, p.t_end, 100 * frac, rate, duration(eta).c_str());
  return buf;
}

void run_progress(const void* run, const RunProgress& p) {
  throw_if_interrupted();
  State& s = state();
  if (!s.on) return;
  const auto now = Clock::now();
  if (run != s.run || p.steps < s.steps_last || p.t < s.t_last) {  // a new run
    s.run = run;
    s.start = s.last = now;
    s.t0 = p.t;
    s.steps0 = p.steps;
  }
  s.t_last = p.t;
  s.steps_last = p.steps;
  if (p.done) {
    if (s.shown) erase();
    s.shown = false;
    s.run = nullptr;
    return;
  }
  const double elapsed = std::chrono::duration<double>(now - s.start).count();
  if (elapsed < s.after_s || (s.shown && std::chrono::duration<double>(now - s.last).count() < 0.25)) return;
  s.last = now;
  std::fprintf(stderr, "\r\033[K%s", progress_line(s.label, p, elapsed, s.t0, p.steps - s.steps0).c_str());
  std::fflush(stderr);
  s.shown = true;
}

}  // namespace wavetank::io
