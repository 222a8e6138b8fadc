// Exact solutions of the 1-D shallow-water dam break over a flat bottom
// (docs/theory.md s.12): still water of depth h_left for x < x0 and h_right
// for x > x0 at t = 0, released at once.
//   Ritter (1892), dry bed h_right = 0: a rarefaction from x0 - c t to the
//     dry front x0 + 2 c t, c = sqrt(g h_left):
//       h = (2 c - xi)^2 / (9 g), u = 2 (xi + c) / 3,   xi = (x - x0) / t.
//   Stoker (1957), wet bed 0 < h_right < h_left: the same rarefaction down to
//     an intermediate state (h_m, u_m), then a shock of speed s into the
//     still water. h_m solves the rarefaction's Riemann invariant
//     u_m + 2 c_m = 2 c together with the shock's Rankine-Hugoniot relation
//     u_m = (h_m - h_r) sqrt(g (h_m + h_r) / (2 h_m h_r)) (bisection, to the
//     last bit), and s = h_m u_m / (h_m - h_r).
#pragma once

namespace wavetank {

struct DamBreak {
  double g = 9.81;
  double h_left = 1, h_right = 0;  // h_right = 0: Ritter
  double x0 = 0;

  struct State {
    double h, u;
  };
  // the solution at (x, t); t <= 0: the initial state
  State at(double x, double t) const;

  // Stoker's intermediate state and shock speed (h_right > 0), or for
  // Ritter (h_right = 0) h_m = 0, u_m = s = 2 sqrt(g h_left), the front.
  double h_middle() const;
  double u_middle() const;
  double shock_speed() const;
};

}  // namespace wavetank
