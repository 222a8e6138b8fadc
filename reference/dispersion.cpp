#include "reference/dispersion.hpp"

namespace wavetank {

void LatticeDispersion::group_velocity(double kx, double ky, double& vx, double& vy) const {
  const double w = omega(kx, ky);
  if (w <= 0) {  // k -> 0 limit along the direction of k
    const double kn = std::hypot(kx, ky);
    vx = kn > 0 ? c0() * kx / kn : c0();
    vy = kn > 0 ? c0() * ky / kn : 0;
    return;
  }
  const double cx = std::cos(kx * h), cy = std::cos(ky * h), sx = std::sin(kx * h), sy = std::sin(ky * h);
  const double dwx = (k_side * 2 * sx + k_diag * 4 * sx * cy) * h / m;  // d omega2 / d kx
  const double dwy = (k_side * 2 * sy + k_diag * 4 * cx * sy) * h / m;
  vx = dwx / (2 * w);
  vy = dwy / (2 * w);
}

double LatticeDispersion::max_group_speed_along(double ex, double ey, double kmax_h, int samples) const {
  double best = 0;
  for (int q = 1; q <= samples; ++q) {
    const double kn = kmax_h * q / samples / h;
    double vx, vy;
    group_velocity(kn * ex, kn * ey, vx, vy);
    best = std::max(best, std::hypot(vx, vy));
  }
  return std::max(best, c0());  // the k -> 0 limit is c0
}

double LatticeDispersion::max_group_speed(int samples) const {
  double best = c0();
  for (int a = -samples; a <= samples; ++a)
    for (int b = 0; b <= samples; ++b) {
      double vx, vy;
      group_velocity(M_PI * a / samples / h, M_PI * b / samples / h, vx, vy);
      best = std::max(best, std::hypot(vx, vy));
    }
  return best;
}

LatticeDispersion lattice_dispersion(const ModelParams& p) {
  LatticeDispersion L;
  L.h = p.h;
  L.m = p.m;
  L.k_side = p.c * (1 - p.s);
  L.k_diag = p.diagonals ? p.c * (1 - p.s) : 0.0;
  return L;
}

double equivalent_s(const ModelParams& p, double c0) {
  const double springs = p.diagonals ? 3.0 : 1.0;
  return 1 - c0 * c0 * p.m / (springs * p.c * p.h * p.h);
}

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
