// The paper's "simplified diffuse lighting": per-vertex colour from the
// four-neighbour vertex normal n (Model::normals, paper Fig. 7),
//   colour = base * (ambient + diffuse * max(0, n . l)),
// computed on the CPU once per vertex, as the paper folds it into its single
// per-node pass; the rasteriser then interpolates (Gouraud).
#pragma once
#include <array>
#include <vector>

namespace wavetank {

struct Lighting {
  std::array<double, 3> light_dir{-0.4, -0.5, 0.77};  // towards the light (normalised on use)
  std::array<double, 3> base{0.15, 0.45, 0.85};       // water colour
  double ambient = 0.25;
  double diffuse = 0.75;
};

// rgb (3 per node, in [0, 1]) from unit normals (3 per node).
std::vector<float> diffuse_colours(const double* normals3, std::size_t nodes, const Lighting& light = {});

}  // namespace wavetank
