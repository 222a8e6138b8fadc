// Reflecting islands ([[constraint]] kind = "wall", docs/theory.md s.16): the
// wave equation cuts the bonds into a wall region (the mirror condition), so
// its operator stays symmetric, conserves energy and volume (sum z: no flux
// through the wall, which a clamped island does not), and a straight wall
// is exactly a vertical edge; shallow water's wall faces reflect like its
// edge walls (the same right-hand side as a tank ending there, mass
// conserved, a lake at rest stays at rest); the models without a no-flux
// form refuse the kind naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "models/registry.hpp"
#include "models/wave_equation.hpp"
#include "reference/modal_basis.hpp"
#include "tests/models/height_field_util.hpp"
#include "tests/models/shallow_water_util.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::scene_from;

std::string wave_toml(int nx, int ny, const std::string& laplacian, const std::string& extra) {
  return "[grid]\nnx = " + std::to_string(nx) + "\nny = " + std::to_string(ny) +
         "\nh = 0.5\n[model]\nkind = \"wave_equation\"\nlaplacian = \"" + laplacian +
         "\"\n[boundary]\nkind = \"vertical\"\n[water]\ng = 9.81\n[bathymetry]\ndepth = 0.5\n" + extra;
}
const std::string kDiscWall = "[[constraint]]\nkind = \"wall\"\nshape = \"disc\"\ncenter = [9.0, 8.0]\nradius = 2.2\n";
const std::string kHump = "[[disturbance]]\nkind = \"position\"\ncenter = [4.0, 7.0]\nradius = 1.2\namplitude = 0.01\n";

TEST(Walls, WaveEquationCutsEveryBondIntoTheWallAndStaysSymmetric) {
  for (const std::string lap : {"five_point", "nine_point"}) {
    const Scene sc = scene_from(wave_toml(36, 32, lap, kDiscWall));
    WaveEquationModel<double> m(sc);
    int walls = 0;
    for (std::size_t k = 0; k < m.nodes(); ++k) walls += m.constraints().wall(static_cast<int>(k));
    ASSERT_GT(walls, 40) << "a disc of radius 4.4 h";
    std::vector<double> x(m.nodes(), 0.0);
    std::vector<Eigen::Triplet<double>> trip;
    m.spring_jacobian(x.data(), trip);
    Eigen::SparseMatrix<double> J(static_cast<int>(m.nodes()), static_cast<int>(m.nodes()));
    J.setFromTriplets(trip.begin(), trip.end());
    EXPECT_EQ((Eigen::SparseMatrix<double>(J.transpose()) - J).norm(), 0.0) << lap;
    for (int k = 0; k < J.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(J, k); it; ++it)
        if (it.value() != 0)
          ASSERT_FALSE(m.constraints().wall(static_cast<int>(it.row())) || m.constraints().wall(static_cast<int>(it.col())))
              << lap << ": a bond touches the wall at (" << it.row() << ", " << it.col() << ")";
    // the fast pass reads the same (cut) weights as the clear one
    auto z = test::random_vector<double>(m.nodes(), 1.0, 3);
    std::vector<double> f1(m.nodes()), f2(m.nodes());
    m.fast_spring_forces(z.data(), f1.data());
    m.reference_spring_forces(z.data(), f2.data());
    for (std::size_t k = 0; k < m.nodes(); ++k) ASSERT_NEAR(f1[k], f2[k], 1e-12 * 20 * 9.81 * 0.5 * 4) << lap << k;
  }
}

TEST(Walls, WaveEquationConservesEnergyAndVolumeWhereAClampedIslandLosesVolume) {
  // sum_k f_k = 0 for a graph Laplacian with every bond inside the fluid, so
  // Verlet keeps sum z_t = 0 and sum z at its start to rounding (O(eps) per
  // step of a sum of order 1e-2 x nodes); a clamped island's bonds into it
  // pull the fluid's sum towards zero. The energy stays within Verlet's
  // modified-energy bound (tests/models/height_field_util.hpp).
  for (const std::string lap : {"five_point", "nine_point"}) {
    double drift[2] = {0, 0};
    for (int kind = 0; kind < 2; ++kind) {
      std::string island = kDiscWall;
      if (kind == 1) island.replace(island.find("\"wall\""), 6, "\"fixed\"");
      const Scene sc = scene_from(wave_toml(36, 32, lap, island + kHump));
      auto m = make_second_order_model<double>(sc);
      const double wmax = test::omega_max_bound(*m), dt = 0.5 / wmax;
      std::vector<double> x(m->ndof(), 0.0), v(m->ndof(), 0.0);
      m->apply_impulse(0, x.data(), v.data());
      m->project(0, x.data(), v.data());
      auto volume = [&] {
        double s = 0;
        for (double q : x) s += q;
        return s;
      };
      const double s0 = volume(), e0 = m->energy(x.data(), v.data()).total();
      ASSERT_GT(s0, 0.1);
      double dev = 0;
      test::verlet<double>(*m, x, v, dt, 3000, [&](long) {
        dev = std::max(dev, std::abs(m->energy(x.data(), v.data()).total() / e0 - 1));
        drift[kind] = std::max(drift[kind], std::abs(volume() - s0) / s0);
      });
      EXPECT_LE(dev, test::verlet_energy_bound(wmax, dt)) << lap << (kind ? " fixed" : " wall");
    }
    std::printf("[walls] %s: volume drift wall %.2e, clamped island %.2e\n", lap.c_str(), drift[0], drift[1]);
    EXPECT_LT(drift[0], 1e-11) << lap;
    EXPECT_GT(drift[1], 1e-2) << lap;
  }
}

TEST(Walls, AStraightWallIsAVerticalEdgeForTheFivePointWaveEquation) {
  // the wall region x >= 12 h of a 20-column tank against a 12-column tank
  // with a vertical east edge: both replace the missing neighbour by the
  // node itself, so the forces on the first 12 columns agree exactly
  const Scene walled = scene_from(wave_toml(20, 10, "five_point",
                                            "[[constraint]]\nkind = \"wall\"\nshape = \"rect\"\nmin = [6.0, -1.0]\n"
                                            "max = [20.0, 20.0]\n"));
  const Scene edged = scene_from(wave_toml(12, 10, "five_point", ""));
  WaveEquationModel<double> a(walled), b(edged);
  auto z = test::random_vector<double>(a.nodes(), 1.0, 5);
  std::vector<double> zb(b.nodes()), fa(a.nodes()), fb(b.nodes());
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 12; ++i) zb[static_cast<std::size_t>(j) * 12 + i] = z[static_cast<std::size_t>(j) * 20 + i];
  a.spring_forces(z.data(), fa.data());
  b.spring_forces(zb.data(), fb.data());
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 12; ++i)
      ASSERT_NEAR(fa[static_cast<std::size_t>(j) * 20 + i], fb[static_cast<std::size_t>(j) * 12 + i], 1e-12) << i << ", " << j;
}

TEST(Walls, ShallowWaterWallFacesReflectLikeItsEdgeWalls) {
  // the same comparison for the finite volumes: a wall region from column 12
  // on, and a tank of 12 columns with a vertical east edge (its wall face
  // half a cell beyond the last cell centre, as the wall region's face is)
  const std::string bump = "[bathymetry]\ndepth = 0.5\n[[disturbance]]\nkind = \"position\"\namplitude = 0.05\n"
                           "radius = 0.2\ncenter = [0.9, 0.5]\n";
  const Scene walled = scene_from(test::swe_toml(20, 10, 0.1, bump + "[[constraint]]\nkind = \"wall\"\nshape = \"rect\"\n"
                                                                     "min = [1.15, -1.0]\nmax = [5.0, 5.0]\n"));
  const Scene edged = scene_from(test::swe_toml(12, 10, 0.1, bump));
  auto a = test::swe_model<double>(walled);
  auto b = test::swe_model<double>(edged);
  // a moving state: both runs from the same bump, compared as they go
  std::vector<std::vector<double>> sb;
  test::swe_run<double>(edged, *b, [&](double, const double* y) { sb.emplace_back(y, y + 3 * b->nodes()); });
  std::size_t step = 0;
  double worst = 0, moved = 0;
  test::swe_run<double>(walled, *a, [&](double, const double* y) {
    ASSERT_LT(step, sb.size());
    for (int c = 0; c < 3; ++c)
      for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 20; ++i) {
          const double va = y[static_cast<std::size_t>(c) * a->nodes() + j * 20 + i];
          if (i >= 12) {
            ASSERT_EQ(va, 0.0) << "a wall cell changed (still level, no momentum)";
            continue;
          }
          const double vb = sb[step][static_cast<std::size_t>(c) * b->nodes() + j * 12 + i];
          worst = std::max(worst, std::abs(va - vb));
          moved = std::max(moved, std::abs(vb));
        }
    ++step;
  });
  EXPECT_EQ(step, sb.size());
  EXPECT_GT(moved, 1e-3);
  EXPECT_LE(worst, 1e-14) << "the same fluxes in the same order";
}

TEST(Walls, ShallowWaterConservesMassAndKeepsALakeAtRestAroundADiscWall) {
  const std::string lake = "[bathymetry]\ndepth = 0.5\n[[constraint]]\nkind = \"wall\"\nshape = \"disc\"\n"
                           "center = [2.0, 1.2]\nradius = 0.45\n";
  {  // at rest: every wall face carries the pressure of the still level only
    const Scene sc = scene_from(test::swe_toml(40, 24, 0.1, lake), {"time.t_end=0.2"});
    auto m = test::swe_model<double>(sc);
    double worst = 0;
    test::swe_run<double>(sc, *m, [&](double, const double* y) {
      for (std::size_t k = 0; k < 3 * m->nodes(); ++k) worst = std::max(worst, std::abs(y[k]));
    });
    EXPECT_LT(worst, 1e-15);
  }
  const Scene sc = scene_from(test::swe_toml(40, 24, 0.1, lake + "[[disturbance]]\nkind = \"position\"\n"
                                                                 "amplitude = 0.05\nradius = 0.3\ncenter = [1.0, 1.2]\n"),
                              {"time.t_end=0.6", "time.dt=0.002"});
  auto m = test::swe_model<double>(sc);
  double m0 = -1, worst = 0;
  test::swe_run<double>(sc, *m, [&](double, const double* y) {
    const double M = m->mass(y);
    if (m0 < 0) m0 = M;
    worst = std::max(worst, std::abs(M - m0));
  });
  EXPECT_LT(worst, 1e-12 * m0);  // as tests/models/shallow_water_test.cpp's edge walls
}

TEST(Walls, ModelsWithoutANoFluxFormRefuseTheKind) {
  auto refused = [](const std::string& toml) {
    try {
      scene_from(toml);
    } catch (const SceneError& e) {
      return e.key();
    }
    return std::string("<accepted>");
  };
  const std::string base = "[grid]\nnx = 20\nny = 20\nh = 0.5\n[water]\ng = 9.81\n[bathymetry]\ndepth = 0.5\n" + kDiscWall;
  EXPECT_EQ(refused(base + "[model]\nkind = \"spring_mass\"\n"), "constraint[0].kind");
  EXPECT_EQ(refused(base + "[model]\nkind = \"iwave\"\noperator = \"kernel\"\n"), "constraint[0].kind");
  EXPECT_EQ(refused(base + "[model]\nkind = \"iwave\"\noperator = \"spectral\"\n"), "constraint[0].kind");
  EXPECT_EQ(refused(base + "[model]\nkind = \"wave_equation\"\n"), "<accepted>");
  // one node both wall and clamped is a contradiction
  EXPECT_EQ(refused(base + "[model]\nkind = \"wave_equation\"\n[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\n"
                           "center = [9.0, 8.0]\nradius = 1.0\n"),
            "constraint[1]");
  // the continuum references have no islands: a wall is one
  EXPECT_EQ(island_constraint(scene_from(base + "[model]\nkind = \"wave_equation\"\n")), 0);
}

}  // namespace
}  // namespace wavetank
