#include "reference/dispersion.hpp"

namespace wavetank {

SpeedMinimum water_min_phase_speed(double depth, const WaterConstants& w, double kmin, double kmax) {
  // c(k) is unimodal on (0, inf) for deep water and for d > sqrt(3 sigma /
  // (rho g)) (above the Bond-number threshold); golden section on log k.
  const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = std::log(kmin), b = std::log(kmax);
  auto f = [&](double lk) { return water_phase_speed(std::exp(lk), depth, w); };
  double x1 = b - gr * (b - a), x2 = a + gr * (b - a);
  double f1 = f(x1), f2 = f(x2);
  while (b - a > 1e-12) {
    if (f1 < f2) {
      b = x2; x2 = x1; f2 = f1; x1 = b - gr * (b - a); f1 = f(x1);
    } else {
      a = x1; x1 = x2; f1 = f2; x2 = a + gr * (b - a); f2 = f(x2);
    }
  }
  const double k = std::exp(0.5 * (a + b));
  return {k, water_phase_speed(k, depth, w)};
}

}  // namespace wavetank
