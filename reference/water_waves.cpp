#include "reference/water_waves.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wavetank {

double water_wavenumber(double omega, double depth, const WaterConstants& w) {
  if (!(omega > 0) || !(depth > 0)) throw std::invalid_argument("water_wavenumber: omega and depth must be > 0");
  // bracket: omega(k) increases with k; start from the shallow and deep guesses
  double lo = 0, hi = std::max(omega * omega / w.g, omega / std::sqrt(w.g * depth));
  while (water_omega(hi, depth, w) < omega) hi *= 2;
  double k = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {  // safeguarded Newton: bisect when a step leaves the bracket
    const double f = water_omega(k, depth, w) - omega;
    if (f > 0) hi = k;
    else lo = k;
    const double df = water_group_speed(k, depth, w);
    double next = k - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - k) <= 1e-15 * k) return next;
    k = next;
  }
  return k;
}

double seiche_omega(int m, int n, double Lx, double Ly, double depth, const WaterConstants& w) {
  const double k = std::numbers::pi * std::hypot(m / Lx, n / Ly);
  return water_omega(k, depth, w);
}

double shoaling_coefficient(double omega, double d0, double d, const WaterConstants& w) {
  return std::sqrt(water_group_speed(water_wavenumber(omega, d0, w), d0, w) /
                   water_group_speed(water_wavenumber(omega, d, w), d, w));
}

}  // namespace wavetank
