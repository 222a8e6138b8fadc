#include "reference/water_waves.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>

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

std::complex<double> maccamy_fuchs_eta(double k, double a, double r, double theta) {
  if (!(k > 0) || !(a > 0) || r < a) throw std::invalid_argument("maccamy_fuchs_eta: needs k, a > 0 and r >= a");
  gsl_set_error_handler_off();
  const std::complex<double> I(0, 1);
  std::complex<double> sum = 0, im = 1;  // im = i^m
  const double ka = k * a, kr = k * r;
  for (int m = 0; m < 400; ++m) {
    // J_m'(x) = (J_{m-1}(x) - J_{m+1}(x)) / 2 (J_{-1} = -J_1), the same for Y
    auto Jn = [](int n, double x) { return n >= 0 ? gsl_sf_bessel_Jn(n, x) : (n % 2 ? -1.0 : 1.0) * gsl_sf_bessel_Jn(-n, x); };
    auto Yn = [](int n, double x) { return n >= 0 ? gsl_sf_bessel_Yn(n, x) : (n % 2 ? -1.0 : 1.0) * gsl_sf_bessel_Yn(-n, x); };
    const double dJ = 0.5 * (Jn(m - 1, ka) - Jn(m + 1, ka));
    const double dY = 0.5 * (Yn(m - 1, ka) - Yn(m + 1, ka));
    const std::complex<double> dH(dJ, dY), H(Jn(m, kr), Yn(m, kr));
    const std::complex<double> term =
        (m == 0 ? 1.0 : 2.0) * im * (Jn(m, kr) - dJ / dH * H) * std::cos(m * theta);
    sum += term;
    if (m > kr + 10 && std::abs(term) < 1e-15 * std::abs(sum)) break;
    im *= I;
  }
  return sum;
}

}  // namespace wavetank
