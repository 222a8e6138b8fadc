// Helpers for the reference tests: small pre-tensioned scenes, the model's
// exact linear operator J = d a / d x at x = 0, initial states built from
// the scene's disturbances the way the driver applies them, and a small-step
// RK4 of that operator (the independent solution the lattice references are
// checked against).
#pragma once
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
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

// RK4 of y' = [v; J x - g v] with the model's own sparse J and its own
// damping rate g per degree of freedom (gamma/m on free nodes, half-cell
// edges included), from the scene's t = 0 disturbances.
class OperatorRK4 {
 public:
  explicit OperatorRK4(const SecondOrderModel<double>& model) : J_(linear_operator(model)) {
    std::vector<double> x, v;
    initial_state(model, x, v);
    const int n = static_cast<int>(model.ndof());
    g_.resize(n);
    for (int k = 0; k < n; ++k) g_[k] = model.damping_rate(static_cast<std::size_t>(k));
    X_ = Eigen::Map<Eigen::VectorXd>(x.data(), n);
    V_ = Eigen::Map<Eigen::VectorXd>(v.data(), n);
  }
  // Steps of dt until round(t_out / dt) steps have been taken since t = 0.
  void advance_to(double t_out, double dt) {
    auto f = [&](const Eigen::VectorXd& xx, const Eigen::VectorXd& vv) {
      return std::pair<Eigen::VectorXd, Eigen::VectorXd>{vv, J_ * xx - g_.cwiseProduct(vv)};
    };
    for (const long n_steps = std::lround(t_out / dt); step_ < n_steps; ++step_) {
      const auto k1 = f(X_, V_);
      const auto k2 = f(X_ + 0.5 * dt * k1.first, V_ + 0.5 * dt * k1.second);
      const auto k3 = f(X_ + 0.5 * dt * k2.first, V_ + 0.5 * dt * k2.second);
      const auto k4 = f(X_ + dt * k3.first, V_ + dt * k3.second);
      X_ += dt / 6 * (k1.first + 2 * k2.first + 2 * k3.first + k4.first);
      V_ += dt / 6 * (k1.second + 2 * k2.second + 2 * k3.second + k4.second);
    }
  }
  std::vector<double> x() const { return {X_.data(), X_.data() + X_.size()}; }
  std::vector<double> v() const { return {V_.data(), V_.data() + V_.size()}; }
  int size() const { return static_cast<int>(X_.size()); }

 private:
  Eigen::SparseMatrix<double> J_;
  Eigen::VectorXd g_, X_, V_;
  long step_ = 0;
};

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
