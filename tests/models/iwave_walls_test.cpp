// iWave with reflecting walls (models/iwave.hpp, models/iwave_spectral.hpp):
// a cosine mode of the tank is an eigenvector of the operator, with the
// eigenvalue of the model's own dispersion relation (exact water for the
// spectral form), through the whole model (mirrors, half-cell weights);
// a level lake feels one force everywhere; fast = clear with mirrors;
// energy, a symmetric Jacobian, refusals of walls without a basis.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "models/iwave.hpp"
#include "tests/models/height_field_util.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::scene_from;

std::string walled(int nx, int ny, const std::string& model, const std::string& boundary) {
  return "[grid]\nnx = " + std::to_string(nx) + "\nny = " + std::to_string(ny) +
         "\nh = 0.25\n[model]\nkind = \"iwave\"\ndispersion = \"finite_depth\"\n" + model +
         "\n[water]\ng = 9.81\n[bathymetry]\ndepth = 0.5\n[boundary]\n" + boundary + "\n";
}

// Node i's value of basis function p and its wavenumber, on an axis of n nodes.
double mode_value(IwaveAxis a, int n, int p, int i) {
  switch (a) {
    case IwaveAxis::periodic: return std::cos(2 * std::numbers::pi * p * i / n);
    case IwaveAxis::node_wall: return std::cos(std::numbers::pi * p * i / (n - 1));
    case IwaveAxis::face_wall: return std::cos(std::numbers::pi * p * (i + 0.5) / n);
  }
  return 0;
}

struct Case {
  std::string model, boundary;
};

const std::vector<Case>& wall_cases() {
  static const std::vector<Case> v = {
      {"operator = \"spectral\"", "kind = \"half_cell\""},
      {"operator = \"spectral\"", "kind = \"vertical\""},
      {"operator = \"spectral\"", "kind = \"half_cell\"\nwest = \"periodic\"\neast = \"periodic\""},
      {"operator = \"spectral\"", "kind = \"vertical\"\nsouth = \"half_cell\"\nnorth = \"half_cell\""},
      {"operator = \"kernel\"\nP = 6", "kind = \"half_cell\""},
      {"operator = \"kernel\"\nP = 6", "kind = \"vertical\""},
      {"operator = \"kernel\"\nP = 6", "kind = \"half_cell\"\nwest = \"vertical\""},
  };
  return v;
}

// a + omega^2 x over a cosine mode x (accel with v = 0, undamped), relative
// to omega_max^2 ||x||: zero but for rounding when x is an eigenvector.
double eigen_residual(const Scene& sc, int p, int q, double& omega) {
  IwaveModel<double> m(sc);
  const ModelParams& P = sc.params;
  IwaveAxis ax = IwaveAxis::periodic, ay = IwaveAxis::periodic;
  iwave_axis(P.edge(Side::west), P.edge(Side::east), ax);
  iwave_axis(P.edge(Side::south), P.edge(Side::north), ay);
  std::vector<double> x(m.nodes()), v(m.nodes(), 0.0), a(m.nodes());
  for (int j = 0; j < P.ny; ++j)
    for (int i = 0; i < P.nx; ++i) x[static_cast<std::size_t>(j * P.nx + i)] = mode_value(ax, P.nx, p, i) * mode_value(ay, P.ny, q, j);
  omega = require_model(sc).omega(sc, iwave_axis_k(ax, P.nx, P.h, p), iwave_axis_k(ay, P.ny, P.h, q));
  m.accel(0, x.data(), v.data(), a.data());
  double num = 0, den = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    num += std::pow(a[k] + omega * omega * x[k], 2);
    den += x[k] * x[k];
  }
  return std::sqrt(num / den);
}

TEST(IwaveWalls, ACosineModeIsAnEigenvectorWithTheModelsOmega) {
  // Rounding only: the spectral form passes two transforms of log2 N stages
  // (relative l2 error O(eps log2 N) each, spread over every mode and scaled
  // by up to g S_max); the kernel sums (2P + 1)^2 taps of total size
  // sum |taps| per node. A zero halo instead of the mirror misses by O(1)
  // at the walls.
  const double eps = std::numeric_limits<double>::epsilon();
  for (const auto& c : wall_cases()) {
    if (c.boundary.find("west = \"vertical\"") != std::string::npos) continue;  // mixed walls: no cosine basis
    const Scene sc = scene_from(walled(24, 19, c.model, c.boundary));
    IwaveModel<double> m(sc);
    double bound;
    if (m.op() == IwaveOperator::spectral) {
      const double smax = 9.81 * iwave_symbol(iwave_operator_spec(sc), std::numbers::pi * std::sqrt(2.0) / 0.25);
      bound = 5 * (2 * std::log2(24.0 * 19) + 1) * eps * smax;
    } else {
      double tsum = 0;
      for (double G : m.kernel().G) tsum += 9.81 * m.kernel().scale * std::abs(G);
      bound = 169 * eps * tsum;
    }
    for (const auto& [p, q] : {std::pair{0, 1}, std::pair{3, 2}, std::pair{1, 0}, std::pair{17, 11}}) {
      double omega;
      const double r = eigen_residual(sc, p, q, omega);
      EXPECT_LE(r, bound) << c.model << " | " << c.boundary << " mode " << p << "," << q;
      EXPECT_GT(omega, 0.0);
      if (m.op() == IwaveOperator::spectral) {  // the exact water relation of that wavenumber
        IwaveAxis ax, ay;
        ASSERT_TRUE(iwave_axis(sc.params.edge(Side::west), sc.params.edge(Side::east), ax));
        ASSERT_TRUE(iwave_axis(sc.params.edge(Side::south), sc.params.edge(Side::north), ay));
        const double k = std::hypot(iwave_axis_k(ax, 24, 0.25, p), iwave_axis_k(ay, 19, 0.25, q));
        EXPECT_NEAR(omega * omega, 9.81 * k * std::tanh(0.5 * k), 1e-12 * omega * omega);
      }
    }
  }
}

TEST(IwaveWalls, ACosineModeOscillatesAtItsOmegaUnderVerlet) {
  for (const auto& c : {wall_cases()[0], wall_cases()[1], wall_cases()[4]}) {
    const Scene sc = scene_from(walled(20, 20, c.model, c.boundary));
    IwaveModel<double> m(sc);
    IwaveAxis a;
    ASSERT_TRUE(iwave_axis(sc.params.edge(Side::west), sc.params.edge(Side::east), a));
    const int p = 2, q = 1;
    std::vector<double> x(m.nodes()), v(m.nodes(), 0.0), z;
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 20; ++i) x[static_cast<std::size_t>(j * 20 + i)] = mode_value(a, 20, p, i) * mode_value(a, 20, q, j);
    const double w = require_model(sc).omega(sc, iwave_axis_k(a, 20, 0.25, p), iwave_axis_k(a, 20, 0.25, q));
    const double dt = 2 * std::numbers::pi / w / 60;
    test::verlet<double>(m, x, v, dt, 60 * 20, [&](long) { z.push_back(x[0]); });  // x[0]: a corner, at the walls
    // the crossings' interpolation error over 20 periods sampled 60 times
    // each (as in the periodic dispersion test)
    EXPECT_NEAR(test::crossing_omega(z, dt) / test::verlet_omega(w, dt), 1.0, 2e-4) << c.model << " " << c.boundary;
  }
}

TEST(IwaveWalls, ALevelLakeFeelsOneForceEverywhere) {
  // The mirror keeps a level surface level up to the walls: exactly no
  // force in the spectral form (S(0) = 0; rounding as above), the truncated
  // kernel's S_P(0) (not 0: its tail) at every node alike.
  const double eps = std::numeric_limits<double>::epsilon(), level = 0.01;
  for (const auto& c : wall_cases()) {
    const Scene sc = scene_from(walled(17, 21, c.model, c.boundary));
    IwaveModel<double> m(sc);
    std::vector<double> x(m.nodes(), level), v(m.nodes(), 0.0), a(m.nodes());
    m.accel(0, x.data(), v.data(), a.data());
    double expect = 0, bound;
    if (m.op() == IwaveOperator::spectral) {
      const double smax = 9.81 * iwave_symbol(iwave_operator_spec(sc), std::numbers::pi * std::sqrt(2.0) / 0.25);
      bound = 5 * (2 * std::log2(17.0 * 21) + 1) * eps * smax * level;
    } else {
      double tsum = 0;
      for (double G : m.kernel().G) tsum += 9.81 * m.kernel().scale * std::abs(G);
      expect = -9.81 * kernel_symbol(m.kernel(), 0.25, 0, 0) * level;
      bound = 169 * eps * tsum * level;
    }
    for (std::size_t k = 0; k < a.size(); ++k)
      ASSERT_NEAR(a[k], expect, bound) << c.model << " | " << c.boundary << " node " << k;
  }
}

TEST(IwaveWalls, FastConvolutionEqualsTheClearOneWithMirrors) {
  const std::string island = "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [2.0, 3.0]\nradius = 0.7\n";
  for (const std::string b : {"kind = \"half_cell\"", "kind = \"vertical\"", "kind = \"half_cell\"\neast = \"vertical\"",
                              "kind = \"vertical\"\nsouth = \"periodic\"\nnorth = \"periodic\""})
    for (const auto& [n, P] : {std::pair{23, 6}, std::pair{7, 12}}) {  // 7 nodes, P = 12: mirrored again and again
      const Scene sc = scene_from(walled(n, n + 2, "P = " + std::to_string(P), b + "\n" + (n > 10 ? island : "")));
      IwaveModel<double> m(sc);
      auto z = test::random_vector<double>(m.nodes(), 1.0, 3);
      std::vector<double> f1(m.nodes()), f2(m.nodes());
      m.fast_spring_forces(z.data(), f1.data());
      m.reference_spring_forces(z.data(), f2.data());
      double tsum = 0;  // the two orders of (2P + 1)^2 products, as in the periodic test
      for (double G : m.kernel().G) tsum += 9.81 * m.kernel().scale * std::abs(G);
      const double bound = (2 * P + 1) * (2 * P + 1) * std::numeric_limits<double>::epsilon() * tsum;
      for (std::size_t k = 0; k < m.nodes(); ++k) ASSERT_LE(std::abs(f1[k] - f2[k]), bound) << b << " node " << k;
    }
}

TEST(IwaveWalls, JacobianIsSymmetricAndUndampedEnergyIsConserved) {
  const std::string island = "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [3.0, 2.0]\nradius = 0.6\n";
  const std::string bump = "[[disturbance]]\nkind = \"position\"\ncenter = [1.0, 2.5]\nradius = 0.5\namplitude = 0.01\n";
  // P = 32: a kernel whose symbol stays positive (see the periodic energy
  // test), so Verlet's bound of a positive operator applies
  for (const auto& c : {wall_cases()[0], wall_cases()[1], wall_cases()[3], Case{"operator = \"kernel\"\nP = 32",
                                                                               "kind = \"half_cell\""}}) {
    const Scene sc = scene_from(walled(20, 22, c.model, c.boundary + "\n" + island + bump));
    auto m = make_second_order_model<double>(sc);
    std::vector<Eigen::Triplet<double>> trip;
    std::vector<double> x0(m->ndof(), 0.0);
    m->spring_jacobian(x0.data(), trip);
    Eigen::SparseMatrix<double> J(static_cast<int>(m->ndof()), static_cast<int>(m->ndof()));
    J.setFromTriplets(trip.begin(), trip.end());
    // W L restricted to the free nodes (the island's rows are the force the
    // water puts on it, its columns 0): entries of one size from different
    // rounding, equal within 1e-12 of the largest
    Eigen::MatrixXd D = Eigen::MatrixXd(J);
    int held = 0;
    for (int k = 0; k < D.rows(); ++k)
      if (m->constraints().kind(k) == NodeKind::fixed) D.row(k).setZero(), ++held;
    EXPECT_GT(held, 0);
    EXPECT_LE((D - D.transpose()).cwiseAbs().maxCoeff(), 1e-12 * D.cwiseAbs().maxCoeff())
        << c.model << " | " << c.boundary;
    const double wmax = test::omega_max_bound(*m), dt = 0.5 / wmax;
    std::vector<double> x(m->ndof(), 0.0), v(m->ndof(), 0.0);
    m->apply_impulse(0, x.data(), v.data());
    m->project(0, x.data(), v.data());
    const double e0 = m->energy(x.data(), v.data()).total();
    double dev = 0;
    test::verlet<double>(*m, x, v, dt, 400, [&](long) {
      dev = std::max(dev, std::abs(m->energy(x.data(), v.data()).total() / e0 - 1));
    });
    const double bound = test::verlet_energy_bound(wmax, dt);
    std::string label = c.model + " | " + c.boundary;
    std::replace(label.begin(), label.end(), '\n', ' ');
    std::printf("[energy] iwave walls %s: max |E/E0 - 1| = %.3e (bound %.3e)\n", label.c_str(), dev, bound);
    EXPECT_LE(dev, bound);
    EXPECT_GT(dev, 0.0);
  }
}

TEST(IwaveWalls, SpectralRefusesEdgesWithoutACosineBasisNamingTheKey) {
  auto refused = [](const std::string& toml) {
    try {
      scene_from(toml);
    } catch (const SceneError& e) {
      return e.key();
    }
    return std::string("<accepted>");
  };
  const std::string sp = "operator = \"spectral\"";
  EXPECT_EQ(refused(walled(12, 12, sp, "kind = \"half_cell\"\neast = \"vertical\"")), "boundary.east");
  EXPECT_EQ(refused(walled(12, 12, sp, "kind = \"half_cell\"\nsouth = \"fixed\"")), "boundary.south");
  EXPECT_EQ(refused(walled(12, 12, sp, "kind = \"fixed\"")), "boundary.west");
  EXPECT_EQ(refused(walled(12, 12, sp, "kind = \"vertical\"\nsouth = \"periodic\"\nnorth = \"periodic\"")),
            "<accepted>");
  EXPECT_EQ(refused(walled(12, 12, "operator = \"kernel\"", "kind = \"half_cell\"\neast = \"vertical\"")),
            "<accepted>");
}

}  // namespace
}  // namespace wavetank
