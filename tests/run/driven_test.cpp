// The driver's growth bound for runs driven from rest by wave makers (no
// disturbance, so no motion energy to measure growth against; run/driver.cpp
// kDrivenGrowth): a height that moves more than 1000 x the wave makers'
// amplitude stops the run as unstable. The case that needs it: iWave's P = 6
// kernel, whose symbol is negative near the grid's Nyquist wavenumber
// (docs/theory.md s.11), in a channel driven by a wave maker; the grid-scale
// modes the driven edge seeds grow at sqrt(g |min S_P|) (0.87 / s at h = 0.1 m,
// depth 0.5 m), past any bound within a minute. The same channel with the
// wave equation, and with a closed east wall (a cavity, the wave maker at its
// edge reflecting the returning waves back), stays bounded and completes.
#include <gtest/gtest.h>

#include "integrators/registry.hpp"
#include "io/scene_io.hpp"
#include "models/iwave_operator.hpp"
#include "run/driver.hpp"

namespace wavetank {
namespace {

Scene channel(const std::string& model, const std::string& east, double t_end) {
  return parse_scene("[grid]\nnx = 91\nny = 4\nh = 0.1\n[model]\nkind = \"" + model + "\"\n" +
                         (model == "iwave" ? "operator = \"kernel\"\nP = 6\ndispersion = \"finite_depth\"\n" : "") +
                         "[boundary]\nwest = \"vertical\"\neast = \"" + east +
                         "\"\nsouth = \"periodic\"\nnorth = \"periodic\"\nsponge_width = 3.0\nsponge_rate = 12.0\n"
                         "[bathymetry]\ndepth = 0.5\n[time]\ndt = 0.005\nt_end = " + std::to_string(t_end) +
                         "\nintegrator = \"velocity_verlet\"\n[record]\nseries_dt = 0.5\n"
                         "[[wavemaker]]\nedge = \"west\"\namplitude = 0.001\nperiod = 1.5\nramp = 3.0\n",
                     "t.toml");
}

RunReport run_channel(const Scene& sc) {
  auto model = make_model<double>(sc);
  auto integ = make_integrator<double>("velocity_verlet");
  return run_observed<double>(sc, *model, *integ, integrator_config(sc), nullptr);
}

TEST(DrivenRun, GrowingKernelModesAreStoppedAsUnstable) {
  // the premise: the P = 6 finite-depth kernel's symbol is negative at the
  // Nyquist wavenumber of this grid (growth, not oscillation, of those modes)
  IwaveOperatorSpec s;
  s.dispersion = IwaveDispersion::finite_depth;
  s.depth = 0.5;
  s.h = 0.1;
  s.P = 6;
  ASSERT_LT(kernel_symbol(iwave_kernel(s), s.h, 3.141592653589793 / s.h, 0.0), 0.0);
  const RunReport r = run_channel(channel("iwave", "absorbing", 60.0));
  EXPECT_EQ(r.status, RunStatus::unstable) << r.message;
  EXPECT_NE(r.message.find("wave makers' amplitude"), std::string::npos) << r.message;
  EXPECT_LT(r.t_stop, 60.0);
}

TEST(DrivenRun, BoundedDrivenRunsComplete) {
  // the wave equation into a sponge, and into a closed end (a cavity that
  // keeps every reflected wave: the largest linear response of a tank)
  for (const std::string east : {"absorbing", "vertical"}) {
    const RunReport r = run_channel(channel("wave_equation", east, 60.0));
    EXPECT_EQ(r.status, RunStatus::completed) << east << ": " << r.message;
  }
}

}  // namespace
}  // namespace wavetank
