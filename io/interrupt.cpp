#include "io/interrupt.hpp"

#include <csignal>
#include <cstring>
#include <mutex>

#include <unistd.h>

namespace wavetank::io {

namespace {

volatile std::sig_atomic_t g_signal = 0;

// The first signal sets the flag and arms the watchdog: a run stuck where it
// does not look (one very long step segment, a library call) still ends
// kGraceSeconds later, by the signal's default action. SA_RESETHAND: a
// second signal of the same kind kills at once.
extern "C" void on_signal(int sig) {
  if (!g_signal) {
    g_signal = sig;
    alarm(kGraceSeconds);
  }
}
extern "C" void on_watchdog(int) {
  std::signal(g_signal, SIG_DFL);  // both async-signal-safe
  std::raise(g_signal);
}

}  // namespace

Interrupted::Interrupted(int sig)
    : std::runtime_error(std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM"
                                                                                   : sig == SIGHUP  ? "SIGHUP"
                                                                                                    : "a signal")),
      sig_(sig) {}

void install_interrupt_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESETHAND | SA_RESTART;
    sigemptyset(&sa.sa_mask);
    struct sigaction wd = sa;
    wd.sa_handler = on_watchdog;
    struct sigaction old_alarm;
    if (sigaction(SIGALRM, nullptr, &old_alarm) == 0 && old_alarm.sa_handler == SIG_DFL) sigaction(SIGALRM, &wd, nullptr);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old;
      // a signal the caller ignores (nohup, a background job's SIGINT) stays ignored
      if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
      sigaction(sig, &sa, nullptr);
    }
  });
}

int interrupt_signal() { return g_signal; }

void throw_if_interrupted() {
  if (const int s = g_signal) throw Interrupted(s);
}

}  // namespace wavetank::io
