// Dynamics of the model under the paper's integrator: conservation,
// symmetry, constraints, objects, disturbances and instability detection.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "models/grid.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::scene_from;

struct Capture : ResultSink {
  std::vector<SeriesRow> rows;
  std::vector<std::vector<double>> snaps;
  void series(const SeriesRow& r) override { rows.push_back(r); }
  void snapshot(double, long, const double* h, const double*, const double*) override {
    snaps.emplace_back(h, h + n);
  }
  std::size_t n = 0;
};

template <class T = double>
RunReport run(const Scene& sc, Capture* cap = nullptr, AlignedVector<T>* y = nullptr) {
  auto m = make_second_order_model<T>(sc);
  auto integ = make_integrator<T>(sc.time.integrator);
  if (cap) cap->n = m->nodes();
  return run_scene(sc, *m, *integ, integrator_config(sc), cap, y);
}

// Periodic, undamped: the spring forces are internal and pairwise, so the
// linear momentum given by a kick is kept to round-off by symplectic Euler.
TEST(Dynamics, LinearMomentumConservedWithoutDampingOrBoundaries) {
  auto sc = scene_from(R"(
[grid]
nx = 16
ny = 12
[model]
gamma = 0.0
[boundary]
kind = "periodic"
[time]
dt = 0.1
t_end = 20.0
[[disturbance]]
center = [5.0, 4.0]
radius = 1.5
amplitude = 0.8
direction = [0.3, 0.2, 1.0]
)");
  Capture cap;
  const auto rep = run(sc, &cap);
  ASSERT_EQ(rep.status, RunStatus::completed) << rep.message;
  const auto p0 = cap.rows.front().momentum.linear;
  for (const auto& r : cap.rows)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.momentum.linear[c], p0[c], 1e-11 * (1 + std::abs(p0[c])));
  EXPECT_GT(std::abs(p0[2]), 1.0);
}

// A centred disturbance on a square grid with square-symmetric boundaries
// stays 4-fold symmetric (rotations and mirrors); only the order of floating
// point sums differs between mirror images, so agreement is to ~1e-12.
TEST(Dynamics, CentredDisturbanceKeepsFourFoldSymmetry) {
  auto sc = scene_from(R"(
[grid]
nx = 21
ny = 21
[time]
t_end = 12.0
[[disturbance]]
center = [10.0, 10.0]
radius = 2.0
amplitude = 1.5
[record]
snapshots = [12.0]
)");
  Capture cap;
  ASSERT_EQ(run(sc, &cap).status, RunStatus::completed);
  const auto& z = cap.snaps.at(0);
  const int N = 21;
  double zmax = 0;
  for (double v : z) zmax = std::max(zmax, std::abs(v));
  ASSERT_GT(zmax, 1e-3);
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      const double v = z[j * N + i];
      EXPECT_NEAR(v, z[i * N + j], 1e-11 * zmax);                  // transpose
      EXPECT_NEAR(v, z[j * N + (N - 1 - i)], 1e-11 * zmax);        // mirror x
      EXPECT_NEAR(v, z[(N - 1 - j) * N + i], 1e-11 * zmax);        // mirror y
      EXPECT_NEAR(v, z[(N - 1 - i) * N + j], 1e-11 * zmax);        // rotation
    }
}

TEST(Dynamics, ConstraintsAndBoundariesHoldEveryStep) {
  auto sc = scene_from(R"(
[grid]
nx = 24
ny = 20
[boundary]
kind = "vertical"
south = "fixed"
[time]
t_end = 0.4
[[constraint]]
kind = "fixed"
shape = "disc"
center = [15.0, 12.0]
radius = 2.5
[[constraint]]
kind = "vertical"
shape = "rect"
min = [3.0, 3.0]
max = [6.0, 8.0]
[[disturbance]]
center = [9.0, 9.0]
radius = 2.0
amplitude = 3.0
direction = [0.5, 0.5, 1.0]
)");
  sc.time.t_end = 60 * sc.time.dt;  // 60 steps, each observed
  auto m = make_second_order_model<double>(sc);
  auto integ = make_integrator<double>("symplectic_euler");
  const std::size_t n = m->nodes();
  const auto& c = m->constraints();
  int moving = 0, checked = 0;
  // every series event (every dt): held components exactly zero
  CallbackObserver<double> obs([&](const Sample<double>& s) {
    const double* y = s.y;
    for (int k : c.fixed_nodes())
      for (int comp = 0; comp < 3; ++comp) EXPECT_EQ(y[comp * n + k], 0.0);
    for (int k : c.vertical_nodes()) {
      EXPECT_EQ(y[k], 0.0);
      EXPECT_EQ(y[n + k], 0.0);
      if (y[2 * n + k] != 0.0) ++moving;
    }
    ++checked;
    return true;
  });
  Driver<double> d(sc, *m, *integ, &obs);
  ASSERT_EQ(d.run().status, RunStatus::completed);
  EXPECT_EQ(checked, 61);
  EXPECT_GT(moving, 0);  // vertical-only nodes do move vertically
  // the island and the south edge are fixed, the other edges vertical-only
  EXPECT_EQ(c.kind(node_index(m->params(), 15, 12)), NodeKind::fixed);
  EXPECT_EQ(c.kind(node_index(m->params(), 10, 0)), NodeKind::fixed);
  EXPECT_EQ(c.kind(node_index(m->params(), 0, 10)), NodeKind::vertical);
  EXPECT_EQ(c.kind(node_index(m->params(), 4, 5)), NodeKind::vertical);
}

TEST(Dynamics, ObjectPushesCoveredNodesOntoItsSurface) {
  // a sphere of radius 3 moving down to centre z = 1: nodes under it sit at z = 1 - sqrt(9 - r^2)
  auto sc = scene_from(R"(
[grid]
nx = 21
ny = 21
[time]
t_end = 4.0
[[object]]
shape = "sphere"
radius = 3.0
path = [[0.0, 10.0, 10.0, 5.0], [4.0, 10.0, 10.0, 1.0]]
)");
  AlignedVector<double> y;
  ASSERT_EQ(run(sc, nullptr, &y).status, RunStatus::completed);
  const std::size_t n = 21 * 21;
  const double zc = y[2 * n + 10 * 21 + 10];
  EXPECT_NEAR(zc, 1.0 - 3.0, 0.05);  // the centre node sits on the sphere's bottom (up to its horizontal drift)
  EXPECT_LT(y[2 * n + 10 * 21 + 11], -1.5);
}

TEST(Dynamics, SymplecticEulerKeepsEnergyBoundedWithoutDamping) {
  auto sc = scene_from(R"(
[grid]
nx = 20
ny = 20
[model]
gamma = 0.0
s = 0.9
[time]
dt = 0.2
t_end = 400.0
[[disturbance]]
center = [9.5, 9.5]
radius = 2.0
amplitude = 0.2
)");
  Capture cap;
  ASSERT_EQ(run(sc, &cap).status, RunStatus::completed);
  const double e0 = cap.rows.front().energy.total();
  double lo = e0, hi = e0;
  for (const auto& r : cap.rows) {
    lo = std::min(lo, r.energy.total());
    hi = std::max(hi, r.energy.total());
  }
  // modified energy is conserved; the plain energy oscillates by O(omega dt)
  // around it: omega_max dt = sqrt(12 c(1-s)/m + in-plane) * 0.2 < 1 -> within 50%
  EXPECT_LT(hi / e0, 1.5);
  EXPECT_GT(lo / e0, 0.5);
}

TEST(Dynamics, UnstableRunIsReportedNotWrittenAsNaN) {
  // dt far beyond the stability bound theta^2 < 4 - 2 beta of docs/theory.md s.4
  auto sc = scene_from(R"(
[grid]
nx = 16
ny = 16
[time]
dt = 3.0
t_end = 300.0
[[disturbance]]
center = [7.5, 7.5]
amplitude = 1.0
)");
  Capture cap;
  const auto rep = run(sc, &cap);
  EXPECT_EQ(rep.status, RunStatus::unstable);
  EXPECT_NE(rep.message.find("unstable at step"), std::string::npos) << rep.message;
  for (const auto& r : cap.rows) EXPECT_TRUE(std::isfinite(r.energy.total()));
  EXPECT_LT(rep.t_stop, 300.0);
}

// The growth bound counts the energy of motion only: a pre-tensioned lattice
// stores c (1-s)^2 |D|^2 / 2 per spring at rest, which at a small kick dwarfs
// the kick's energy and would hide a blow-up behind a 100x margin of it.
TEST(Dynamics, InstabilityDetectedAbovePretensionEnergy) {
  auto sc = scene_from(R"(
[grid]
nx = 12
ny = 12
[model]
s = 0.8
gamma = 0.0
[boundary]
kind = "periodic"
[time]
integrator = "forward_euler"
dt = 0.4
t_end = 200.0
[[disturbance]]
center = [5.0, 5.0]
amplitude = 1e-4
)");
  Capture cap;
  const auto rep = run(sc, &cap);
  EXPECT_EQ(rep.status, RunStatus::unstable) << rep.message;
  EXPECT_LT(rep.t_stop, 200.0);
}

TEST(Dynamics, FloatTracksDoubleOnThePaperScene) {
  // 25 steps of the paper's scene: round-off 6e-8 relative per operation,
  // amplified at most linearly in the step count by a stable scheme -> the
  // float heights stay within 1e-4 of the double ones (heights are O(1)).
  auto sc = scene_from("[grid]\nnx = 30\nny = 30\n[time]\nt_end = 10.0\n[[disturbance]]\ncenter = [14.5, 14.5]\n"
                       "[record]\nsnapshots = [10.0]");
  Capture cd, cf;
  ASSERT_EQ(run<double>(sc, &cd).status, RunStatus::completed);
  ASSERT_EQ(run<float>(sc, &cf).status, RunStatus::completed);
  double worst = 0, zmax = 0;
  for (std::size_t k = 0; k < cd.snaps[0].size(); ++k) {
    worst = std::max(worst, std::abs(cd.snaps[0][k] - cf.snaps[0][k]));
    zmax = std::max(zmax, std::abs(cd.snaps[0][k]));
  }
  EXPECT_GT(zmax, 0.1);
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace wavetank
