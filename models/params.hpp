// Parameters of the spring-mass water surface (paper, "Model" and Table 1):
// an nx x ny grid of step h, uniform node mass m, spring stiffness c, damping
// gamma; side springs and (optionally) both cell diagonals; rest length
// s * rest geometry (s = 1 is the paper, s < 1 pre-tension, docs/theory.md s.2).
#pragma once
#include <array>
#include <string>

#include "models/inv_sqrt.hpp"

namespace wavetank {

// What an edge does. half_cell is the vertical-only edge with a mirror plane
// through the edge nodes: edge nodes carry half mass (corners a quarter) and
// edge-parallel springs half stiffness, which makes DCT-I exact (docs/theory.md s.3).
// absorbing is a reflecting (vertical-only) wall behind a sponge layer of
// width boundary.sponge_width in which waves are damped (models/water.hpp).
// free: the edge nodes are unconstrained and feel only their in-grid springs
// (nothing outside the grid pulls on them): an all-free grid is an isolated
// body whose linear and angular momenta are conserved.
enum class EdgeKind { fixed, vertical, periodic, half_cell, absorbing, free };

enum class Side { west = 0, east = 1, south = 2, north = 3 };  // i=0, i=nx-1, j=0, j=ny-1

struct ModelParams {
  // Neutral zeros: the defaults (the paper's Table 1) are declared once, in
  // the scene key table; a ModelParams meant to run comes from a scene.
  int nx = 0;
  int ny = 0;
  double h = 0;
  double m = 0;
  double c = 0;
  double gamma = 0;
  double s = 0;
  bool diagonals = false;
  std::array<EdgeKind, 4> edges{EdgeKind::fixed, EdgeKind::fixed, EdgeKind::fixed, EdgeKind::fixed};
  InvSqrtKind inv_sqrt = InvSqrtKind::exact;
  int newton_iterations = 0;
  // false: stretch l - L formed without cancellation (docs/theory.md);
  // true: the paper's rewrite f = c (1 - L/l)(x_j - x_i), cancellation and all.
  bool paper_stretch = false;

  EdgeKind edge(Side side) const { return edges[static_cast<int>(side)]; }
  bool periodic_x() const { return edge(Side::west) == EdgeKind::periodic; }
  bool periodic_y() const { return edge(Side::south) == EdgeKind::periodic; }
  int nodes() const { return nx * ny; }
};

const char* to_string(EdgeKind k);
const char* to_string(InvSqrtKind k);
bool parse_edge_kind(const std::string& s, EdgeKind& out);

}  // namespace wavetank
