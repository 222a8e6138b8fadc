// SIGINT, SIGTERM and SIGHUP during a run that writes output: the first one
// only sets a flag; the run notices it at its next step segment (the
// driver's progress hook, io/progress.hpp), series row or snapshot
// (ResultWriter) or commit (OutputDir), throws Interrupted, and unwinds: the
// run's partial directory and lock are removed, nothing appears at the
// target, and the program exits 128 + the signal number. A second signal of
// the same kind kills at once (the default action: then the partial
// directory stays, marked, and the next run of the target removes it), and
// so does a watchdog kGraceSeconds after the first, should the run not
// look in time (inside one very long step segment or library call).
#pragma once
#include <stdexcept>
#include <string>

namespace wavetank::io {

inline constexpr unsigned kGraceSeconds = 5;

class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int sig);
  int signal() const { return sig_; }
  int exit_status() const { return 128 + sig_; }

 private:
  int sig_;
};

// Installs the handlers (once; OutputDir and OutputFile do it when opened).
void install_interrupt_handlers();
// The signal received, 0 when none.
int interrupt_signal();
// Throws Interrupted when a signal was received.
void throw_if_interrupted();

}  // namespace wavetank::io
