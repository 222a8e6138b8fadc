// Single-valuedness of the surface: the paper's triangles (p_ij, p_i+1j,
// p_ij+1) and (p_ij+1, p_i+1j, p_i+1j+1), projected on the horizontal plane,
// keep their orientation while the surface is a height field z(x, y); a
// triangle whose projected signed area is <= 0 means the surface folded over
// (the non-single-valued profile of the paper's "explosion", Fig. 5).
#pragma once
#include <cstddef>

#include "models/params.hpp"

namespace wavetank {

// Calls fn(i, j, upper, area) for every folded triangle: cell (i, j), upper =
// false for (p_ij, p_i+1j, p_ij+1), true for (p_ij+1, p_i+1j, p_i+1j+1);
// area: its projected signed area (<= 0; h^2 / 2 at rest).
// positions: absolute, 3 per node, node-major (as Model::positions writes).
template <class Fn>
void for_each_folded_triangle(const ModelParams& p, const double* pos, Fn&& fn) {
  auto P = [&](int i, int j) { return pos + 3 * (static_cast<std::size_t>(j) * p.nx + i); };
  auto area = [](const double* a, const double* b, const double* c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  };
  for (int j = 0; j + 1 < p.ny; ++j)
    for (int i = 0; i + 1 < p.nx; ++i) {
      const double lo = area(P(i, j), P(i + 1, j), P(i, j + 1));
      if (lo <= 0) fn(i, j, false, 0.5 * lo);
      const double up = area(P(i, j + 1), P(i + 1, j), P(i + 1, j + 1));
      if (up <= 0) fn(i, j, true, 0.5 * up);
    }
}

inline long count_folded_triangles(const ModelParams& p, const double* pos) {
  long folded = 0;
  for_each_folded_triangle(p, pos, [&](int, int, bool, double) { ++folded; });
  return folded;
}

}  // namespace wavetank
