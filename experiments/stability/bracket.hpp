// The dt_max search of the stability experiment, independent of any bound:
// a coarse geometric scan upwards from dt_lo finds the first step that is not
// stable, then bisection in log dt narrows [last stable, first not stable] to
// a relative width `rel`. The result is the bracket itself: the threshold is
// known to lie in [lo, hi] and nowhere more precisely, so hi / lo - 1 is the
// precision reported beside it, and what stopped the method at hi is kept.
#pragma once
#include <cmath>
#include <functional>
#include <string>

namespace wavetank::stability {

// What stopped a trial (the reason kind reported at the bracket's top).
enum class Stop {
  none,            // stable: the trial completed
  non_finite,      // a non-finite state (or an overflowed energy / momentum)
  energy_growth,   // the instability detector's growth bound
  solver_failure,  // Newton / linear solver / library failure (not instability)
  search_limit,    // stable at the top of the search range: no instability found
  refused,         // the scene or the method refused the setting before running
};

inline const char* to_string(Stop s) {
  switch (s) {
    case Stop::none: return "none";
    case Stop::non_finite: return "non_finite_state";
    case Stop::energy_growth: return "energy_growth";
    case Stop::solver_failure: return "solver_failure";
    case Stop::search_limit: return "search_limit_reached";
    case Stop::refused: return "refused";
  }
  return "?";
}

struct Trial {
  Stop stop = Stop::none;  // none = stable
  std::string message;
  bool stable() const { return stop == Stop::none; }
};

struct Bracket {
  double lo = 0;        // the largest dt found stable (0: none, the smallest dt already failed)
  double hi = INFINITY; // the smallest dt found not stable (infinite: none up to the search limit)
  Stop at_hi = Stop::search_limit;
  std::string message;  // the trial's message at hi
  int trials = 0;
  // Relative width hi / lo - 1: the precision of dt_max = lo. Infinite when
  // either end is open.
  double rel_width() const { return lo > 0 && std::isfinite(hi) ? hi / lo - 1 : INFINITY; }
};

// `trial(dt)` runs one trial. The scan visits dt_lo * factor^k up to dt_limit
// (inclusive); the first failing point and the one before it bracket the
// threshold, which bisection in log dt narrows until hi / lo <= 1 + rel.
// A failure at dt_lo leaves lo = 0 (hi = dt_lo); no failure up to dt_limit
// leaves hi infinite, lo = dt_limit and at_hi = search_limit.
inline Bracket find_bracket(const std::function<Trial(double)>& trial, double dt_lo, double dt_limit, double factor,
                            double rel) {
  Bracket b;
  auto run = [&](double dt) {
    ++b.trials;
    return trial(dt);
  };
  double prev = 0;
  for (double dt = dt_lo;; dt *= factor) {
    // the last point is the limit itself (a scan point within 1e-9 of it counts as it)
    const bool last = dt >= dt_limit * (1 - 1e-9);
    if (last) dt = dt_limit;
    const Trial t = run(dt);
    if (!t.stable()) {
      b.lo = prev;
      b.hi = dt;
      b.at_hi = t.stop;
      b.message = t.message;
      break;
    }
    prev = dt;
    if (last) {
      b.lo = dt_limit;
      return b;
    }
  }
  if (b.lo <= 0) return b;
  while (b.hi / b.lo > 1 + rel) {
    const double mid = std::sqrt(b.lo * b.hi);
    const Trial t = run(mid);
    if (t.stable()) {
      b.lo = mid;
    } else {
      b.hi = mid;
      b.at_hi = t.stop;
      b.message = t.message;
    }
  }
  return b;
}

}  // namespace wavetank::stability
