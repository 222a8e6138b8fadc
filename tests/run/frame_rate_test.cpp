// Frame-rate independence: a viewer (app/view/view.cpp) asks the driver for
// the simulated time each frame should show (Driver::advance_until) and the
// driver takes whole steps of the scene's dt to get there, stopping at the
// end of the step that reaches it. So the state at a simulated time must not
// depend on how that time was sliced: 30, 60 or 144 frames per simulated
// time unit give the same state as one call, bit for bit, for every kind of
// method (explicit, the splittings, the real-time methods, the trigonometric
// one, an implicit one and an adaptive one, which stops at the same event
// times whatever the slices).
#include <gtest/gtest.h>

#include <cstring>

#include "integrators/registry.hpp"
#include "io/scene_io.hpp"
#include "run/driver.hpp"

namespace wavetank {
namespace {

Scene viewer_scene(const std::string& integrator) {
  const char* src = std::getenv("WAVETANK_SOURCE");
  Scene sc = load_scene_with(std::string(src ? src : ".") + "/experiments/scenes/paper_fig4.toml",
                             {{"grid.nx", 24LL},
                              {"grid.ny", 24LL},
                              {"disturbance.0.center", std::vector<double>{12.0, 12.0}},
                              {"record.probes", std::vector<std::vector<double>>{}},
                              {"record.snapshots", std::vector<double>{}}});
  // as the viewer runs it: no end in sight, an event at every dt (its stops), nothing recorded
  sc.time.integrator = integrator;
  sc.time.t_end = 1e5;
  sc.record.series_dt = 0;
  sc.time.rtol = 1e-6;
  sc.time.atol = 1e-9;
  return sc;
}

// The state after advancing to simulated time T in slices of 1/fps (fps = 0:
// one call to T). Also returns the time the driver stands at.
std::vector<double> advance(const std::string& integrator, double fps, double T, double* t_at) {
  const Scene sc = viewer_scene(integrator);
  auto model = make_model<double>(sc);
  auto integ = make_integrator<double>(integrator);
  Driver<double> d(sc, *model, *integ);
  d.start();
  if (fps > 0) {
    const long frames = static_cast<long>(std::llround(T * fps));
    for (long f = 1; f <= frames; ++f) EXPECT_TRUE(d.advance_until(static_cast<double>(f) / fps));
  } else {
    EXPECT_TRUE(d.advance_until(T));
  }
  *t_at = d.time();
  return std::vector<double>(d.state(), d.state() + model->state_size());
}

class FrameRate : public ::testing::TestWithParam<std::string> {};

TEST_P(FrameRate, TheStateAtASimulatedTimeDoesNotDependOnTheFrameRate) {
  // T = 12 is on the dt = 0.4 grid: every slicing ends exactly there
  const double T = 12.0;
  double t_ref = 0;
  const auto ref = advance(GetParam(), 0, T, &t_ref);
  EXPECT_DOUBLE_EQ(t_ref, T);
  for (double fps : {30.0, 60.0, 144.0}) {
    double t = 0;
    const auto y = advance(GetParam(), fps, T, &t);
    ASSERT_EQ(y.size(), ref.size());
    EXPECT_EQ(t, t_ref) << GetParam() << " at " << fps << " frames per time unit";
    EXPECT_EQ(std::memcmp(y.data(), ref.data(), y.size() * sizeof(double)), 0)
        << GetParam() << ": the state differs at " << fps << " frames per time unit";
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, FrameRate,
                         ::testing::Values("symplectic_euler", "velocity_verlet", "blanes_moan4", "xpbd", "local_global",
                                           "gautschi", "backward_euler", "cvode_bdf"),
                         [](const auto& p) { return p.param; });

}  // namespace
}  // namespace wavetank
