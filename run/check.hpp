// Everything that can be refused before a run starts, in one place: the
// scene (io/scene_io: keys, ranges, cross-key rules, what the model
// supports) and whether the scene's integrator can run its model (name,
// precision, a second-order split on a first-order model, a dense solver's
// size limit). Throws SceneError naming the key; nothing is written, no work
// is done.
#pragma once
#include "models/scene.hpp"

namespace wavetank {

void check_runnable(const Scene& scene);

}  // namespace wavetank
