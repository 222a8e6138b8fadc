// View-dependent adaptive triangulation of the parametric surface x(u, v)
// (paper, "View-dependent adaptive triangulation"): a restricted quadtree
// over the grid's parameter square [0, nx-1] x [0, ny-1], adapted as the
// paper did in two ways:
//  (1) the error is measured on the deformed 3-D surface: for a node p_ij
//      not kept, the screen distance between its true position x_ij and the
//      position the covering triangle interpolates at (i, j) (camera.hpp),
//      so folded, non-single-valued surfaces are handled;
//  (2) general nx, ny (the paper's 50 x 50 is not 2^k + 1): each level
//      splits every index interval at its integer midpoint, and an interval
//      of one cell passes unchanged to the next level, so quads at one level
//      form a tensor-product partition and every vertex is a grid node. The
//      surface boundary is the parameter square's outline (no neighbour, no
//      extra vertex); seams between levels are closed by the restricted
//      quadtree rule (a split quad forces the parents of its same-level edge
//      neighbours to split, so neighbouring leaves differ by <= 1 level) and
//      each leaf is fanned through the midpoints its finer neighbours share:
//      no cracks, no T-junctions.
// Bound: a node is dropped only if its screen error is < tau_px (strict), so
// tau_px = 0 gives the full grid, 2 (nx-1)(ny-1) triangles. The bound is
// checked on the triangles actually emitted and leaves that violate it are
// split until none does; it holds by construction, not by an estimate.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "surface/camera.hpp"

namespace wavetank {

// Triangles over node indices k = j nx + i, counter-clockwise in (u, v).
struct TriMesh {
  int nx = 0, ny = 0;
  std::vector<std::array<int, 3>> tris;
  std::size_t triangles() const { return tris.size(); }
};

// The paper's full triangulation: cell (i, j) -> (p_ij, p_i+1j, p_ij+1),
// (p_ij+1, p_i+1j, p_i+1j+1).
TriMesh full_triangulation(int nx, int ny);

struct LodStats {
  int passes = 0;       // emit/check rounds until the bound held
  int leaves = 0;
  int levels = 0;
};

class AdaptiveTriangulator {
 public:
  AdaptiveTriangulator(int nx, int ny);  // nx, ny >= 2
  // pos3: absolute node positions, 3 per node (Model::positions).
  TriMesh build(const double* pos3, const Camera& cam, double tau_px, LodStats* stats = nullptr);

 private:
  struct Level {
    std::vector<std::array<int, 2>> I, J;  // index intervals [lo, hi]
    std::vector<int> parent_i, parent_j;   // into the previous level
    std::vector<std::uint8_t> split;
    std::vector<std::int8_t> wants;        // -1 unknown, 0/1: 2-triangle error >= tau
  };
  int quad(int d, int a, int b) const { return b * static_cast<int>(levels_[d].I.size()) + a; }
  bool active(int d, int a, int b) const;
  void force_split(int d, int a, int b);
  bool wants_split(int d, int a, int b);
  bool refine_sweep();
  // Appends the leaf's triangles; returns false if a dropped node breaks the bound.
  bool emit_leaf(int d, int a, int b, std::vector<std::array<int, 3>>& out, bool check);

  int nx_, ny_;
  std::vector<Level> levels_;
  const double* pos_ = nullptr;
  const Camera* cam_ = nullptr;
  double tau_ = 0;
};

}  // namespace wavetank
