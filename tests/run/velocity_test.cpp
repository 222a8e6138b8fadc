// Model::velocities is d positions / dt: the recorded velocity at t0 against
// central differences of the positions over d and 2d (five snapshots around
// t0 on the step grid). D(d) = v + d^2 p'''/6 + O(d^4) and D(2d) - D(d) =
// 3 d^2 p'''/6 + O(d^4), so |D(d) - v| is a third of |D(2d) - D(d)|; half is
// allowed (the O(d^4) rest and the steps' own error, rk4 at dt = d / 8). The
// file path (velocities.npy, export, the reference) is tests/cli/velocity.py.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/registry.hpp"
#include "io/scene_io.hpp"
#include "run/driver.hpp"

namespace wavetank {
namespace {

std::string scene_path(const std::string& name) {
  const char* src = std::getenv("WAVETANK_SOURCE");
  return std::string(src ? src : ".") + "/experiments/scenes/" + name;
}

std::vector<double> around(double t0, double d) { return {t0 - 2 * d, t0 - d, t0, t0 + d, t0 + 2 * d}; }

void expect_derivative(const Scene& s) {
  auto model = make_model<double>(s);
  auto in = make_integrator<double>(s.time.integrator);
  const std::size_t n = model->nodes();
  std::vector<std::vector<double>> P, V;
  std::vector<double> T;
  CallbackObserver<double> obs([&](const Sample<double>& smp) {
    if (!(smp.what & kSnapshot)) return true;
    std::vector<double> p(3 * n), v(3 * n);
    model->positions(smp.y, p.data());
    model->velocities(smp.t, smp.y, v.data());
    P.push_back(std::move(p));
    V.push_back(std::move(v));
    T.push_back(smp.t);
    return true;
  });
  ASSERT_EQ(run_observed<double>(s, *model, *in, integrator_config(s), &obs).status, RunStatus::completed);
  ASSERT_EQ(T.size(), 5u);
  double err = 0, spread = 0, vmax = 0;
  for (std::size_t k = 0; k < 3 * n; ++k) {
    const double d1 = (P[3][k] - P[1][k]) / (T[3] - T[1]), d2 = (P[4][k] - P[0][k]) / (T[4] - T[0]);
    err = std::max(err, std::abs(d1 - V[2][k]));
    spread = std::max(spread, std::abs(d2 - d1));
    vmax = std::max(vmax, std::abs(V[2][k]));
  }
  EXPECT_GT(vmax, 10 * spread);  // a moving surface: a wrong velocity misses by vmax
  EXPECT_LE(err, 0.5 * spread) << "max |v| " << vmax;
}

TEST(Velocities, SpringMassVelocityIsTheStatesV) {
  expect_derivative(load_scene_with(
      scene_path("paper_fig4.toml"),
      {{"grid.nx", 12LL}, {"grid.ny", 10LL}, {"model.s", 0.9}, {"time.integrator", std::string("rk4")},
       {"time.dt", 1.0 / 64}, {"time.t_end", 2.25}, {"record.snapshots", around(2.0, 0.125)},
       {"record.probes", std::vector<std::vector<double>>{}}, {"disturbance.0.center", std::vector<double>{5.5, 4.5}}}));
}

TEST(Velocities, ShallowWaterSurfaceMovesAtDEtaDt) {
  // first-order reconstruction on a 1 cm bump: a right-hand side smooth in time
  expect_derivative(load_scene_with(
      scene_path("dam_break_dry.toml"),
      {{"model.limiter", std::string("first_order")}, {"disturbance.0.kind", std::string("position")},
       {"disturbance.0.amplitude", 0.01}, {"disturbance.0.radius", 0.4},
       {"disturbance.0.center", std::vector<double>{5.0, 0.05}}, {"time.dt", 1.0 / 1024},
       {"time.t_end", 0.25 + 2.0 / 64}, {"record.snapshots", around(0.25, 1.0 / 64)}}));
}

}  // namespace
}  // namespace wavetank
