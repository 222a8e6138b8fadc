// Cross-library agreement on the paper's nonlinear scene (s = 1, fixed
// edges, central velocity kick; reduced to 20 x 20 and t_end = 20 to stay
// fast): CVODE BDF at a tight tolerance, GSL rk8pd at a tight tolerance and
// the own RK4 at a small step must give the same heights.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

AlignedVector<double> final_state(const std::string& name, double dt, double rtol, double atol) {
  auto sc = test::scene_from(R"(
[grid]
nx = 20
ny = 20
[model]
m = 4.0
c = 7.0
gamma = 0.05
[boundary]
kind = "fixed"
[time]
t_end = 20.0
[[disturbance]]
kind = "velocity"
center = [9.5, 9.5]
radius = 2.0
amplitude = 1.0
[record]
series_dt = 4.0
)");
  sc.time.integrator = name;
  sc.time.dt = dt;
  sc.time.rtol = rtol;
  sc.time.atol = atol;
  auto m = make_model<double>(sc);
  auto integ = make_integrator<double>(name);
  AlignedVector<double> y;
  const auto rep = run_scene(sc, *m, *integ, integrator_config(sc), nullptr, &y);
  EXPECT_EQ(rep.status, RunStatus::completed) << name << ": " << rep.message;
  std::printf("[cross] %-10s steps %ld rhs %ld jv %ld lin %ld nonlin %ld rejected %ld\n", name.c_str(),
              rep.stats.steps, rep.stats.rhs_evals, rep.stats.jv_evals, rep.stats.lin_iters, rep.stats.nonlin_iters,
              rep.stats.rejected);
  return y;
}

double max_diff(const AlignedVector<double>& a, const AlignedVector<double>& b, std::size_t n, double& zmax) {
  // heights only: uz is the third block of x
  double d = 0;
  zmax = 0;
  for (std::size_t k = 0; k < n; ++k) {
    d = std::max(d, std::abs(a[2 * n + k] - b[2 * n + k]));
    zmax = std::max(zmax, std::abs(a[2 * n + k]));
  }
  return d;
}

TEST(CrossLibrary, CvodeBdfGslRk8pdAndRk4AgreeOnThePaperScene) {
  const std::size_t n = 400;
  const auto bdf = final_state("cvode_bdf", 0.4, 1e-10, 1e-12);
  const auto rk8 = final_state("gsl_rk8pd", 0.4, 1e-10, 1e-12);
  const auto rk4 = final_state("rk4", 0.01, 0, 0);
  double zmax = 0;
  const double d_bdf_rk8 = max_diff(bdf, rk8, n, zmax);
  const double d_rk4_rk8 = max_diff(rk4, rk8, n, zmax);
  std::printf("[cross] max |z| %.4f  |bdf - rk8pd| %.3e  |rk4 - rk8pd| %.3e (t = 20, 20x20 paper scene)\n", zmax,
              d_bdf_rk8, d_rk4_rk8);
  ASSERT_GT(zmax, 0.05);
  // Bound: local errors 1e-10 relative (atol 1e-12) over ~1e3 steps give a
  // global error ~1e-9 of the heights for both adaptive methods (BDF, the
  // lower-order one, dominates); RK4 at dt = 0.01 has global error
  // ~ (omega_max dt)^4 T / 5! with omega_max dt ~ 0.04: ~5e-8 at most, much less
  // in the slow vertical modes that carry the heights. 1e-8 max |z| allows
  // a decade over the measured 4e-10 relative (measured 5.2e-10 / 1.41).
  EXPECT_LT(d_bdf_rk8, 1e-8 * zmax);
  EXPECT_LT(d_rk4_rk8, 1e-8 * zmax);
}

}  // namespace
}  // namespace wavetank
