// Empirical orders of accuracy against the exact linear-mode solution
// (tests/integrators/linear_mode.hpp): every fixed-step method in the
// registry, and error-versus-tolerance for every adaptive one. A method that
// is exact in time on the linear lattice (IntegratorInfo::exact_linear: the
// trigonometric method) has no order there: it is checked exact at large
// steps, and its order is measured on the same lattice at an amplitude
// where the nonlinear remainder matters.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "tests/integrators/linear_mode.hpp"

namespace wavetank {
namespace {

using test::LinearModeProblem;

// The state at t_end of method `name` with step dt (or tolerance rtol),
// started from the two modes scaled to amplitude `amp`.
AlignedVector<double> run_state(const std::string& name, IntegratorConfig cfg, double t_end, double amp) {
  // one stop, at t_end: the driver's only events are t = 0 and t_end
  Scene sc = LinearModeProblem::scene();
  sc.time.t_end = t_end;
  sc.record.series_dt = t_end;
  auto model = make_second_order_model<double>(sc);
  auto integ = make_integrator<double>(name);
  Driver<double> d(sc, *model, *integ, cfg);
  LinearModeProblem::initial(d.state());
  for (std::size_t i = 0; i < model->state_size(); ++i) d.state()[i] *= amp / LinearModeProblem::amp;
  const RunReport& rep = d.run();
  EXPECT_EQ(rep.status, RunStatus::completed) << name << ": " << rep.message;
  return d.state_vector();
}

// error at t = 10 of method `name` with step dt (or tolerance rtol)
double run_error(const std::string& name, IntegratorConfig cfg, double t_end = 10.0) {
  const auto y = run_state(name, cfg, t_end, LinearModeProblem::amp);
  return LinearModeProblem::error(y.data(), t_end);
}

TEST(LinearMode, ModelAccelerationIsMinusOmegaSquaredTimesTheMode) {
  // Checks the exact solution's premise: each plane wave is an eigenvector
  // of the model's (linearised) operator with the docs/theory.md s.2 omega^2.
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
    if (!i.adaptive && !i.exact_linear) v.push_back(i.name);
  return v;
}
std::vector<std::string> exact_linear_names() {
  std::vector<std::string> v;
  for (const auto& i : integrator_registry())
    if (i.exact_linear) v.push_back(i.name);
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

class ExactLinear : public ::testing::TestWithParam<std::string> {};

TEST_P(ExactLinear, ExactInTimeOnTheLinearModeAtAnyStep) {
  // The linear part is propagated exactly and the remainder g is the
  // nonlinearity, O((A/h)^2 s/(1-s)) ~ 1e-15 relative here: the error is
  // the solution's floor (round-off ~1e-14 of A, see linear_mode.hpp)
  // whatever the step. 1e-11 leaves a factor 1000 for the transforms'
  // round-off over the steps; an order-p method at dt 0.4 is above 1e-4.
  for (double dt : {0.4, 2.0, 10.0}) {
    IntegratorConfig cfg;
    cfg.dt = dt;
    const double e = run_error(GetParam(), cfg);
    std::printf("[exact] %-20s dt %5.1f  err %.3e\n", GetParam().c_str(), dt, e);
    EXPECT_LT(e, 1e-11) << GetParam() << " at dt " << dt;
  }
  IntegratorConfig vv;
  vv.dt = 0.4;
  EXPECT_GT(run_error("velocity_verlet", vv), 1e-4) << "the comparison must be able to fail";
}

TEST_P(ExactLinear, MeasuredOrderOnTheNonlinearLattice) {
  // The same lattice at amplitude A = 0.05 h: the nonlinear remainder
  // changes the solution by ~1e-2 of A over t = 10, and its treatment sets
  // the error. Reference: GSL rk8pd at rtol 1e-13 (cross-checked by ARKODE
  // Fehlberg 7(8): they agree to ~2e-14 of A, far below the errors judged).
  // The method is second order for g != 0 (one-step Gautschi form, GNI
  // XIII.2); as for the fixed-step orders, one halving in the asymptotic
  // range gives the order within 0.3.
  const auto* info = find_integrator(GetParam());
  ASSERT_NE(info, nullptr);
  const double amp = 0.05, T = 10.0;
  IntegratorConfig rc;
  rc.dt = 0.4;
  rc.rtol = 1e-13;
  rc.atol = 1e-13 * amp;
  const auto ref = run_state("gsl_rk8pd", rc, T, amp);
  const auto ref2 = run_state("arkode_erk_fehlberg", rc, T, amp);
  const int N = LinearModeProblem::n * LinearModeProblem::n;
  auto err = [&](const AlignedVector<double>& y) {
    double e = 0;
    for (int k = 0; k < N; ++k) e = std::max(e, std::abs(y[k] - ref[k]) / amp);
    return e;
  };
  const double floor = err(ref2);
  double e[4];
  for (int r = 0; r < 4; ++r) {
    IntegratorConfig cfg;
    cfg.dt = 0.4 / (1 << r);
    e[r] = err(run_state(GetParam(), cfg, T, amp));
  }
  const double measured = std::log2(e[2] / e[3]);
  std::printf("[order] %-34s order %d (nonlinear lattice, A 0.05)  err %.3e %.3e %.3e %.3e  measured %.3f  floor %.1e\n",
              GetParam().c_str(), info->order, e[0], e[1], e[2], e[3], measured, floor);
  ASSERT_GT(e[3], 1000 * floor) << "errors too close to the reference";
  EXPECT_GE(measured, info->order - 0.3);
  EXPECT_LE(measured, info->order + 1.3);
}

INSTANTIATE_TEST_SUITE_P(Registry, ExactLinear, ::testing::ValuesIn(exact_linear_names()),
                         [](const auto& p) { return p.param; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ExactLinear);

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
