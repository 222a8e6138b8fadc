// Helpers of the shallow-water tests: scenes in a few lines, runs through the
// driver with an observer of every step.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "integrators/registry.hpp"
#include "io/scene_io.hpp"
#include "models/shallow_water.hpp"
#include "run/driver.hpp"

namespace wavetank::test {

// A tank of nx x ny cells of side h, walls unless `boundary` says otherwise.
inline std::string swe_toml(int nx, int ny, double h, const std::string& extra = "",
                            const std::string& boundary = "kind = \"vertical\"") {
  return "[grid]\nnx = " + std::to_string(nx) + "\nny = " + std::to_string(ny) + "\nh = " + std::to_string(h) +
         "\n[model]\nkind = \"shallow_water\"\n[boundary]\n" + boundary +
         "\n[time]\nintegrator = \"ssp_rk3\"\ndt = 0.001\nt_end = 0.1\n[record]\npositions = false\n" + extra;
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
