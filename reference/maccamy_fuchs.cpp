#include "reference/maccamy_fuchs.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace wavetank {

namespace {

// J_m, Y_m and their derivatives for m >= 0 (J_m' = (J_{m-1} - J_{m+1}) / 2,
// J_{-1} = -J_1, the same for Y). Y_m(x) of large m and small x overflows: the
// caller drops such terms (see scattered()).
struct Bessel {
  double J, Y, dJ, dY;
};
double jn(int n, double x) { return n >= 0 ? gsl_sf_bessel_Jn(n, x) : (n % 2 ? -1.0 : 1.0) * gsl_sf_bessel_Jn(-n, x); }
double yn(int n, double x) {
  gsl_sf_result r;
  const int m = n >= 0 ? n : -n;
  if (gsl_sf_bessel_Yn_e(m, x, &r) != GSL_SUCCESS) return -std::numeric_limits<double>::infinity();
  return (n < 0 && m % 2 ? -1.0 : 1.0) * r.val;
}
Bessel bessel(int m, double x) {
  return {jn(m, x), yn(m, x), 0.5 * (jn(m - 1, x) - jn(m + 1, x)), 0.5 * (yn(m - 1, x) - yn(m + 1, x))};
}

// The reflection coefficient J_m'(ka) / H_m'(ka) of mode m; 0 where Y_m'(ka)
// overflows (then |J_m' / H_m'| < 1e-300 |J_m'|, below any term kept).
std::complex<double> coefficient(int m, double ka) {
  const Bessel b = bessel(m, ka);
  if (!std::isfinite(b.dY)) return 0.0;
  return b.dJ / std::complex<double>(b.dJ, b.dY);
}

void check_args(double k, double a, const char* who) {
  if (!(k > 0) || !(a > 0)) throw std::invalid_argument(std::string(who) + ": needs k > 0 and a > 0");
}

}  // namespace

int maccamy_fuchs_terms(double kr) {
  return static_cast<int>(std::ceil(kr + 12 * std::cbrt(kr))) + 10;
}

std::complex<double> maccamy_fuchs_eta(double k, double a, double r, double theta, int terms) {
  check_args(k, a, "maccamy_fuchs_eta");
  if (!(r >= a)) throw std::invalid_argument("maccamy_fuchs_eta: needs r >= a");
  gsl_set_error_handler_off();
  const double ka = k * a, kr = k * r;
  const int M = terms > 0 ? terms : maccamy_fuchs_terms(kr);
  const std::complex<double> I(0, 1);
  std::complex<double> sum = 0, im = 1;  // im = i^m
  for (int m = 0; m < M; ++m) {
    const std::complex<double> c = coefficient(m, ka);
    const double J = jn(m, kr);
    // the scattered part only where its coefficient is non-zero: Y_m(kr) may
    // overflow exactly where c underflows
    const std::complex<double> scat = c == 0.0 ? 0.0 : c * std::complex<double>(J, yn(m, kr));
    sum += (m == 0 ? 1.0 : 2.0) * im * (J - scat) * std::cos(m * theta);
    im *= I;
  }
  return sum;
}

std::complex<double> maccamy_fuchs_eta_xy(double k, double a, double x, double y, double cx, double cy) {
  const double r = std::hypot(x - cx, y - cy);
  if (r < a) return {std::nan(""), std::nan("")};
  return maccamy_fuchs_eta(k, a, r, std::atan2(y - cy, x - cx));
}

std::complex<double> maccamy_fuchs_far_field(double k, double a, double theta) {
  check_args(k, a, "maccamy_fuchs_far_field");
  gsl_set_error_handler_off();
  const double ka = k * a;
  std::complex<double> f = 0;
  // J_m'(ka) / H_m'(ka) ~ (ka / 2)^(2m) / m!^2 for m > ka: the same rule as the series at r = a
  for (int m = 0; m < maccamy_fuchs_terms(ka); ++m) f -= (m == 0 ? 1.0 : 2.0) * coefficient(m, ka) * std::cos(m * theta);
  return f;
}

}  // namespace wavetank
