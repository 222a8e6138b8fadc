// Helpers of the shallow-water tests: scenes in a few lines, runs through the
// driver with an observer of every step.
#pragma once
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "integrators/registry.hpp"
#include "io/scene_io.hpp"
#include "models/shallow_water.hpp"
#include "run/driver.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank::test {

// A tank of nx x ny cells of side h, walls unless `boundary` says otherwise.
inline std::string swe_toml(int nx, int ny, double h, const std::string& extra = "",
                            const std::string& boundary = "kind = \"vertical\"") {
  return "[grid]\nnx = " + std::to_string(nx) + "\nny = " + std::to_string(ny) + "\nh = " + std::to_string(h) +
         "\n[model]\nkind = \"shallow_water\"\n[boundary]\n" + boundary +
         "\n[time]\nintegrator = \"ssp_rk3\"\ndt = 0.001\nt_end = 0.1\n[record]\npositions = false\n" + extra;
}

// A 30 x 30 tank (walls in x, periodic in y) over a mapped bottom: a 2-D
// mound that rises out of the water as a dry island in the middle.
inline Scene mound_island_scene(const std::vector<std::string>& overrides) {
  Scene sc = scene_from(swe_toml(30, 30, 0.1, "", "kind = \"vertical\"\nsouth = \"periodic\"\nnorth = \"periodic\""),
                        overrides);
  sc.bathymetry.kind = BathymetryKind::map;
  sc.bathymetry.depth = 0.5;
  sc.bathymetry.shallow = -0.3;
  sc.bathymetry.map.resize(30 * 30);
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 30; ++i) sc.bathymetry.map[j * 30 + i] = std::exp(-((i - 15) * (i - 15) + (j - 12) * (j - 12)) / 20.0);
  return sc;
}

template <class T>
std::unique_ptr<ShallowWaterModel<T>> swe_model(const Scene& sc) {
  auto m = make_model<T>(sc);
  return std::unique_ptr<ShallowWaterModel<T>>(static_cast<ShallowWaterModel<T>*>(m.release()));
}

// Runs sc with its integrator from the still state (plus the scene's
// disturbances), or from `init` when given; `each` sees every step's state.
// Returns the final state.
template <class T>
AlignedVector<T> swe_run(const Scene& sc, const ShallowWaterModel<T>& m,
                         const std::function<void(double, const T*)>& each = {},
                         const std::function<void(T*)>& init = {}) {
  auto integ = make_integrator<T>(sc.time.integrator);
  CallbackObserver<T> obs([&](const Sample<T>& s) {
    if (each) each(s.t, s.y);
    return true;
  });
  Scene run = sc;
  run.record.series_dt = 0;  // every step
  Driver<T> d(run, m, *integ, &obs);
  if (init) init(d.state());
  const RunReport& rep = d.run();
  EXPECT_EQ(rep.status, RunStatus::completed) << rep.message;
  return d.state_vector();
}

}  // namespace wavetank::test
