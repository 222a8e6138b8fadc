// Independent checks of a triangulation of the parameter square, used by the
// tests and the surface_lod experiment (they know nothing of the quadtree):
//  - topology: every edge is shared by exactly two triangles, or lies on the
//    square's boundary and belongs to one (a crack or a T-junction leaves an
//    interior edge with one triangle); triangles are counter-clockwise in
//    (u, v) and their areas sum to the square's, (nx-1)(ny-1);
//  - error: every node that is not a vertex lies in some triangle, and its
//    screen error against that triangle's interpolation (camera.hpp).
#pragma once
#include "surface/adaptive_mesh.hpp"

namespace wavetank {

struct MeshTopology {
  long edges = 0;           // distinct edges
  long boundary_edges = 0;  // on the square's outline, one triangle each
  long bad_edges = 0;       // any other use count: cracks, T-junctions, overlaps
  long non_ccw = 0;         // triangles with area <= 0 in (u, v)
  double param_area = 0;    // sum of (u, v) areas
  bool ok(const TriMesh& m) const;
};
MeshTopology check_topology(const TriMesh& m);

struct DroppedError {
  long kept = 0, dropped = 0, uncovered = 0;  // uncovered: dropped nodes in no triangle
  double max_px = 0, mean_px = 0;             // over dropped nodes (0 when none)
};
// Per dropped node the error of the first triangle that contains it.
DroppedError dropped_error(const TriMesh& m, const double* pos3, const Camera& cam);

}  // namespace wavetank
