// Long-run behaviour of the own methods: bounded energy for the symplectic
// ones, growth for forward Euler, decay for backward Euler, and linear
// momentum conservation on the periodic undamped lattice.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::scene_from;

struct Rows : ResultSink {
  std::vector<SeriesRow> rows;
  void series(const SeriesRow& r) override { rows.push_back(r); }
  void snapshot(double, long, const double*, const double*, const double*) override {}
};

// Undamped pre-tensioned 10x10 lattice with fixed edges, kicked in 3-D.
Scene undamped(const std::string& integrator, double dt, double t_end) {
  return scene_from(R"(
[grid]
nx = 10
ny = 10
[model]
gamma = 0.0
s = 0.9
[[disturbance]]
center = [4.5, 4.5]
radius = 1.5
amplitude = 0.05
direction = [0.2, 0.1, 1.0]
[record]
series_dt = 1.0
)",
                    {"time.integrator=\"" + integrator + "\"", "time.dt=" + std::to_string(dt),
                     "time.t_end=" + std::to_string(t_end)});
}

// Energy of the flat rest state: the pre-tensioned springs store potential
// energy at rest, which is subtracted so that ratios measure the motion.
double rest_energy(const Scene& sc) {
  auto m = make_second_order_model<double>(sc);
  AlignedVector<double> z(m->state_size(), 0.0);
  return m->energy(z.data(), z.data() + m->ndof()).total();
}

RunReport run(const Scene& sc, Rows& rows) {
  auto m = make_second_order_model<double>(sc);
  auto integ = make_integrator<double>(sc.time.integrator);
  return run_scene(sc, *m, *integ, integrator_config(sc), &rows);
}

class Symplectic : public ::testing::TestWithParam<std::string> {};

TEST_P(Symplectic, EnergyStaysBoundedOverALongRun) {
  // 5000 steps at dt = 0.2: omega_max dt ~ 0.75 (in-plane modes, c s / m
  // dominated) is well inside every method's stability limit. A symplectic
  // method keeps a modified energy within O((omega dt)^p) of the plain one,
  // with no drift: the plain energy stays within 50% of its start (first
  // order methods at omega dt 0.75 oscillate by tens of percent).
  Rows r;
  const auto sc = undamped(GetParam(), 0.2, 1000.0);
  const double er = rest_energy(sc);
  const auto rep = run(sc, r);
  ASSERT_EQ(rep.status, RunStatus::completed) << rep.message;
  const double e0 = r.rows.front().energy.total() - er;
  ASSERT_GT(e0, 0.0);
  double lo = e0, hi = e0;
  for (const auto& row : r.rows) {
    lo = std::min(lo, row.energy.total() - er);
    hi = std::max(hi, row.energy.total() - er);
  }
  std::printf("[energy] %-20s (E-E_rest)/E0 in [%.4f, %.4f] over t = 1000, dt 0.2\n", GetParam().c_str(), lo / e0,
              hi / e0);
  EXPECT_LT(hi / e0, 1.5);
  EXPECT_GT(lo / e0, 0.5);
  // and no secular drift: the last tenth of the run is as close to E0 as the first
  const double e_end = r.rows.back().energy.total() - er;
  EXPECT_NEAR(e_end / e0, 1.0, 0.5);
}

INSTANTIATE_TEST_SUITE_P(Own, Symplectic,
                         ::testing::Values("symplectic_euler", "velocity_verlet", "implicit_midpoint", "yoshida4",
                                           "blanes_moan4"),
                         [](const auto& p) { return p.param; });

TEST(NonSymplectic, ForwardEulerEnergyGrows) {
  // Per mode forward Euler multiplies the energy by 1 + (omega dt)^2 every
  // step: with omega dt ~ 0.19 (dt 0.05) over 4000 steps that is a factor
  // far above 2 for the fast modes, so the run either exceeds the driver's
  // 100x growth bound (unstable) or ends with E > 2 E0.
  Rows r;
  const auto sc = undamped("forward_euler", 0.05, 200.0);
  const double er = rest_energy(sc);
  const auto rep = run(sc, r);
  const double e0 = r.rows.front().energy.total() - er;
  const double e_end = r.rows.back().energy.total() - er;
  std::printf("[energy] forward_euler E_end/E0 = %.3g (%s)\n", e_end / e0, to_string(rep.status));
  EXPECT_TRUE(rep.status == RunStatus::unstable || e_end > 2 * e0);
}

TEST(NonSymplectic, BackwardEulerDissipatesEnergy) {
  // Per mode backward Euler multiplies the amplitude by 1/sqrt(1+(omega dt)^2) each
  // step: undamped energy must fall; over 1000 steps at dt 0.2 by more than 10%.
  Rows r;
  const auto sc = undamped("backward_euler", 0.2, 200.0);
  const double er = rest_energy(sc);
  const auto rep = run(sc, r);
  ASSERT_EQ(rep.status, RunStatus::completed) << rep.message;
  const double e0 = r.rows.front().energy.total() - er, e_end = r.rows.back().energy.total() - er;
  std::printf("[energy] backward_euler (E-E_rest) end/start = %.3g\n", e_end / e0);
  EXPECT_LT(e_end, 0.9 * e0);
}

class Momentum : public ::testing::TestWithParam<std::string> {};

TEST_P(Momentum, LinearMomentumConservedOnThePeriodicUndampedLattice) {
  // Spring forces are pairwise and opposite: sum_k f_k = 0, so d/dt sum m v = 0.
  // Every Runge-Kutta-type method keeps linear invariants exactly (round-off:
  // ~1e-13 relative after 100 steps); the implicit ones keep them up to the
  // Newton residual (relative 1e-10 per step, 100 steps -> 1e-8).
  auto sc = scene_from(R"(
[grid]
nx = 12
ny = 10
[model]
gamma = 0.0
[boundary]
kind = "periodic"
[time]
dt = 0.05
t_end = 5.0
[[disturbance]]
center = [5.0, 4.0]
radius = 1.5
amplitude = 0.8
direction = [0.3, 0.2, 1.0]
)",
                     {"time.integrator=\"" + GetParam() + "\""});
  const auto* info = find_integrator(GetParam());
  const double tol = info->implicit ? 1e-7 : 1e-11;
  Rows r;
  const auto rep = run(sc, r);
  ASSERT_EQ(rep.status, RunStatus::completed) << rep.message;
  const auto p0 = r.rows.front().momentum.linear;
  ASSERT_GT(std::abs(p0[2]), 1.0);
  for (const auto& row : r.rows)
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(row.momentum.linear[c], p0[c], tol * (1 + std::abs(p0[c])));
}

INSTANTIATE_TEST_SUITE_P(Own, Momentum,
                         ::testing::Values("forward_euler", "symplectic_euler", "velocity_verlet", "rk4",
                                           "backward_euler", "implicit_midpoint", "yoshida4", "blanes_moan4", "xpbd",
                                           "xpbd_jacobi", "local_global", "gautschi"),
                         [](const auto& p) { return p.param; });

}  // namespace
}  // namespace wavetank
