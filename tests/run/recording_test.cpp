// Recording never changes what is simulated: a fixed-step method takes the
// same steps whatever series_dt and snapshot times ask for (times between
// steps are recorded at the end of the step that passes them), so the state
// at every step time is bit-identical across recording settings; adaptive
// methods stop at every output time and say so.
#include <gtest/gtest.h>

#include "integrators/registry.hpp"
#include "io/scene_io.hpp"
#include "run/driver.hpp"

namespace wavetank {
namespace {

Scene fig4(const Overrides& ov) {
  const char* src = std::getenv("WAVETANK_SOURCE");
  return load_scene_with(std::string(src ? src : ".") + "/experiments/scenes/paper_fig4.toml", ov);
}

struct Frames {
  std::vector<double> t;
  std::vector<long> step;
  std::vector<std::vector<double>> z;
  RunReport rep;
};

Frames record(const Scene& sc, const std::string& integ = "symplectic_euler") {
  Scene s = sc;
  s.time.integrator = integ;
  auto model = make_model<double>(s);
  auto in = make_integrator<double>(integ);
  Frames f;
  CallbackObserver<double> obs([&](const Sample<double>& smp) {
    if (!(smp.what & kSnapshot)) return true;
    f.t.push_back(smp.t);
    f.step.push_back(smp.step);
    std::vector<double> z(model->nodes());
    model->heights(smp.y, z.data());
    f.z.push_back(std::move(z));
    return true;
  });
  f.rep = run_observed<double>(s, *model, *in, integrator_config(s), &obs);
  return f;
}

TEST(Recording, OffGridOutputTimesLeaveTheStepsAlone) {
  // dt 0.4: snapshots on the step grid, then the same run with series rows
  // every 1.0 and snapshots between steps (issue: series_dt = 1.0 used to
  // insert shortened steps, 120 instead of 100, and move the maximum height)
  const std::vector<double> on = {4.0, 8.0, 12.0, 40.0};
  const Frames a = record(fig4({{"record.snapshots", on}}));
  const Frames b = record(fig4({{"record.series_dt", 1.0}, {"record.snapshots", std::vector<double>{1.1, 4.0, 7.3, 8.0, 12.0, 40.0}}}));
  ASSERT_EQ(a.rep.status, RunStatus::completed);
  ASSERT_EQ(b.rep.status, RunStatus::completed);
  EXPECT_EQ(a.rep.steps, 100);
  EXPECT_EQ(b.rep.steps, 100);  // the same steps
  EXPECT_GT(b.rep.off_grid_records, 0);
  // the on-grid frames of b are a's, bit for bit
  const std::vector<int> in_b = {1, 3, 4, 5};
  for (std::size_t q = 0; q < on.size(); ++q) {
    EXPECT_EQ(b.t[in_b[q]], on[q]);
    EXPECT_EQ(b.step[in_b[q]], a.step[q]);
    EXPECT_EQ(b.z[in_b[q]], a.z[q]) << "frame at t = " << on[q];
  }
  // off-grid requests are recorded at the end of the step that passes them
  EXPECT_DOUBLE_EQ(b.t[0], 1.2);
  EXPECT_EQ(b.step[0], 3);
  EXPECT_DOUBLE_EQ(b.t[2], 7.6);
  EXPECT_EQ(b.step[2], 19);
}

TEST(Recording, EveryRecordingSettingGivesTheSameFinalState) {
  const Frames base = record(fig4({{"record.snapshots", std::vector<double>{40.0}}}));
  for (double sdt : {0.0, 0.4, 0.7, 1.0, 3.3, 40.0}) {
    const Frames f = record(fig4({{"record.series_dt", sdt}, {"record.snapshots", std::vector<double>{0.5, 13.37, 40.0}}}));
    ASSERT_EQ(f.z.size(), 3u);
    EXPECT_EQ(f.z.back(), base.z.back()) << "series_dt " << sdt;
    EXPECT_EQ(f.rep.steps, base.rep.steps) << "series_dt " << sdt;
  }
}

TEST(Recording, AdaptiveMethodsSayTheyStopAtOutputTimes) {
  const Frames f = record(fig4({{"time.t_end", 4.0}, {"record.snapshots", std::vector<double>{1.1, 4.0}}}), "cvode_bdf");
  ASSERT_EQ(f.rep.status, RunStatus::completed);
  EXPECT_DOUBLE_EQ(f.t[0], 1.1);  // at the requested time itself
  EXPECT_NE(f.rep.recording.find("stops at every output time"), std::string::npos);
  const Frames g = record(fig4({{"time.t_end", 4.0}, {"record.snapshots", std::vector<double>{4.0}}}));
  EXPECT_NE(g.rep.recording.find("at step ends"), std::string::npos);
}

}  // namespace
}  // namespace wavetank
