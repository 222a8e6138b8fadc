// Mesh export for Blender / ParaView: Stanford PLY, ASCII or binary
// little-endian, vertices (x y z [nx ny nz] [red green blue]) and triangle
// faces (vertex_indices as uchar count + int indices). Only the vertices the
// triangles use are written (renumbered), so a simplified mesh is small.
// read_ply reads back what write_ply writes (both formats) for round trips.
#pragma once
#include <string>
#include <vector>

#include "surface/adaptive_mesh.hpp"

namespace wavetank {

struct PlyMesh {
  std::vector<double> positions;  // 3 per vertex
  std::vector<double> normals;    // 3 per vertex or empty
  std::vector<float> colours;     // rgb in [0, 1], 3 per vertex or empty
  std::vector<std::array<int, 3>> faces;
  std::size_t vertices() const { return positions.size() / 3; }
};

// Compacts (positions, normals, colours per grid node) to the mesh's vertices.
PlyMesh make_ply_mesh(const TriMesh& m, const double* pos3, const double* normals3 = nullptr,
                      const float* rgb = nullptr);
// Writes PATH (directly: callers that need an atomic or checked write give a
// path from io::OutputDir or io::OutputFile); the header carries the line
// "comment written by wavetank". Throws std::runtime_error on I/O failure.
void write_ply(const std::string& path, const PlyMesh& mesh, bool binary = true);
// Is PATH a PLY file whose header carries "comment written by wavetank"?
bool is_wavetank_ply(const std::string& path);
// Parses a PLY file written by write_ply (or any PLY with float/double x y z,
// optional nx ny nz / red green blue, and uchar/int triangle lists).
PlyMesh read_ply(const std::string& path);

}  // namespace wavetank
