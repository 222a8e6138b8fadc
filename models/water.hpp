// The scene features the water models share, as fields on the grid:
//   depth_field        the still-water depth d(x, y) from [bathymetry];
//   sponge_rate_field  the extra damping rate of the absorbing edges' sponge
//                      layers: 0 outside, rate (1 - dist / width)^2 inside
//                      (dist from the wall), the largest where layers meet;
//   Wavemaker          the prescribed elevation of an edge driven by a
//                      [[wavemaker]] (a plane wave train of the model's own
//                      dispersion) and its time derivative.
// Node (i, j) sits at (i h, j h); every field is node-major (k = j nx + i).
#pragma once
#include <functional>
#include <vector>

#include "models/scene.hpp"

namespace wavetank {

std::vector<double> depth_field(const Scene& scene);

// Empty when no edge is absorbing.
std::vector<double> sponge_rate_field(const Scene& scene);
bool has_absorbing_edge(const ModelParams& p);

class Wavemaker {
 public:
  // k_of_omega: the model's wavenumber for angular frequency omega (its own
  // dispersion relation), used for the phase along an oblique edge.
  Wavemaker(const ModelParams& p, const WavemakerSpec& spec, const std::function<double(double)>& k_of_omega);
  // The driven nodes (the edge's row or column) and, for each, its
  // coordinate s along the edge.
  const std::vector<int>& nodes() const { return nodes_; }
  double eta(double t, std::size_t q) const;      // elevation of driven node q
  double eta_dot(double t, std::size_t q) const;  // its time derivative
  const WavemakerSpec& spec() const { return spec_; }

 private:
  double ramp(double t) const;
  double ramp_dot(double t) const;
  WavemakerSpec spec_;
  double omega_ = 0, ks_ = 0;
  std::vector<int> nodes_;
  std::vector<double> s_;
};

}  // namespace wavetank
