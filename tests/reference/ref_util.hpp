// Helpers for the reference tests: small pre-tensioned scenes, the model's
// exact linear operator J = d a / d x at x = 0, and initial states built from
// the scene's disturbances the way the driver applies them.
#pragma once
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "models/second_order_model.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank::test {

// Height-model scene, all nodes vertical-only, two overlapping disturbances.
inline std::string lattice_toml(const std::string& boundary, double gamma, double amp = 0.01, int nx = 12,
                                int ny = 10) {
  return "[grid]\nnx = " + std::to_string(nx) + "\nny = " + std::to_string(ny) +
         "\nh = 1.0\n[model]\nkind = \"height\"\nm = 4.0\nc = 7.0\ns = 0.8\ngamma = " + std::to_string(gamma) +
         "\n[boundary]\nkind = \"" + boundary +
         "\"\n[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n[time]\ndt = 0.4\nt_end = 8.0\n"
         "[[disturbance]]\nkind = \"velocity\"\ncenter = [5.0, 4.0]\nradius = 1.5\namplitude = " +
         std::to_string(amp) + "\n[[disturbance]]\nkind = \"position\"\ncenter = [7.0, 6.0]\nradius = 1.0\namplitude = " +
         std::to_string(2 * amp) + "\n[record]\nsnapshots = [0.0, 2.0, 4.0, 8.0]\n";
}

inline Eigen::SparseMatrix<double> linear_operator(const SecondOrderModel<double>& model) {
  std::vector<double> x0(model.ndof(), 0.0);
  Eigen::SparseMatrix<double> J;
  model.accel_jacobian(x0.data(), J);
  return J;
}

// Initial (x, v) of the t = 0 disturbances, constraints imposed (driver order).
inline void initial_state(const SecondOrderModel<double>& model, std::vector<double>& x, std::vector<double>& v) {
  x.assign(model.ndof(), 0.0);
  v.assign(model.ndof(), 0.0);
  for (std::size_t q = 0; q < model.forcing().impulses.size(); ++q) model.apply_impulse(q, x.data(), v.data());
  model.project(0.0, x.data(), v.data());
}

inline double max_abs(const std::vector<double>& a) {
  double m = 0;
  for (double e : a) m = std::max(m, std::abs(e));
  return m;
}
inline double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

}  // namespace wavetank::test
