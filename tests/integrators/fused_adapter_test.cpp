// symplectic_euler_fused (the registry adapter of the fused kernel) against
// the clear symplectic_euler, both through the driver run_scene: the kernel
// performs the clear path's operations in its order (fused_euler.hpp), so the
// final states must be EQUAL as values, no tolerance. dt = 0.5 is exact in
// binary, so both count the same steps; t_end = 60.25 adds a shorter last step.
// Scenes the kernel cannot run are refused as a failed run, not a crash.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

Scene shipped(const std::string& file, const std::vector<std::string>& o) {
  const char* src = std::getenv("WAVETANK_SOURCE");
  const std::string path = std::string(src ? src : ".") + "/experiments/scenes/" + file;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path + " (set WAVETANK_SOURCE)");
  std::stringstream ss;
  ss << in.rdbuf();
  return test::scene_from(ss.str(), o);
}
Scene paper(const std::vector<std::string>& o) { return shipped("paper_fig4.toml", o); }

template <class T>
AlignedVector<T> final_state(const Scene& sc, const std::string& name, RunReport* rep_out = nullptr) {
  auto m = make_model<T>(sc);
  auto integ = make_integrator<T>(name);
  AlignedVector<T> y;
  const RunReport rep = run_scene(sc, *m, *integ, integrator_config(sc), nullptr, &y);
  EXPECT_EQ(rep.status, RunStatus::completed) << name << ": " << rep.message;
  if (rep_out) *rep_out = rep;
  return y;
}

template <class T>
void expect_equal_to_clear(const Scene& sc) {
  RunReport rc, rf;
  const auto yc = final_state<T>(sc, "symplectic_euler", &rc);
  const auto yf = final_state<T>(sc, "symplectic_euler_fused", &rf);
  ASSERT_EQ(yc.size(), yf.size());
  EXPECT_EQ(rc.steps, rf.steps);
  int bad = 0;
  double moved = 0;
  for (std::size_t d = 0; d < yc.size(); ++d) {
    moved = std::max(moved, std::abs(double(yc[d])));
    if (yf[d] != yc[d] && bad++ < 3) ADD_FAILURE() << "state " << d << ": " << yf[d] << " vs " << yc[d];
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(moved, 1e-3);  // a moving surface, not zeros
}

TEST(FusedAdapter, PaperSceneEqualsSymplecticEulerBitwise) {
  const Scene sc = paper({"time.dt=0.5", "time.t_end=60.25"});
  expect_equal_to_clear<float>(sc);
  expect_equal_to_clear<double>(sc);
}

TEST(FusedAdapter, AllVerticalHeightModelEqualsSymplecticEulerBitwise) {
  // the paper's Fig. 6 scene (all nodes vertical-only) on the height-only model
  const Scene sc = shipped("paper_fig6_crossing.toml", {"time.dt=0.5", "time.t_end=40.25", "model.kind=\"height\""});
  expect_equal_to_clear<float>(sc);
  expect_equal_to_clear<double>(sc);
}

TEST(FusedAdapter, RefusesObjectsAsAFailedRun) {
  const Scene with_obj = test::scene_from(R"(
[grid]
nx = 12
ny = 12
[time]
dt = 0.2
t_end = 1.0
integrator = "symplectic_euler_fused"
[[object]]
shape = "sphere"
radius = 1.5
path = [[0.0, 5.0, 5.0, 1.5], [1.0, 6.0, 5.0, 1.0]]
)");
  auto m = make_model<double>(with_obj);
  auto integ = make_integrator<double>("symplectic_euler_fused");
  const RunReport rep = run_scene(with_obj, *m, *integ, integrator_config(with_obj), nullptr);
  EXPECT_EQ(rep.status, RunStatus::failed);
  EXPECT_NE(rep.message.find("does not support"), std::string::npos) << rep.message;
  EXPECT_NE(rep.message.find("objects"), std::string::npos) << rep.message;
}

TEST(FusedAdapter, StepLimitIsAnOutcome) {
  Scene sc = paper({"time.t_end=40.0"});
  auto m = make_model<float>(sc);
  auto integ = make_integrator<float>("symplectic_euler_fused");
  auto cfg = integrator_config(sc);
  cfg.max_steps = 70;  // more than one batch of 64, fewer than the 100 steps asked for
  const RunReport rep = run_scene(sc, *m, *integ, cfg, nullptr);
  EXPECT_EQ(rep.status, RunStatus::failed);
  EXPECT_NE(rep.message.find("step_limit"), std::string::npos) << rep.message;
  EXPECT_EQ(rep.stats.steps, 70);
}

}  // namespace
}  // namespace wavetank
