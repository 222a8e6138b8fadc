// The shallow-water model on the dam breaks of reference/dam_break.hpp:
// positivity on the dry bed, L1 convergence to Stoker and Ritter, and the
// SSP Runge-Kutta's order on this (nonlinear) method-of-lines system.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "reference/dam_break.hpp"
#include "tests/models/shallow_water_util.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::swe_model;
using test::swe_run;
using test::swe_toml;

constexpr double kL = 10.0, kHl = 1.0, kT = 0.4;  // tank, reservoir depth, end time

// A dam at the face between cells nx/2 - 1 and nx/2 of a 1-D tank (3 rows,
// periodic in y): still depth kHl, lowered to h_right east of the dam.
Scene dam_scene(int nx, double h_right, const std::string& limiter) {
  const double h = kL / nx, x0 = (nx / 2 - 0.5) * h;
  const double c = std::sqrt(9.81 * kHl);
  Scene sc = test::scene_from(
      swe_toml(nx, 3, h,
               "[bathymetry]\ndepth = " + std::to_string(kHl) + "\n[[disturbance]]\nkind = \"step\"\nradius = 0.0\n",
               "kind = \"vertical\"\nsouth = \"periodic\"\nnorth = \"periodic\""),
      {"model.limiter=\"" + limiter + "\""});
  sc.disturbances[0].center = {x0, h};
  sc.disturbances[0].amplitude = h_right - kHl;
  sc.time.t_end = kT;
  // the documented positivity bound dt max|s| (1/dx + 1/dy) <= 1/2 with
  // |s| <= 2 c: dt = 0.2 dx / (2 c) keeps it with room
  sc.time.dt = 0.2 * h / (2 * c);
  return sc;
}

// L1 error of the depth of row 1 against the cell averages of the exact
// solution (16-point midpoint rule per cell), and the smallest eta - b seen.
struct DamRun {
  double l1 = 0, min_raw = std::numeric_limits<double>::infinity();
};
DamRun dam_run(int nx, double h_right, const std::string& limiter) {
  const Scene sc = dam_scene(nx, h_right, limiter);
  auto m = swe_model<double>(sc);
  const std::size_t n = m->nodes();
  DamRun r;
  const auto y = swe_run<double>(sc, *m, [&](double, const double* s) {
    for (std::size_t k = 0; k < n; ++k) r.min_raw = std::min(r.min_raw, s[k] - m->bottom(k));
  });
  const double h = sc.params.h;
  const DamBreak ref{9.81, kHl, h_right, sc.disturbances[0].center[0]};
  for (int i = 0; i < nx; ++i) {
    double avg = 0;
    for (int q = 0; q < 16; ++q) avg += ref.at((i - 0.5 + (q + 0.5) / 16) * h, kT).h / 16;
    r.l1 += std::abs(m->depth(y.data(), static_cast<std::size_t>(nx + i)) - avg) * h;
  }
  return r;
}

TEST(ShallowWaterDamBreak, DepthStaysNonNegativeOnTheDryBed) {
  // The scheme keeps h >= 0 exactly in exact arithmetic under the CFL bound;
  // what the state holds is eta = b + h, so the depth read back from it can
  // miss zero by the rounding of eta (<= eps |b| / 2 per operation, a few
  // operations a stage): -4 eps |b| is the representation's floor.
  for (const std::string lim : {"minmod", "mc"}) {
    const DamRun r = dam_run(200, 0.0, lim);
    EXPECT_GE(r.min_raw, -4 * std::numeric_limits<double>::epsilon() * kHl) << lim;
  }
}

double order(double coarse, double fine) { return std::log2(coarse / fine); }

TEST(ShallowWaterDamBreak, ConvergesToStokerAndRitterInL1) {
  // A captured discontinuity is spread over a fixed number of cells, so the
  // L1 error falls at first order near the shock (Stoker) and at the dry
  // front (Ritter, where h -> 0 like (x_f - x)^2 and the front's speed
  // error dominates); the second-order reconstruction only helps in the
  // smooth fan. Expected order 1; pre-asymptotic grids measure a little less
  // (at a dry front typically 0.8-0.9), so the bound is 0.7.
  for (const double hr : {0.2, 0.0})
    for (const std::string lim : {"minmod", "mc"}) {
      const double e1 = dam_run(100, hr, lim).l1, e2 = dam_run(200, hr, lim).l1, e3 = dam_run(400, hr, lim).l1;
      std::printf("[swe dam] h_r %.1f %-7s L1 %.3e %.3e %.3e  orders %.2f %.2f\n", hr, lim.c_str(), e1, e2, e3,
                  order(e1, e2), order(e2, e3));
      EXPECT_GT(order(e2, e3), 0.7) << hr << " " << lim;
      EXPECT_LT(e3, 0.01 * kHl * kL) << hr << " " << lim;
    }
}

TEST(ShallowWaterDamBreak, SspRungeKuttaOrdersOnTheNonlinearSystem) {
  // A smooth wave of amplitude 0.2 d on a periodic tank, first-order fluxes
  // (everything wet and subsonic: rhs is smooth), against rk4 at 1/32 of the
  // step: the temporal error of ssp_rk2 / ssp_rk3 halves by 2^2 / 2^3.
  const int nx = 50;
  const double h = 0.1, d = 0.5;
  Scene sc = test::scene_from(swe_toml(nx, 3, h, "[bathymetry]\ndepth = 0.5\n", "kind = \"periodic\""),
                              {"model.limiter=\"first_order\""});
  sc.time.t_end = 0.5;
  auto m = swe_model<double>(sc);
  auto init = [&](double* y) {
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < nx; ++i) y[j * nx + i] = 0.2 * d * std::sin(2 * M_PI * i / nx);
  };
  auto final_state = [&](const std::string& integ, double dt) {
    Scene s = sc;
    s.time.integrator = integ;
    s.time.dt = dt;
    return swe_run<double>(s, *m, {}, init);
  };
  const double dt0 = 0.5 * h / std::sqrt(9.81 * d);
  const auto ref = final_state("rk4", dt0 / 32);
  for (const auto& [name, p] : std::vector<std::pair<std::string, int>>{{"ssp_rk2", 2}, {"ssp_rk3", 3}}) {
    double e[2];
    for (int r = 0; r < 2; ++r) {
      const auto y = final_state(name, dt0 / (2 << r));
      e[r] = 0;
      for (std::size_t k = 0; k < y.size(); ++k) e[r] = std::max(e[r], std::abs(y[k] - ref[k]));
    }
    std::printf("[swe ssp] %s err %.3e %.3e order %.2f\n", name.c_str(), e[0], e[1], order(e[0], e[1]));
    EXPECT_GT(order(e[0], e[1]), p - 0.3) << name;
    EXPECT_LT(order(e[0], e[1]), p + 0.5) << name;
  }
}

}  // namespace
}  // namespace wavetank
