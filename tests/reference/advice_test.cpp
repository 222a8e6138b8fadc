// advise's predicted error against the measured one, on a closed basin with
// each kind of wall: the prediction carries the scene's initial surface in
// the tank's modes (DCT-I for half_cell walls through the edge nodes, DCT-II
// for vertical walls half a cell beyond them) with the model's omega; the
// measurement runs the model through the driver and compares with the
// linear-water reference. For the height-field models below both operators
// are diagonal in the same cosine basis and velocity Verlet's per-mode map is
// exact, so the two differ only by what the prediction approximates: the
// continuous Gaussian's transform for the sampled one (aliasing below
// exp(-(pi R / h)^2 / 2) ~ 3e-9 at R = 0.5 m, h = 0.25 m) and the hump's wall
// images (exp(-(3 m / R)^2 / 2) ~ 2e-8). A basis in the wrong place (the
// walls through the edge nodes for a vertical edge) misses by far more.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "integrators/registry.hpp"
#include "models/registry.hpp"
#include "reference/linear_reference.hpp"
#include "reference/model_advice.hpp"
#include "run/driver.hpp"

namespace wavetank {
namespace {

double measured_rel_l2(const Scene& sc) {
  auto model = make_model<double>(sc);
  auto integ = make_integrator<double>(sc.time.integrator);
  SnapshotHeights<double> snaps;
  const RunReport rep = run_observed<double>(sc, *model, *integ, integrator_config(sc), &snaps);
  EXPECT_EQ(rep.status, RunStatus::completed) << rep.message;
  WaterMapping wm;
  wm.metres_per_h = sc.params.h;  // the scene is in metres
  wm.seconds_per_unit = 1.0;
  wm.depth_m = sc.bathymetry.depth;
  wm.water.g = sc.water.g;
  wm.water.sigma = sc.water.sigma_over_rho * wm.water.rho;
  LinearReference ref(sc, ReferenceKind::water, wm);
  const int nx = sc.params.nx, ny = sc.params.ny;
  std::vector<double> zr(sc.params.nodes()), vr(zr.size());
  double e = 0;
  for (std::size_t s = 0; s < snaps.times.size(); ++s) {
    if (snaps.times[s] <= 0) continue;
    ref.state_at(snaps.times[s], zr.data(), vr.data());
    double e2 = 0, r2 = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        // the inner product the basis is orthogonal in: half weight on the
        // edge nodes of a half_cell axis (trapezoid), full on a vertical one
        double w = 1;
        if (sc.params.edges[0] == EdgeKind::half_cell && (i == 0 || i == nx - 1)) w *= 0.5;
        if (sc.params.edges[2] == EdgeKind::half_cell && (j == 0 || j == ny - 1)) w *= 0.5;
        const std::size_t k = static_cast<std::size_t>(j) * nx + i;
        e2 += w * (snaps.heights[s][k] - zr[k]) * (snaps.heights[s][k] - zr[k]);
        r2 += w * zr[k] * zr[k];
      }
    e = std::max(e, std::sqrt(e2 / r2));
  }
  return e;
}

TEST(Advice, PredictionMatchesMeasurementForEachWall) {
  const char* src = std::getenv("WAVETANK_SOURCE");
  ASSERT_NE(src, nullptr) << "WAVETANK_SOURCE unset";
  const std::string path = std::string(src) + "/experiments/models/scenes/basin.toml";
  int compared = 0;
  for (const char* wall : {"half_cell", "vertical"})
    for (const auto& setup : water_setups()) {
      if (setup.model != "wave_equation" && setup.model != "iwave") continue;
      const double t_end = 4.0;
      Scene sc = setup_scene(path, setup, 0.25, {{"time.t_end", t_end}, {"boundary.kind", std::string(wall)}});
      std::string rule;
      sc.time.dt = stable_dt(sc, setup, t_end / 4, &rule);
      sc.record.snapshots = {t_end / 4, t_end / 2, 3 * t_end / 4, t_end};
      const ErrorPrediction pred = predict_error(sc, setup, sc.time.dt);
      ASSERT_TRUE(std::isfinite(pred.err_rel_l2)) << wall << " " << setup.label << ": " << pred.note;
      const double meas = measured_rel_l2(sc);
      EXPECT_NEAR(pred.err_rel_l2 / meas, 1.0, 1e-6) << wall << " " << setup.label;
      ++compared;
    }
  EXPECT_GE(compared, 6);  // two walls x (two wave-equation stencils, two iWave forms)
}

}  // namespace
}  // namespace wavetank
