// Feeds a reference through the result seam exactly like run_scene feeds a
// simulation: the same timeline (series rows every series_dt or dt, t_end,
// snapshots at record.snapshots), the same columns. Energies, momenta and
// positions are the scene model's (models/model.hpp) evaluated on the
// reference state (heights z, vertical velocities vz; in-plane displacement 0),
// so the two kinds of result compare column by column.
#pragma once
#include <functional>

#include "io/result.hpp"
#include "models/scene.hpp"

namespace wavetank {

using StateFn = std::function<void(double t, double* z, double* vz)>;

// Returns the number of snapshots written.
std::size_t record_reference(const Scene& scene, const StateFn& state, ResultSink& sink);

}  // namespace wavetank
