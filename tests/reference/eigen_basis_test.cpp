// The eigen route beyond small grids: the paper's 50 x 50 with vertical edges
// and shear springs (no transform diagonalises it, docs/theory.md s.3), split
// by the grid's mirror symmetries, against an independent small-step RK4 of
// the model's own linear operator; its energy; the up-front refusal.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "models/grid.hpp"
#include "models/spring_mass.hpp"
#include "reference/linear_reference.hpp"
#include "tests/reference/ref_util.hpp"

namespace wavetank {
namespace {

using test::lattice_toml;
using test::max_abs;
using test::max_diff;

Scene paper_vertical(double gamma, int n = 50, const std::string& extra = "") {
  return test::scene_from(lattice_toml("vertical", gamma, 0.01, n, n) + extra, {"grid.diagonals=true"});
}

TEST(EigenBasis, PaperGridSplitsIntoFourMirrorBlocks) {
  const EigenEstimate e = EigenBasis::estimate(paper_vertical(0.0));
  EXPECT_EQ(e.free_nodes, 2500);
  ASSERT_EQ(e.blocks.size(), 4u);  // 50 is even: no node on a mirror, 625 orbits of 4, one vector per class each
  for (int b : e.blocks) EXPECT_EQ(b, 625);
  EXPECT_TRUE(e.within_limits());
  // an off-centre island breaks the x mirror (not the y one: centre y = 24.5)
  const Scene isl = paper_vertical(
      0.0, 50, "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [9.0, 24.5]\nradius = 1.2\n");
  const EigenEstimate ei = EigenBasis::estimate(isl);
  EXPECT_EQ(ei.blocks.size(), 2u);
  EXPECT_NE(EigenBasis(test::scene_from(lattice_toml("vertical", 0.0))).route().find("x and y mirrors"),
            std::string::npos);
}

// RK4 of y' = [v; J x - g v] with the model's sparse J, dt = 1e-3 to t = 4.
// Truncation bound t w_max^5 dt^4 / 120, w_max^2 <= 16 kt / m = 5.6 (shear
// springs included): 4 * 75 * 1e-12 / 120 ~ 3e-12; round-off of 4000 steps
// ~ 4000 * 10 eps ~ 1e-11. The eigen-solve adds ~ n eps ||A|| ~ 6e-13
// relative per block. Bound 5e-11 relative to max |z|.
TEST(EigenBasis, Paper50x50VerticalMatchesSmallStepRK4) {
  struct Case {
    double gamma;
    std::string extra;
    const char* label;
  };
  const Case cases[] = {
      {0.0, "", "symmetric"},
      {0.3, "", "symmetric damped"},
      // no x mirror: two blocks, so the unsplit classes are checked too
      {0.0, "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [9.0, 24.5]\nradius = 1.2\n", "island"}};
  for (const auto& cs : cases) {
    const Scene sc = paper_vertical(cs.gamma, 50, cs.extra);
    HeightModel<double> model(sc);
    test::OperatorRK4 rk4(model);
    const int n = rk4.size();
    LinearReference ref(sc, ReferenceKind::lattice);
    ASSERT_NE(ref.basis().route().find("eigen"), std::string::npos) << ref.basis().route();
    std::vector<double> z(n), vz(n);
    const double dt = 1e-3;
    for (double t_out : {1.0, 4.0}) {
      rk4.advance_to(t_out, dt);
      ref.state_at(t_out, z.data(), vz.data());
      const std::vector<double> xr = rk4.x(), vr = rk4.v();
      const double err = max_diff(xr, z) / max_abs(xr), verr = max_diff(vr, vz) / max_abs(vr);
      EXPECT_LT(err, 5e-11) << cs.label << " t " << t_out;
      EXPECT_LT(verr, 5e-11) << cs.label << " t " << t_out;
      std::printf("[rk4 50x50 vertical] %-16s t %.0f: max|z_rk4 - z_ref|/max|z| = %.2e, velocity %.2e\n", cs.label,
                  t_out, err, verr);
    }
  }
}

// Undamped, the lattice energy 1/2 v^T M v + 1/2 x^T K x (K = -M J from the
// model's own Jacobian, not from the basis) is the same at every time. Each
// state_at maps t = 0 to t directly, so nothing accumulates: the drift is
// the basis round-off, ~ n eps ~ 6e-13 relative to the energy. Bound 1e-12.
TEST(EigenBasis, Paper50x50VerticalConservesEnergy) {
  const Scene sc = paper_vertical(0.0);
  HeightModel<double> model(sc);
  const auto J = test::linear_operator(model);
  const auto& p = sc.params;
  const int n = p.nodes();
  Eigen::VectorXd mass(n);
  for (int k = 0; k < n; ++k) mass[k] = p.m * mass_factor(p, k % p.nx, k / p.nx);
  LinearReference ref(sc, ReferenceKind::lattice);
  std::vector<double> z(n), vz(n);
  double e0 = 0, worst = 0;
  for (double t : {0.0, 3.0, 40.0, 400.0, 4000.0}) {
    ref.state_at(t, z.data(), vz.data());
    const Eigen::Map<Eigen::VectorXd> X(z.data(), n), V(vz.data(), n);
    // the mean (omega = 0) mode drifts as t times the mean kick; K 1 = 0 (no
    // fixed node), so x^T K x is that of x less its mean, which avoids the
    // cancellation of a growing uniform offset (round-off ~ eps |x|^2 ||K||)
    const Eigen::VectorXd Xc = X.array() - X.dot(mass) / mass.sum();
    const Eigen::VectorXd MJx = mass.cwiseProduct(J * Xc);
    const double e = 0.5 * V.dot(mass.cwiseProduct(V)) - 0.5 * Xc.dot(MJx);
    if (t == 0) e0 = e;
    worst = std::max(worst, std::abs(e - e0) / e0);
  }
  ASSERT_GT(e0, 0);
  EXPECT_LT(worst, 1e-12);
  std::printf("[energy 50x50 vertical] max |E(t) - E(0)| / E(0) over t <= 4000: %.2e\n", worst);
  RecordProperty("energy_rel_drift", std::to_string(worst));
}

// Past the limits the route refuses before any dense matrix exists, naming
// the key, the grid and the estimate (a 300 x 300 solve would need ~4e14
// flops even in four blocks).
TEST(EigenBasis, RefusesPastItsLimitNamingTheSize) {
  const Scene big = paper_vertical(0.0, 300);
  const EigenEstimate e = EigenBasis::estimate(big);
  EXPECT_FALSE(e.within_limits());
  EXPECT_EQ(e.free_nodes, 90000);
  try {
    LinearReference ref(big, ReferenceKind::lattice);
    FAIL() << "a 300x300 eigen route was not refused";
  } catch (const SceneError& err) {
    EXPECT_EQ(err.key(), "grid.nx");
    const std::string w = err.what();
    EXPECT_NE(w.find("300x300"), std::string::npos) << w;
    EXPECT_NE(w.find("90000 free nodes"), std::string::npos) << w;
    EXPECT_NE(w.find("GiB"), std::string::npos) << w;
  }
}

}  // namespace
}  // namespace wavetank
