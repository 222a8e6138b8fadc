// An exactly solvable problem for convergence orders: the pre-tensioned
// periodic lattice (s < 1, docs/theory.md s.2) in the height model, started from
// two plane-wave modes at rest at tiny amplitude. Per mode
//   m q'' + gamma q' + m omega^2 q = 0,
//   omega^2 = (2 c (1-s) / m) (4 - Cx - Cy - 2 Cx Cy),
// solved in closed form (under-damped). The model is nonlinear (geometric
// stiffening), but its relative nonlinear correction is O((A/h)^2 s/(1-s))
// ~ 1e-15 at A = 1e-8 h: that is the error floor of this "exact" solution
// (with round-off, ~1e-14 of A), and errors judged against it stay above 1e-13 A.
#pragma once
#include <cmath>
#include <numbers>

#include "models/second_order_model.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank::test {

struct LinearModeProblem {
  static constexpr int n = 8;
  static constexpr double amp = 1e-8;
  static constexpr double c = 7.0, m = 4.0, s = 0.9, gamma = 0.4;
  struct Mode {
    int p, q;
    double weight;
  };
  static constexpr Mode modes[2] = {{1, 0, 1.0}, {2, 1, 0.5}};

  static Scene scene(double gamma_ = gamma) {
    return scene_from("[grid]\nnx = 8\nny = 8\n[model]\nkind = \"height\"\ns = 0.9\nc = 7.0\nm = 4.0\n"
                      "gamma = " + std::to_string(gamma_) +
                      "\n[boundary]\nkind = \"periodic\"\n[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n"
                      "[time]\nt_end = 10.0\n");
  }
  static double kx(const Mode& md) { return 2 * std::numbers::pi * md.p / n; }
  static double ky(const Mode& md) { return 2 * std::numbers::pi * md.q / n; }
  static double omega2(const Mode& md) {
    const double Cx = std::cos(kx(md)), Cy = std::cos(ky(md));
    return 2 * c * (1 - s) / m * (4 - Cx - Cy - 2 * Cx * Cy);
  }
  static double shape(const Mode& md, int k) {
    const int i = k % n, j = k / n;
    return std::cos(kx(md) * i + ky(md) * j);
  }
  // exact displacement and velocity of node k at time t (started at rest)
  static void exact(double t, int k, double& z, double& w, double gamma_ = gamma) {
    z = w = 0;
    const double beta = gamma_ / (2 * m);
    for (const auto& md : modes) {
      const double A = amp * md.weight * shape(md, k);
      const double wd = std::sqrt(omega2(md) - beta * beta);
      const double B = beta * A / wd;
      const double e = std::exp(-beta * t), C = std::cos(wd * t), S = std::sin(wd * t);
      z += e * (A * C + B * S);
      w += e * ((-beta * A + wd * B) * C + (-beta * B - wd * A) * S);
    }
  }
  template <class T>
  static void initial(T* y) {
    const int N = n * n;
    for (int k = 0; k < N; ++k) {
      double z, w;
      exact(0.0, k, z, w);
      y[k] = static_cast<T>(z);
      y[N + k] = static_cast<T>(w);
    }
  }
  // max |z - z_exact| / amp at time t
  template <class T>
  static double error(const T* y, double t, double gamma_ = gamma) {
    double e = 0;
    for (int k = 0; k < n * n; ++k) {
      double z, w;
      exact(t, k, z, w, gamma_);
      e = std::max(e, std::abs(double(y[k]) - z));
    }
    return e / amp;
  }
};

}  // namespace wavetank::test
