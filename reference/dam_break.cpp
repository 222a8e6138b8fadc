#include "reference/dam_break.hpp"

#include <cmath>
#include <stdexcept>

namespace wavetank {

namespace {
// Rankine-Hugoniot: the velocity behind a shock of depth h into still water of depth hr
double shock_velocity(double g, double h, double hr) { return (h - hr) * std::sqrt(0.5 * g * (h + hr) / (h * hr)); }
}  // namespace

double DamBreak::h_middle() const {
  if (!(h_left > 0) || h_right < 0 || h_right >= h_left)
    throw std::invalid_argument("dam break: needs h_left > h_right >= 0");
  if (h_right == 0) return 0;
  const double cl = std::sqrt(g * h_left);
  // f(h) = 2 (cl - sqrt(g h)) - shock_velocity(h) falls from 2 (cl - cr) > 0
  // at h_right to < 0 at h_left: one root, bracketed
  double lo = h_right, hi = h_left;
  for (int it = 0; it < 200 && lo < hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const double f = 2 * (cl - std::sqrt(g * mid)) - shock_velocity(g, mid, h_right);
    (f > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double DamBreak::u_middle() const {
  const double hm = h_middle();
  return 2 * (std::sqrt(g * h_left) - std::sqrt(g * hm));
}

double DamBreak::shock_speed() const {
  const double hm = h_middle();
  if (h_right == 0) return 2 * std::sqrt(g * h_left);
  return hm * u_middle() / (hm - h_right);
}

DamBreak::State DamBreak::at(double x, double t) const {
  if (t <= 0) return {x < x0 ? h_left : h_right, 0.0};
  const double cl = std::sqrt(g * h_left), xi = (x - x0) / t;
  const double hm = h_middle(), um = u_middle(), s = shock_speed();
  const double tail = h_right == 0 ? s : um - std::sqrt(g * hm);  // where the rarefaction ends
  if (xi <= -cl) return {h_left, 0.0};
  if (xi < tail) {
    const double c = (2 * cl - xi) / 3;  // sqrt(g h) inside the fan, where u - c = xi
    return {c * c / g, 2 * (xi + cl) / 3};
  }
  if (xi < s) return {hm, um};
  return {h_right, 0.0};
}

}  // namespace wavetank
