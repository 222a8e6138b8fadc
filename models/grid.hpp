// The implicit connectivity of the paper's grid: node (i, j) -> index
// k = j nx + i; springs along cell sides and both cell diagonals. Only node
// data are stored; springs are enumerated from (i, j) (paper, "Model").
#pragma once
#include <cmath>

#include "models/params.hpp"

namespace wavetank {

inline int node_index(const ModelParams& p, int i, int j) { return j * p.nx + i; }

// One spring: nodes a -> b, rest bond vector (dx, dy) in the plane (the rest
// geometry; the rest LENGTH is s * |(dx, dy)|), stiffness factor (1, or 1/2
// for edge-parallel springs on a half-cell edge).
struct Spring {
  int a, b;
  double dx, dy;
  double factor;
};

// Calls fn(const Spring&) for every spring once, in a fixed order (node by
// node: east, north, north-east, north-west). Periodic axes wrap.
template <class Fn>
void for_each_spring(const ModelParams& p, Fn&& fn) {
  const int nx = p.nx, ny = p.ny;
  const bool px = p.periodic_x(), py = p.periodic_y();
  const bool half_w = p.edge(Side::west) == EdgeKind::half_cell;
  const bool half_e = p.edge(Side::east) == EdgeKind::half_cell;
  const bool half_s = p.edge(Side::south) == EdgeKind::half_cell;
  const bool half_n = p.edge(Side::north) == EdgeKind::half_cell;
  const double h = p.h;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = j * nx + i;
      const bool has_e = px || i + 1 < nx;
      const bool has_n = py || j + 1 < ny;
      const int ie = (i + 1) % nx, jn = (j + 1) % ny, iw = (i + nx - 1) % nx;
      if (has_e) {
        double f = 1.0;
        if ((j == 0 && half_s) || (j == ny - 1 && half_n)) f = 0.5;
        fn(Spring{a, j * nx + ie, h, 0.0, f});
      }
      if (has_n) {
        double f = 1.0;
        if ((i == 0 && half_w) || (i == nx - 1 && half_e)) f = 0.5;
        fn(Spring{a, jn * nx + i, 0.0, h, f});
      }
      if (p.diagonals && has_n) {
        if (has_e) fn(Spring{a, jn * nx + ie, h, h, 1.0});
        if (px || i > 0) fn(Spring{a, jn * nx + iw, -h, h, 1.0});
      }
    }
  }
}

// Mass factor of a node: 1, or 1/2 on a half-cell edge (1/4 at a corner of two).
inline double mass_factor(const ModelParams& p, int i, int j) {
  double f = 1.0;
  if ((i == 0 && p.edge(Side::west) == EdgeKind::half_cell) ||
      (i == p.nx - 1 && p.edge(Side::east) == EdgeKind::half_cell))
    f *= 0.5;
  if ((j == 0 && p.edge(Side::south) == EdgeKind::half_cell) ||
      (j == p.ny - 1 && p.edge(Side::north) == EdgeKind::half_cell))
    f *= 0.5;
  return f;
}

inline bool has_half_cell(const ModelParams& p) {
  for (auto e : p.edges)
    if (e == EdgeKind::half_cell) return true;
  return false;
}

}  // namespace wavetank
