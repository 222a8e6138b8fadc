// Every registered integrator, by name: runs a scene with fixed and
// vertical-only constraints, a moving object and a disturbance, and the
// constraints hold; statistics are reported; failures come back as outcomes.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::scene_from;

// 8 x 8 keeps the dense-Jacobian methods (N = 384 unknowns) cheap.
Scene constrained_scene(const std::string& integrator) {
  return scene_from(R"(
[grid]
nx = 8
ny = 8
[boundary]
kind = "fixed"
east = "vertical"
[time]
dt = 0.2
t_end = 1.0
rtol = 1e-6
atol = 1e-9
[[constraint]]
kind = "fixed"
shape = "disc"
center = [5.0, 5.0]
radius = 0.5
[[constraint]]
kind = "vertical"
shape = "rect"
min = [1.0, 4.0]
max = [2.0, 6.0]
[[disturbance]]
center = [2.0, 2.0]
radius = 1.0
amplitude = 0.5
direction = [0.3, 0.2, 1.0]
[[object]]
shape = "sphere"
radius = 1.5
path = [[0.0, 3.5, 3.0, 1.5], [1.0, 3.5, 3.0, 1.0]]
)",
                    {"time.integrator=\"" + integrator + "\""});
}

template <class T>
void check_constraints_hold(const std::string& name) {
  const Scene sc = constrained_scene(name);
  auto m = make_model<T>(sc);
  auto integ = make_integrator<T>(name);
  AlignedVector<T> y;
  const auto rep = run_scene(sc, *m, *integ, integrator_config(sc), nullptr, &y);
  ASSERT_EQ(rep.status, RunStatus::completed) << name << ": " << rep.message;
  ASSERT_EQ(y.size(), m->state_size());
  const std::size_t n = m->nodes();
  const auto& c = m->constraints();
  ASSERT_FALSE(c.fixed_nodes().empty());
  ASSERT_FALSE(c.vertical_nodes().empty());
  for (int k : c.fixed_nodes())
    for (int comp = 0; comp < 3; ++comp) {
      EXPECT_EQ(y[comp * n + k], T(0)) << name;
      EXPECT_EQ(y[3 * n + comp * n + k], T(0)) << name;
    }
  for (int k : c.vertical_nodes())
    for (int comp = 0; comp < 2; ++comp) EXPECT_EQ(y[comp * n + k], T(0)) << name;
  // no node is inside the object at t_end (the driver re-imposes it every dt
  // and at t_end), and some nodes sit on its lower surface
  int touching = 0;
  const auto& obj = c.objects().at(0);
  const double t_end = sc.time.t_end, h = m->params().h;
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) {
      const int k = j * 8 + i;
      if (c.kind(k) == NodeKind::fixed) continue;  // held nodes stay put under objects too
      double zlo, zhi;
      if (!obj.lower_surface(t_end, i * h + double(y[k]), j * h + double(y[n + k]), zlo, zhi)) continue;
      const double z = double(y[2 * n + k]);
      const double tol = 1e-6 * (1 + std::abs(zlo));  // float rounding of the pushed value
      EXPECT_FALSE(z > zlo + tol && z < zhi) << name << " node " << k << " inside the object";
      if (std::abs(z - zlo) <= tol) ++touching;
    }
  EXPECT_GT(touching, 0) << name;
  EXPECT_GT(rep.stats.steps, 0) << name;
  EXPECT_GT(rep.stats.rhs_evals, 0) << name;
  const auto* info = find_integrator(name);
  if (info->implicit && info->library != "gsl") {  // GSL exposes no Newton counters
    EXPECT_GT(rep.stats.nonlin_iters, 0) << name;
  }
  for (std::size_t d = 0; d < y.size(); ++d) ASSERT_TRUE(std::isfinite(double(y[d]))) << name;
}

class EveryIntegrator : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryIntegrator, RunsAConstrainedSceneWithAnObjectAndConstraintsHold) {
  check_constraints_hold<double>(GetParam());
  if (find_integrator(GetParam())->make_float) check_constraints_hold<float>(GetParam());
}

TEST_P(EveryIntegrator, StepLimitIsAnOutcomeNotACrash) {
  auto sc = constrained_scene(GetParam());
  auto m = make_model<double>(sc);
  auto integ = make_integrator<double>(GetParam());
  auto cfg = integrator_config(sc);
  cfg.max_steps = 3;
  const auto rep = run_scene(sc, *m, *integ, cfg, nullptr);
  EXPECT_EQ(rep.status, RunStatus::failed) << GetParam();
  EXPECT_NE(rep.message.find("step_limit"), std::string::npos) << rep.message;
  EXPECT_LT(rep.t_stop, sc.time.t_end);
  EXPECT_LE(rep.stats.steps, 3) << GetParam();
}

// every integrator that runs scenes with objects; symplectic_euler_fused
// refuses them by design (fused_adapter_test.cpp checks the refusal)
std::vector<std::string> all_names() {
  std::vector<std::string> v;
  for (const auto& i : integrator_registry())
    if (i.name != "symplectic_euler_fused") v.push_back(i.name);
  return v;
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryIntegrator, ::testing::ValuesIn(all_names()),
                         [](const auto& p) { return p.param; });

TEST(Registry, NamesAreUniqueAndPropertiesConsistent) {
  std::set<std::string> seen;
  for (const auto& i : integrator_registry()) {
    EXPECT_TRUE(seen.insert(i.name).second) << i.name;
    EXPECT_GE(i.order, 1);
    EXPECT_FALSE(i.summary.empty());
    EXPECT_TRUE(i.library == "wavetank" || i.library == "sundials" || i.library == "gsl") << i.library;
    EXPECT_EQ(make_integrator<double>(i.name)->name(), i.name);
  }
  EXPECT_THROW(make_integrator<double>("no_such_method"), std::invalid_argument);
}

TEST(Registry, SecondOrderSplitsAreRefusedOnAFirstOrderModelNamingTheKey) {
  // every model of this tree is second order, so the refusal is asked of the
  // check itself with a first-order model's answer (the driver's check.cpp
  // passes the model's own): each split is refused, naming time.integrator
  const Scene sc = constrained_scene("xpbd");
  long refused = 0;
  for (const auto& i : integrator_registry()) {
    if (!i.second_order) {
      EXPECT_NO_THROW(check_integrator_for(&i, i.name, sc, 6 * sc.params.nodes(), false)) << i.name;
      continue;
    }
    try {
      check_integrator_for(&i, i.name, sc, 6 * sc.params.nodes(), false);
      ADD_FAILURE() << i.name << " was not refused on a first-order model";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.key(), "time.integrator") << i.name;
      EXPECT_NE(std::string(e.what()).find(i.name), std::string::npos) << e.what();
      ++refused;
    }
  }
  // the splits of Integrators II are among them
  for (const char* n : {"yoshida4", "blanes_moan4", "xpbd", "xpbd_jacobi", "local_global", "gautschi",
                        "arkode_imex_ark436", "arkode_imex_ark436_fixed"})
    EXPECT_TRUE(find_integrator(n) && find_integrator(n)->second_order) << n;
  EXPECT_GE(refused, 8);
}

TEST(Failure, DenseJacobianOnALargeGridIsRefusedAsAnOutcome) {
  // 30 x 30 full model: 5400 unknowns > 2400, a 222 MiB dense matrix
  for (const char* name : {"cvode_bdf_dense", "gsl_msbdf", "gsl_bsimp"}) {
    auto sc = constrained_scene(name);
    sc.params.nx = sc.params.ny = 30;
    sc.objects.clear();
    sc.constraints.clear();
    auto m = make_model<double>(sc);
    auto integ = make_integrator<double>(name);
    const auto rep = run_scene(sc, *m, *integ, integrator_config(sc), nullptr);
    EXPECT_EQ(rep.status, RunStatus::failed) << name;
    EXPECT_NE(rep.message.find("small grids only"), std::string::npos) << rep.message;
  }
}

TEST(Failure, LibraryMessageIsCapturedIntoTheOutcome) {
  auto sc = constrained_scene("cvode_bdf");
  auto m = make_model<double>(sc);
  auto integ = make_integrator<double>("cvode_bdf");
  auto cfg = integrator_config(sc);
  cfg.max_steps = 5;
  const auto rep = run_scene(sc, *m, *integ, cfg, nullptr);
  EXPECT_EQ(rep.status, RunStatus::failed);
  EXPECT_NE(rep.message.find("CVODE"), std::string::npos) << rep.message;  // the handler's module::function: text
}

TEST(Failure, UnstableStepIsReportedAsUnstable) {
  // forward Euler amplifies every undamped mode by |1 + i omega dt| > 1 per
  // step; at dt = 1.0 the fast in-plane modes blow up within a few hundred steps
  auto sc = constrained_scene("forward_euler");
  sc.time.dt = 1.0;
  sc.time.t_end = 400.0;
  sc.objects.clear();
  auto m = make_model<double>(sc);
  auto integ = make_integrator<double>("forward_euler");
  const auto rep = run_scene(sc, *m, *integ, integrator_config(sc), nullptr);
  EXPECT_EQ(rep.status, RunStatus::unstable);
  EXPECT_NE(rep.message.find("unstable at step"), std::string::npos) << rep.message;
}

}  // namespace
}  // namespace wavetank
