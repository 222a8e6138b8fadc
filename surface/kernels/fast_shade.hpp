// The rest of the paper's per-node pass: vertex normals and diffuse colours
// in float, for the state the fused stepper leaves (paper, "one pass per
// step computes, for each node, everything from the resultant force to the
// normal and the colour of the vertex"; its 4.8 ms step includes them).
//   normal  n = du x dv / |du x dv|, du = p(i+1,j) - p(i-1,j),
//           dv = p(i,j+1) - p(i,j-1) (paper Fig. 7; one-sided at open
//           edges, wrapped at periodic ones: the same rule as Model::normals),
//           (0, 0, 1) where du x dv = 0;
//   colour  rgb_c = min(1, base_c (ambient + diffuse max(0, n . l)))
//           (surface/shading.hpp's diffuse_colours).
// Float positions p = rest + displacement, 1/|du x dv| from rsqrt + one
// Newton step where the build has AVX2 / AVX-512 (relative error about
// 2^-22), else 1/sqrt; float subnormals flushed to zero (flush.hpp).
// tests/kernels/shade_test.cpp bounds the difference from Model::normals
// and diffuse_colours.
#pragma once
#include <cstddef>

#include "models/params.hpp"

namespace wavetank::kernels {

struct ShadeLight {
  float dir[3] = {-0.4f, -0.5f, 0.77f};  // towards the light (normalised by the constructor of FastShade)
  float base[3] = {0.15f, 0.45f, 0.85f};
  float ambient = 0.25f, diffuse = 0.75f;
};

class FastShade {
 public:
  // throws std::invalid_argument for a zero or non-finite light direction
  FastShade(const ModelParams& p, const ShadeLight& light = {});
  // x: the model's displacement block (components 3: ux, uy, uz, each nodes
  // long; components 1: heights only). n: 3 x nodes (nx, ny, nz, SoA); rgb:
  // 3 x nodes (r, g, b, SoA) or nullptr for normals only.
  void run(const float* x, int components, float* n, float* rgb) const;

 private:
  int nx_, ny_;
  float h_;
  bool px_, py_;
  ShadeLight L_;
};

}  // namespace wavetank::kernels
