// The lattice dispersion of reference/dispersion.hpp against the model
// itself: on a periodic pre-tensioned grid at rest, a vertical plane wave w is
// an eigenvector of d a / d x with eigenvalue -omega^2(k) (docs/theory.md s.2),
// for every wavevector of the grid, with and without diagonals.
#include <gtest/gtest.h>

#include <cmath>

#include "models/spring_mass.hpp"
#include "io/scene_io.hpp"
#include "reference/dispersion.hpp"

using namespace wavetank;

namespace {

void check_dispersion(bool diagonals) {
  const int n = 8;
  const Scene sc = parse_scene("[grid]\nnx = 8\nny = 8\ndiagonals = " + std::string(diagonals ? "true" : "false") +
                                   "\n[model]\ns = 0.9\n[boundary]\nkind = \"periodic\"\n",
                               "test");
  const SpringMassModel<double> model(sc);
  const auto L = lattice_dispersion(sc.params);
  const std::size_t N = model.nodes();
  std::vector<double> x(3 * N, 0.0), w(3 * N, 0.0), out(3 * N);
  for (int p = 0; p < n; ++p)
    for (int q = 0; q < n; ++q) {
      const double kx = 2 * M_PI * p / n, ky = 2 * M_PI * q / n;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) w[2 * N + j * n + i] = std::cos(kx * i + ky * j);
      model.accel_jac_vec(x.data(), w.data(), out.data());
      const double w2 = L.omega2(kx, ky);
      for (std::size_t k = 0; k < N; ++k) {
        // exact eigen-relation; only summation round-off (~1e-15 of c/m)
        EXPECT_NEAR(out[2 * N + k], -w2 * w[2 * N + k], 1e-12) << "k = (" << p << ", " << q << ")";
        EXPECT_NEAR(out[k], 0.0, 1e-12);  // in-plane decouples at linear order
      }
    }
}

}  // namespace

TEST(LatticeTheory, DispersionMatchesModelJacobianWithDiagonals) { check_dispersion(true); }
TEST(LatticeTheory, DispersionMatchesModelJacobianWithoutDiagonals) { check_dispersion(false); }

TEST(LatticeTheory, GroupVelocityNeverExceedsC0) {
  ModelParams p = default_scene().params;
  p.s = 0.9;
  const auto L = lattice_dispersion(p);
  EXPECT_NEAR(L.c0(), std::sqrt(3 * 7.0 * 0.1 / 4.0), 1e-14);
  // docs/theory.md s.2: max |v_g| is c0 (reached as k -> 0); grid search tolerance 1e-9 relative
  EXPECT_LE(L.max_group_speed(200), L.c0() * (1 + 1e-9));
  // axis: omega = 2 (c0/h) sin(k h / 2), so v_g = c0 cos(k h / 2)
  double vx, vy;
  L.group_velocity(1.0, 0.0, vx, vy);
  EXPECT_NEAR(vx, L.c0() * std::cos(0.5), 1e-12);
  EXPECT_NEAR(vy, 0.0, 1e-14);
}

TEST(LatticeTheory, FastInvSqrtErrsLowGivingHiddenPretension) {
  ModelParams p = default_scene().params;
  EXPECT_DOUBLE_EQ(effective_s<double>(p, 1.0), 1.0);
  p.inv_sqrt = InvSqrtKind::fast;
  const double side = effective_s<double>(p, 1.0), diag = effective_s<double>(p, std::sqrt(2.0));
  EXPECT_LT(side, 1.0);
  EXPECT_LT(diag, 1.0);
  // one Newton step leaves a relative error below 0.2% (Lomont's bound 1.75e-3)
  EXPECT_GT(side, 1 - 1.8e-3);
  EXPECT_GT(diag, 1 - 1.8e-3);
}
