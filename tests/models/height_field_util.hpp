// Helpers of the height-field model tests: velocity Verlet on a model's
// accel(), the measured angular frequency of a node's oscillation, and the
// Gershgorin bound on the highest angular frequency of a linear model.
#pragma once
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "models/second_order_model.hpp"

namespace wavetank::test {

// Velocity Verlet (kick-drift-kick) on y = [x; v]; calls each(step) after
// every step (and once with 0 before the first).
template <class T>
void verlet(const SecondOrderModel<T>& m, std::vector<T>& x, std::vector<T>& v, double dt, long steps,
            const std::function<void(long)>& each) {
  std::vector<T> a(x.size());
  m.accel(0, x.data(), v.data(), a.data());
  each(0);
  for (long s = 1; s <= steps; ++s) {
    for (std::size_t d = 0; d < x.size(); ++d) {
      v[d] += T(0.5 * dt) * a[d];
      x[d] += T(dt) * v[d];
    }
    m.accel(s * dt, x.data(), v.data(), a.data());
    for (std::size_t d = 0; d < x.size(); ++d) v[d] += T(0.5 * dt) * a[d];
    m.project(s * dt, x.data(), v.data());
    each(s);
  }
}

// The angular frequency of samples z(s dt) of a cosine from its downward /
// upward zero crossings (linear interpolation between steps): pi over the
// mean spacing of the crossings from the first to the last.
inline double crossing_omega(const std::vector<double>& z, double dt) {
  std::vector<double> tc;
  for (std::size_t s = 1; s < z.size(); ++s)
    if ((z[s - 1] > 0) != (z[s] > 0)) tc.push_back(dt * (double(s - 1) + z[s - 1] / (z[s - 1] - z[s])));
  if (tc.size() < 2) return 0;
  return std::numbers::pi * double(tc.size() - 1) / (tc.back() - tc.front());
}

// Velocity Verlet's angular frequency for a mode of angular frequency w:
// cos(w_h dt) = 1 - (w dt)^2 / 2 (the exact discrete harmonic oscillator).
inline double verlet_omega(double w, double dt) { return std::acos(1 - 0.5 * w * w * dt * dt) / dt; }

// An upper bound of the largest angular frequency of a linear model: the
// largest absolute row sum of its d a / d x (Gershgorin), square-rooted.
template <class T>
double omega_max_bound(const SecondOrderModel<T>& m) {
  std::vector<T> x(m.ndof(), T(0));
  Eigen::SparseMatrix<double> J;
  m.accel_jacobian(x.data(), J);
  Eigen::SparseMatrix<double, Eigen::RowMajor> R = J;
  double rmax = 0;
  for (int r = 0; r < R.outerSize(); ++r) {
    double s = 0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(R, r); it; ++it) s += std::abs(it.value());
    rmax = std::max(rmax, s);
  }
  return std::sqrt(rmax);
}

// Velocity Verlet keeps, for each normal mode of a linear model, the
// modified energy v^2 / 2 + w^2 x^2 (1 - (w dt)^2 / 4) / 2 exactly, so the
// plain energy E stays within [1, 1 / (1 - q)] of the modified one, q =
// (w_max dt)^2 / 4: |E(t) / E(0) - 1| <= q / (1 - q).
inline double verlet_energy_bound(double w_max, double dt) {
  const double q = 0.25 * w_max * w_max * dt * dt;
  return q / (1 - q);
}

}  // namespace wavetank::test
