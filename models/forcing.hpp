// Disturbances (paper, "Disturbances"): a Gaussian bump sampled once on the
// grid into a table of (node, weight) and added to velocities or positions
// just before a step, or applied as an external force f_ext over a time window.
#pragma once
#include <vector>

#include "models/params.hpp"
#include "models/scene.hpp"

namespace wavetank {

struct GaussianTable {
  std::vector<int> nodes;
  std::vector<double> weights;  // amplitude * exp(-d^2 / (2 r^2))
  // noise only: three values (x, y, z) per entry that replace weight (the
  // model multiplies them by the direction as it does the weight)
  std::vector<double> per_component;
};

// Samples the bump of `d` on the grid; radius 0 means the nearest node only.
GaussianTable sample_gaussian(const ModelParams& p, const DisturbanceSpec& d);
// A step disturbance: amplitude on x >= center x (radius 0), else amplitude
// times the Gaussian's integral across x = center x, cut off at cutoff x
// radius behind it.
GaussianTable sample_step(const ModelParams& p, const DisturbanceSpec& d);
// A noise disturbance: the nodes of the Gaussian's reach (every node at
// radius 0), each with three independent uniform values in [-amplitude,
// amplitude] from a 64-bit Mersenne Twister seeded by d.seed (mapped to
// doubles by hand, so the values do not depend on the standard library).
GaussianTable sample_noise(const ModelParams& p, const DisturbanceSpec& d);

struct Forcing {
  struct Item {
    DisturbanceSpec spec;
    GaussianTable table;
  };
  std::vector<Item> impulses;  // velocity / position, applied by the driver at spec.t
  std::vector<Item> forces;    // external forces, active on [t, t + duration)

  Forcing(const ModelParams& p, const Scene& scene);
  bool any_force_active(double t) const;
};

}  // namespace wavetank
