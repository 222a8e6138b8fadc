// The free edge (boundary kind "free"): edge nodes feel only their in-grid
// springs, so an all-free, undamped, unconstrained grid is an isolated body.
// Symplectic Euler (kick v += dt f(x)/m, then drift x += dt v) conserves its
// linear momentum P and its angular momentum L about any point exactly in
// exact arithmetic, for this lattice's forces:
//   P' - P = dt sum_k f_k = 0            (each spring adds f to one end, -f to the other)
//   L' - L = sum m x' x v' - m x x v = sum m (x + dt v') x v' - m x x v
//          = sum m x x (v' - v) = dt sum x_k x f_k = 0
// (x x v' with v' - v = dt f / m; the last sum vanishes because each spring's
// pair of forces is central: parallel to x_b - x_a, so x_a x f + x_b x (-f)
// = (x_a - x_b) x f = 0; equal masses are not needed). Only round-off is left:
// per step each sum is off by a few ulps of its terms' magnitude, so the drift
// after N steps stays below ~ N eps sum |terms|; the bounds below are 64 times
// that (a real violation, e.g. a held edge, is many orders larger: checked).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

const char* kFree =
    "[grid]\nnx = 11\nny = 8\n[model]\ngamma = 0.0\n[boundary]\nkind = \"free\"\n[record]\nsnapshots = []\n";

struct Drift {
  double p = 0, l = 0;  // max |P - P0|, |L - L0| over the components and steps
  double p_bound = 0, l_bound = 0;
  RunReport rep;
};

// A generic moving state (random displacements and velocities in 3-D, so P and
// L are both non-zero), `steps` steps of `integ`, the momenta at every step.
Drift momentum_drift(const std::string& kind, const std::string& integ, long steps) {
  Scene sc = test::scene_from(kFree, {"boundary.kind=\"" + kind + "\""});
  sc.time.integrator = integ;
  sc.time.dt = 0.1;
  sc.time.t_end = sc.time.dt * steps;
  sc.record.series_dt = sc.time.dt;
  auto model = make_second_order_model<double>(sc);
  auto in = make_integrator<double>(integ);
  const std::size_t nd = model->ndof(), n = model->nodes();
  Drift out;
  Momentum m0;
  bool first = true;
  CallbackObserver<double> obs([&](const Sample<double>& s) {
    const Momentum m = s.model.momentum(s.y);
    if (first) m0 = m, first = false;
    for (int c = 0; c < 3; ++c) {
      out.p = std::max(out.p, std::abs(m.linear[c] - m0.linear[c]));
      out.l = std::max(out.l, std::abs(m.angular[c] - m0.angular[c]));
    }
    return true;
  });
  Driver<double> d(sc, *model, *in, &obs);
  const auto y0 = test::random_vector<double>(2 * nd, 0.05, 17);
  std::copy(y0.begin(), y0.end(), d.state());
  // round-off scales: no node is faster than v_max = sqrt(2 E / m) (s = 1:
  // the potential is >= 0, so E bounds every node's kinetic energy), none
  // farther from the origin than the grid's diagonal plus a displacement
  const double e = model->energy(d.state()).total(), mass = sc.params.m;
  const double v_max = std::sqrt(2 * e / mass);
  const double r_max = std::hypot((sc.params.nx - 1) * sc.params.h, (sc.params.ny - 1) * sc.params.h) + 1.0;
  const double eps = std::numeric_limits<double>::epsilon();
  out.p_bound = 64 * steps * eps * n * mass * v_max;
  out.l_bound = out.p_bound * r_max;
  out.rep = d.run();
  return out;
}

TEST(FreeEdge, AllFreeGridConservesLinearAndAngularMomentum) {
  for (const std::string integ : {"symplectic_euler", "symplectic_euler_fused", "velocity_verlet"}) {
    const Drift r = momentum_drift("free", integ, 2000);
    ASSERT_EQ(r.rep.status, RunStatus::completed) << integ << ": " << r.rep.message;
    EXPECT_LT(r.p, r.p_bound) << integ;
    EXPECT_LT(r.l, r.l_bound) << integ;
  }
}

TEST(FreeEdge, HeldEdgesBreakTheConservationTheTestMeasures) {
  // the same run with fixed or vertical-only edges: the walls exchange
  // momentum with the grid, orders of magnitude past the round-off bound
  for (const std::string kind : {"fixed", "vertical"}) {
    const Drift r = momentum_drift(kind, "symplectic_euler", 2000);
    ASSERT_EQ(r.rep.status, RunStatus::completed) << kind << ": " << r.rep.message;
    EXPECT_GT(r.p, 1e3 * r.p_bound) << kind;
    EXPECT_GT(r.l, 1e3 * r.l_bound) << kind;
  }
}

TEST(FreeEdge, EveryComponentIsFree) {
  // a free edge holds nothing: every component of every node is free
  const Scene sc = test::scene_from(kFree);
  auto model = make_second_order_model<double>(sc);
  for (std::size_t d = 0; d < model->ndof(); ++d) EXPECT_TRUE(model->is_free(d)) << d;
}

TEST(FreeEdge, RefusedByModelsWithoutIt) {
  // the height-field models have no free edge: refused before any work, naming the key
  for (const std::string kind : {"wave_equation", "iwave", "shallow_water"}) {
    try {
      const Scene sc = test::scene_from("[grid]\nnx = 11\nny = 8\n[boundary]\nkind = \"free\"\n",
                                        {"model.kind=\"" + kind + "\""});
      validate_scene(sc);
      ADD_FAILURE() << kind << " accepted a free edge";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.key().rfind("boundary.", 0), 0u) << kind << ": " << e.key() << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("'free'"), std::string::npos) << kind << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace wavetank
