// The same problem for every method (the driver's constraint schedule): on
// the island / vertical-edge / moving-sphere scene, every convergent method
// converges to one solution. Moving constraints are imposed on the scene's
// schedule (every constraint_dt = 0.4), identical for own, SUNDIALS and GSL
// methods, so between two constraint times every method integrates the same
// smooth ODE and the fixed-step errors against a tight adaptive reference
// fall at each method's order. The dense-Jacobian methods run the same
// scene scaled to 8 x 8 against its own reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "integrators/registry.hpp"
#include "io/scene_io.hpp"
#include "run/driver.hpp"

namespace wavetank {
namespace {

// The 12 x 12 scene, or (small) the same scene scaled to 8 x 8 for the
// dense-Jacobian methods, whose every Jacobian is a dense LU.
Scene obstacles(bool small) {
  const char* src = std::getenv("WAVETANK_SOURCE");
  const std::string file = std::string(src ? src : ".") + "/tests/run/obstacles.toml";
  if (!small) return load_scene(file);
  const double f = 8.0 / 12.0;  // positions scale with the grid
  return load_scene_with(file, {{"grid.nx", 8LL},
                                {"grid.ny", 8LL},
                                {"constraint.0.center", std::vector<double>{3.6 * f, 6.0 * f}},
                                {"object.0.path", std::vector<std::vector<double>>{{0.0, 7.8 * f, 2.4 * f, 1.5},
                                                                                   {4.0, 7.8 * f, 9.6 * f, 1.5}}},
                                {"disturbance.0.center", std::vector<double>{3.6 * f, 9.0 * f}}});
}

bool dense(const std::string& name) { return find_integrator(name)->max_unknowns > 0; }

// Heights at t_end of `name` at step dt (fixed) or tolerance tol (adaptive).
std::vector<double> final_heights(const std::string& name, double dt, double tol, bool small,
                                  std::string* why = nullptr) {
  Scene sc = obstacles(small);
  sc.time.integrator = name;
  auto model = make_model<double>(sc);
  auto integ = make_integrator<double>(name);
  IntegratorConfig cfg = integrator_config(sc);
  cfg.dt = dt;
  cfg.rtol = tol;
  cfg.atol = tol;
  SnapshotHeights<double> snaps;
  const RunReport rep = run_observed<double>(sc, *model, *integ, cfg, &snaps);
  if (rep.status != RunStatus::completed || snaps.heights.size() != 1) {
    if (why) *why = rep.message;
    return {};
  }
  return snaps.heights[0];
}

double rel_l2(const std::vector<double>& a, const std::vector<double>& b) {
  double num = 0, den = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    num += (a[k] - b[k]) * (a[k] - b[k]);
    den += b[k] * b[k];
  }
  return std::sqrt(num / den);
}

struct Reference {
  std::vector<double> z;
  double floor = 0;  // the difference of two independent tight references
};

Reference make_reference(bool small) {
  Reference out;
  out.z = final_heights("arkode_erk_fehlberg", 0.4, 1e-12, small);
  const auto z2 = final_heights("gsl_rk8pd", 0.4, 1e-12, small);
  out.floor = rel_l2(z2, out.z);
  return out;
}
const Reference& reference(bool small) {
  static const Reference big = make_reference(false), little = make_reference(true);
  return small ? little : big;
}

TEST(ConstraintSchedule, TwoTightReferencesAgree) {
  for (bool small : {false, true}) {
    const Reference& r = reference(small);
    ASSERT_FALSE(r.z.empty());
    std::printf("[obstacles%s] reference floor (fehlberg vs rk8pd at 1e-12): %.3e\n", small ? " 8x8" : "", r.floor);
    EXPECT_LT(r.floor, 1e-8);
  }
}

class FixedStepOnObstacles : public ::testing::TestWithParam<std::string> {};

TEST_P(FixedStepOnObstacles, ConvergesToTheReferenceAtItsOrder) {
  const IntegratorInfo* info = find_integrator(GetParam());
  ASSERT_NE(info, nullptr);
  const bool small = dense(GetParam());
  const Reference& ref = reference(small);
  const int p = info->order;
  // dt ladders divide the constraint interval 0.4; higher orders start
  // coarser so the finest judged errors stay above the reference floor
  const double dt0 = p == 1 ? 0.05 : p == 2 ? 0.1 : p <= 4 ? 0.2 : 0.4;
  double e[3];
  for (int r = 0; r < 3; ++r) {
    std::string why;
    const auto z = final_heights(GetParam(), dt0 / (1 << r), 0, small, &why);
    ASSERT_FALSE(z.empty()) << GetParam() << " at dt " << dt0 / (1 << r) << ": " << why;
    e[r] = rel_l2(z, ref.z);
  }
  int r = 2;
  while (r > 1 && e[r] < 100 * ref.floor) --r;  // the finest pair clear of the floor
  const double measured = std::log2(e[r - 1] / e[r]);
  std::printf("[obstacles] %-34s order %d  dt %.4g/2^k  err %.3e %.3e %.3e  measured %.2f\n", GetParam().c_str(), p,
              dt0, e[0], e[1], e[2], measured);
  ASSERT_GT(e[r], 100 * ref.floor) << "errors too close to the reference floor";
  // As in the linear-mode order test: one halving in the asymptotic range
  // gives the order within 0.3 (the next error term is O(omega dt) relative).
  // Orders above 6 are not resolvable here: the pairs clear of the floor have
  // omega_max dt ~ 0.3-0.5 (in-plane modes), where an 8th-order table's next
  // terms are not small; the same table shows ~6.6 on this scene without the
  // sphere, so that is the problem's frequency content, not the schedule. It
  // must converge at least as fast as order 6 allows.
  EXPECT_GE(measured, std::min(p, 6) - 0.3) << GetParam();
}

std::vector<std::string> convergent_fixed_step() {
  std::vector<std::string> v;
  for (const auto& i : integrator_registry())
    if (!i.adaptive && i.name != "symplectic_euler_fused") v.push_back(i.name);  // the fused stepper refuses objects
  return v;
}

INSTANTIATE_TEST_SUITE_P(Registry, FixedStepOnObstacles, ::testing::ValuesIn(convergent_fixed_step()),
                         [](const auto& p) { return p.param; });

class AdaptiveOnObstacles : public ::testing::TestWithParam<std::string> {};

TEST_P(AdaptiveOnObstacles, ConvergesToTheReferenceAsTheToleranceFalls) {
  const bool small = dense(GetParam());
  const Reference& ref = reference(small);
  std::string why;
  const auto z4 = final_heights(GetParam(), 0.4, 1e-4, small, &why);
  ASSERT_FALSE(z4.empty()) << why;
  const auto z8 = final_heights(GetParam(), 0.4, 1e-8, small, &why);
  ASSERT_FALSE(z8.empty()) << why;
  const double e4 = rel_l2(z4, ref.z), e8 = rel_l2(z8, ref.z);
  std::printf("[obstacles] %-34s err(1e-4) %.3e  err(1e-8) %.3e\n", GetParam().c_str(), e4, e8);
  // local error control: 4 decades of tolerance must buy at least one of
  // error (unless the loose run already sits at the reference floor, as
  // extrapolation methods do), and the tight run must be close to the one solution
  EXPECT_LT(e8, std::max(0.1 * e4, 100 * ref.floor)) << GetParam();
  EXPECT_LT(e8, 1e-4) << GetParam();
}

std::vector<std::string> adaptive() {
  std::vector<std::string> v;
  for (const auto& i : integrator_registry())
    if (i.adaptive) v.push_back(i.name);
  return v;
}

INSTANTIATE_TEST_SUITE_P(Registry, AdaptiveOnObstacles, ::testing::ValuesIn(adaptive()),
                         [](const auto& p) { return p.param; });

}  // namespace
}  // namespace wavetank
