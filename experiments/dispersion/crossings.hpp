// Frequency of a sampled sinusoid q(t_n), t_n = n dt, from its zero
// crossings: Omega = pi (N - 1) / (t_N - t_1) over its N crossings, each
// located by the cubic through the 4 samples around it (timing error
// O((Omega dt)^5) instead of the O((Omega dt)^3) of linear interpolation).
// Used for the lattice's standing modes and the ocean synthesis's modes alike.
#pragma once
#include <cmath>

namespace wavetank::exp {

// Root in [0, 1] of the cubic through (-1, q0), (0, q1), (1, q2), (2, q3),
// q1 and q2 of opposite sign, by bisection.
inline double cubic_root(const double q[4]) {
  auto f = [&](double x) {
    return -q[0] * x * (x - 1) * (x - 2) / 6 + q[1] * (x + 1) * (x - 1) * (x - 2) / 2 -
           q[2] * (x + 1) * x * (x - 2) / 2 + q[3] * (x + 1) * x * (x - 1) / 6;
  };
  double lo = 0, hi = 1, x = 0.5;
  const bool rising = q[2] > q[1];
  for (int it = 0; it < 60; ++it) {  // bisection: robust, 60 halvings reach machine precision
    x = 0.5 * (lo + hi);
    if ((f(x) > 0) == rising) hi = x; else lo = x;
  }
  return x;
}

class ZeroCrossings {
 public:
  ZeroCrossings(double q0, double dt) : dt_(dt) { hist_[3] = q0; }
  // q at step st (time st dt), st = 1, 2, ... in order
  void push(long st, double q) {
    hist_[0] = hist_[1], hist_[1] = hist_[2], hist_[2] = hist_[3], hist_[3] = q;
    // the crossing between samples st-2 and st-1 (hist[1], hist[2])
    if (st >= 3 && (hist_[1] > 0) != (hist_[2] > 0)) {
      const double tc = (st - 2) * dt_ + dt_ * cubic_root(hist_);
      if (n_ == 0) t_first_ = tc;
      t_last_ = tc;
      ++n_;
    }
  }
  long count() const { return n_; }
  double omega() const { return n_ < 2 ? NAN : M_PI * static_cast<double>(n_ - 1) / (t_last_ - t_first_); }

 private:
  double dt_;
  double hist_[4] = {0, 0, 0, 0};  // q at steps st-3 .. st
  long n_ = 0;
  double t_first_ = NAN, t_last_ = NAN;
};

}  // namespace wavetank::exp
