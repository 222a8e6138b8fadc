// Empirical orders of accuracy against the exact linear-mode solution
// (tests/integrators/linear_mode.hpp): every fixed-step method in the
// registry, and error-versus-tolerance for every adaptive one.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "tests/integrators/linear_mode.hpp"

namespace wavetank {
namespace {

using test::LinearModeProblem;

// error at t = 10 of method `name` with step dt (or tolerance rtol)
double run_error(const std::string& name, IntegratorConfig cfg, double t_end = 10.0) {
  // one stop, at t_end: the driver's only events are t = 0 and t_end
  Scene sc = LinearModeProblem::scene();
  sc.time.t_end = t_end;
  sc.record.series_dt = t_end;
  auto model = make_second_order_model<double>(sc);
  auto integ = make_integrator<double>(name);
  Driver<double> d(sc, *model, *integ, cfg);
  LinearModeProblem::initial(d.state());
  const RunReport& rep = d.run();
  EXPECT_EQ(rep.status, RunStatus::completed) << name << ": " << rep.message;
  const auto& y = d.state_vector();
  return LinearModeProblem::error(y.data(), t_end);
}

TEST(LinearMode, ModelAccelerationIsMinusOmegaSquaredTimesTheMode) {
  // Checks the exact solution's premise: each plane wave is an eigenvector
  // of the model's (linearised) operator with the physics.md s.2 omega^2.
  const Scene sc = LinearModeProblem::scene(0.0);
  auto model = make_second_order_model<double>(sc);
  const int N = LinearModeProblem::n * LinearModeProblem::n;
  for (const auto& md : LinearModeProblem::modes) {
    AlignedVector<double> x(N), v(N, 0.0), a(N);
    for (int k = 0; k < N; ++k) x[k] = LinearModeProblem::amp * LinearModeProblem::shape(md, k);
    model->accel(0.0, x.data(), v.data(), a.data());
    const double w2 = LinearModeProblem::omega2(md);
    // nonlinear part relative ~1e-15 (see linear_mode.hpp), round-off ~1e-16 relative
    for (int k = 0; k < N; ++k) EXPECT_NEAR(a[k], -w2 * x[k], 1e-12 * w2 * LinearModeProblem::amp);
  }
}

class FixedStepOrder : public ::testing::TestWithParam<std::string> {};

TEST_P(FixedStepOrder, MeasuredOrderMatchesTheMethod) {
  const auto* info = find_integrator(GetParam());
  ASSERT_NE(info, nullptr);
  // Base steps put omega_max dt (omega_max = 1.07) in or near the
  // asymptotic range; four halvings, and the finest pair whose finer error
  // is above 1e-13 of the amplitude is judged. The floor below it: round-off,
  // ~eps x stages x steps ~ 1e-14 relative here (the arithmetic scales with
  // A), and the O((A/h)^2 s/(1-s)) ~ 1e-15 nonlinearity at A = 1e-8 h.
  const int p = info->order;
  const double dt0 = p == 1 ? 0.05 : p == 2 ? 0.2 : p <= 4 ? 0.4 : 0.625;
  double e[4];
  for (int r = 0; r < 4; ++r) {
    IntegratorConfig cfg;
    cfg.dt = dt0 / (1 << r);
    e[r] = run_error(info->name, cfg);
  }
  int r = 3;
  while (r > 1 && e[r] < 1e-13) --r;
  const double measured = std::log2(e[r - 1] / e[r]);
  std::printf("[order] %-34s order %d  dt %.4g/2^k  err %.3e %.3e %.3e %.3e  measured %.3f (dt %.4g)\n",
              info->name.c_str(), p, dt0, e[0], e[1], e[2], e[3], measured, dt0 / (1 << r));
  ASSERT_GT(e[r], 1e-13) << "errors too close to the exact solution's floor";
  // The next error term is O(omega dt) relative to the leading one, so one
  // halving in the asymptotic range gives the order within 0.3. On a linear
  // constant-coefficient problem a Runge-Kutta method's error is that of its
  // stability function R(z) against e^z, which for some tables agrees beyond
  // the classical order p (Bogacki-Shampine: 3.3, Dormand-Prince: 5.8 here):
  // the order may exceed p, never fall short of it.
  EXPECT_GE(measured, p - 0.3) << info->name;
  EXPECT_LE(measured, p + 1.3) << info->name;
}

std::vector<std::string> fixed_step_names() {
  std::vector<std::string> v;
  for (const auto& i : integrator_registry())
    if (!i.adaptive) v.push_back(i.name);
  return v;
}
std::vector<std::string> adaptive_names() {
  std::vector<std::string> v;
  for (const auto& i : integrator_registry())
    if (i.adaptive) v.push_back(i.name);
  return v;
}

INSTANTIATE_TEST_SUITE_P(Registry, FixedStepOrder, ::testing::ValuesIn(fixed_step_names()),
                         [](const auto& p) { return p.param; });

class AdaptiveTolerance : public ::testing::TestWithParam<std::string> {};

TEST_P(AdaptiveTolerance, ErrorFallsAsTheToleranceFalls) {
  // atol is scaled to the amplitude so that it is the relative tolerance of
  // the motion; 4 decades of tolerance must buy at least 1 decade of error
  // (local control does not bound the global error, but it must shrink it).
  double e[2];
  const double tol[2] = {1e-4, 1e-8};
  for (int r = 0; r < 2; ++r) {
    IntegratorConfig cfg;
    cfg.dt = 0.4;
    cfg.rtol = tol[r];
    cfg.atol = tol[r] * LinearModeProblem::amp;
    e[r] = run_error(GetParam(), cfg);
  }
  std::printf("[tolerance] %-32s err(1e-4) %.3e  err(1e-8) %.3e\n", GetParam().c_str(), e[0], e[1]);
  EXPECT_LT(e[1], 0.1 * e[0]) << GetParam();
  EXPECT_LT(e[1], 1e-4) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Registry, AdaptiveTolerance, ::testing::ValuesIn(adaptive_names()),
                         [](const auto& p) { return p.param; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(AdaptiveTolerance);

}  // namespace
}  // namespace wavetank
