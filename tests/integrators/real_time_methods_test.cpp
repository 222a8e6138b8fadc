// What the real-time-graphics methods promise (integrators/xpbd.hpp,
// integrators/local_global.hpp): the limit of their iterations, checked one
// step at a time against backward Euler (Newton to 1e-10, the implicit Euler
// step of the same model with the damping implicit), and the local-global
// solver's one factorisation per step size.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::scene_from;

// 10 x 10, fixed edges, pre-tensioned (s = 0.9) or the paper's s = 1, the
// height model or the full one; no disturbance: the state is set by hand.
Scene grid(const std::string& model, double s) {
  return scene_from("[grid]\nnx = 10\nny = 10\n[model]\nkind = \"" + model + "\"\ns = " + std::to_string(s) +
                    "\n[boundary]\nkind = \"fixed\"\n" +
                    (model == "height" ? "[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n" : ""));
}

// One step of size h of `name` from a smooth bump in heights and vertical
// velocities (and an in-plane swirl for the full model); returns x0 and x1.
struct Step {
  std::vector<double> x0, x1;
  IntegratorStats stats;
};
Step one_step(Scene sc, const std::string& name, double h, long long iterations) {
  sc.time.integrator = name;
  sc.time.dt = h;
  sc.time.t_end = h;
  sc.record.series_dt = h;
  if (iterations > 0) sc.integrator_options["iterations"] = iterations;
  auto m = make_second_order_model<double>(sc);
  auto in = make_integrator<double>(name);
  Driver<double> d(sc, *m, *in, integrator_config(sc));
  const std::size_t n = m->nodes(), nd = m->ndof();
  const bool full = m->components() == 3;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      const double r2 = (i - 4.5) * (i - 4.5) + (j - 4.5) * (j - 4.5);
      const std::size_t k = static_cast<std::size_t>(j * 10 + i), z = (full ? 2 * n : 0) + k;
      d.state()[z] = 0.3 * std::exp(-r2 / 4);
      d.state()[nd + z] = 0.2 * std::exp(-r2 / 3);
      if (full) {
        d.state()[k] = 0.05 * std::exp(-r2 / 5) * (i - 4.5) / 3;
        d.state()[nd + n + k] = 0.05 * std::exp(-r2 / 5);
      }
    }
  d.start();  // constraints imposed: the state the step starts from
  Step s;
  s.x0.assign(d.state(), d.state() + nd);
  const RunReport& rep = d.run();
  EXPECT_EQ(rep.status, RunStatus::completed) << name << ": " << rep.message;
  s.x1.assign(d.state(), d.state() + nd);
  s.stats = rep.stats;
  return s;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

struct Model {
  const char* kind;
  double s;
};
const Model kModels[] = {{"height", 0.9}, {"height", 1.0}, {"spring_mass", 0.9}, {"spring_mass", 1.0}};

class XpbdLimit : public ::testing::TestWithParam<std::string> {};

TEST_P(XpbdLimit, ConvergesToBackwardEulerUpToTheFourthPowerOfTheStep) {
  // xpbd.hpp: the iteration's fixed point solves C + alpha~ lambda = 0 with
  // M'(x - x~) = sum of grad C dlambda over the iterates, which differs from
  // backward Euler's grad C(x) lambda by O(h^4) (bond turning during the
  // iteration x dlambda), against O(h^2) for the step itself. So:
  //  - the iteration converges: 2000 and 4000 sweeps agree to round-off;
  //  - |x_xpbd - x_BE| falls like h^4: one halving at h = 0.1 -> 0.05 gives
  //    the exponent within 0.5 (the next term is O(h) relative);
  //  - it is not zero: XPBD's limit is not backward Euler (the difference is
  //    far above BE's Newton tolerance 1e-10 of the step at h = 0.1).
  for (const auto& md : kModels) {
    const Scene sc = grid(md.kind, md.s);
    double d[3], step[3];
    const double hs[3] = {0.2, 0.1, 0.05};
    for (int r = 0; r < 3; ++r) {
      const Step be = one_step(sc, "backward_euler", hs[r], 0);
      const Step a = one_step(sc, GetParam(), hs[r], 4000), b = one_step(sc, GetParam(), hs[r], 2000);
      step[r] = max_diff(be.x1, be.x0);
      d[r] = max_diff(a.x1, be.x1);
      EXPECT_LT(max_diff(a.x1, b.x1), 1e-12 * step[r]) << md.kind << " s " << md.s << " h " << hs[r] << ": not converged";
    }
    const double p = std::log2(d[1] / d[2]);
    std::printf("[xpbd limit] %-12s %-11s s %.1f  |x - x_BE| / |step| = %.2e %.2e %.2e (h 0.2, 0.1, 0.05)  exponent %.2f\n",
                GetParam().c_str(), md.kind, md.s, d[0] / step[0], d[1] / step[1], d[2] / step[2], p);
    EXPECT_GT(p, 3.5) << md.kind << " s " << md.s;
    EXPECT_LT(p, 4.5) << md.kind << " s " << md.s;
    EXPECT_GT(d[1], 1e-8 * step[1]) << "XPBD's limit is not backward Euler";
  }
}

INSTANTIATE_TEST_SUITE_P(Both, XpbdLimit, ::testing::Values("xpbd", "xpbd_jacobi"), [](const auto& p) { return p.param; });

TEST(LocalGlobal, ConvergesToTheBackwardEulerStep) {
  // local_global.hpp: block coordinate descent on backward Euler's
  // variational form; at its fixed point the local-global gradient is the
  // model's force, so the limit is the backward Euler step itself, to BE's
  // Newton tolerance (1e-10 relative per iteration; 1e-9 of the step here).
  // One iteration is far from it (a check that the comparison can fail).
  for (const auto& md : kModels) {
    const Scene sc = grid(md.kind, md.s);
    for (double h : {0.8, 0.2}) {
      const Step be = one_step(sc, "backward_euler", h, 0);
      const Step lg = one_step(sc, "local_global", h, 500), lg1 = one_step(sc, "local_global", h, 1);
      const double step = max_diff(be.x1, be.x0), d = max_diff(lg.x1, be.x1), d1 = max_diff(lg1.x1, be.x1);
      std::printf("[local-global limit] %-11s s %.1f h %.1f  |x - x_BE| / |step| = %.2e (500 it), %.2e (1 it)\n", md.kind,
                  md.s, h, d / step, d1 / step);
      EXPECT_LT(d, 1e-9 * step) << md.kind << " s " << md.s << " h " << h;
      EXPECT_GT(d1, 1e-6 * step) << md.kind << " s " << md.s << " h " << h;
    }
  }
}

TEST(LocalGlobal, FactorisesOncePerStepSize) {
  // jac_evals counts factorisations of M' + h^2 L: one for a whole run at a
  // constant dt (events on the step grid), a second one when the driver
  // shortens a step to land on an off-grid event (t_end = 10.1, dt 0.4).
  Scene sc = scene_from(
      "[grid]\nnx = 12\nny = 12\n[time]\nintegrator = \"local_global\"\ndt = 0.4\nt_end = 40.0\n"
      "[[disturbance]]\ncenter = [5.5, 5.5]\nradius = 2.0\namplitude = 1.0\n[record]\nseries_dt = 0.4\n");
  auto m = make_model<double>(sc);
  auto in = make_integrator<double>("local_global");
  RunReport rep = run_scene(sc, *m, *in, integrator_config(sc), nullptr);
  ASSERT_EQ(rep.status, RunStatus::completed) << rep.message;
  EXPECT_EQ(rep.stats.steps, 100);
  EXPECT_EQ(rep.stats.jac_evals, 1);
  sc.time.t_end = 10.1;
  sc.record.series_dt = 10.1;
  auto in2 = make_integrator<double>("local_global");
  rep = run_scene(sc, *m, *in2, integrator_config(sc), nullptr);
  ASSERT_EQ(rep.status, RunStatus::completed) << rep.message;
  EXPECT_EQ(rep.stats.jac_evals, 2);
}

}  // namespace
}  // namespace wavetank
