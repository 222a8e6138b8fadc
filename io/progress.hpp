// Progress of a run on a terminal: one line on stderr, redrawn at most four
// times a second while a run lasts longer than half a second (or
// $WAVETANK_PROGRESS_AFTER seconds), erased when it ends: steps, simulated
// time of t_end, steps per second, ETA. On when
// stderr is a terminal (and TERM is not "dumb") unless the program was
// given --quiet; never in a pipe, a file or a test.
//
// The driver (run/driver.cpp) reports through run_progress as it advances;
// the same call is where a run notices SIGINT/SIGTERM (io/interrupt.hpp).
#pragma once
#include <string>

namespace wavetank::io {

struct RunProgress {
  double t = 0, t_end = 0;
  long steps = 0;
  bool done = false;
};

// `run` identifies the run (the driver), so a new run restarts the rate and
// the ETA. Throws Interrupted after a signal.
void run_progress(const void* run, const RunProgress& p);
// label: what the line starts with ("simulate", an experiment's name).
void enable_progress(const std::string& label, bool quiet);
bool progress_enabled();
// The line for a run at `p`, `elapsed_s` seconds and `steps_done` steps
// after it started (for tests).
std::string progress_line(const std::string& label, const RunProgress& p, double elapsed_s, double t0,
                          long steps_done);

}  // namespace wavetank::io
