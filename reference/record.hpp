// Feeds a reference through the result seam exactly like the driver feeds a
// simulation: the same clock (run/schedule.hpp: series rows every series_dt
// or dt, snapshots, t_end, at the step ends a fixed-step run of the scene at
// time.dt records), the same columns. Energies, momenta and positions are the
// scene model's evaluated on the reference state (heights z, vertical
// velocities vz; in-plane displacement 0), so the two kinds of result
// compare column by column.
#pragma once
#include <functional>

#include "io/result.hpp"
#include "models/scene.hpp"

namespace wavetank {

using StateFn = std::function<void(double t, double* z, double* vz)>;

// Returns the number of snapshots written.
std::size_t record_reference(const Scene& scene, const StateFn& state, ResultSink& sink);

}  // namespace wavetank
