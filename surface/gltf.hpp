// glTF 2.0 export of a surface (Khronos, "glTF 2.0 Specification"), written
// by this file's own writer (no glTF library: the format is JSON plus one
// binary buffer), as a single binary .glb: a header, the JSON chunk and the
// BIN chunk. Blender, three.js and the Khronos sample viewer open it.
//
// One mesh of one triangle primitive: POSITION and NORMAL (float32) and
// uint32 indices, the positions in wavetank's coordinates (z up) under a
// node rotated -90 degrees about x, so that glTF's +y is wavetank's +z and
// the decoded data equal the result's. A sequence of S > 1 frames is one
// morph target per frame after the first (POSITION and NORMAL deltas from
// frame 0, the standard way to animate vertices in glTF) and one animation
// whose LINEAR sampler over the mesh weights holds, at each snapshot time,
// the weight 1 for that frame's target and 0 for all others: between two
// snapshots the surface is blended linearly, at a snapshot it is exact.
// glTF plays its times as seconds: one scene time unit is one second.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "surface/adaptive_mesh.hpp"

namespace wavetank {

// Fills frame k's positions and normals (3 per grid node, double); called
// twice per frame (the accessors' bounds come before the data in a .glb).
using GltfFrameSource = std::function<void(std::size_t k, std::vector<double>& pos3, std::vector<double>& nrm3)>;

// Writes PATH (directly: callers give a path from io::OutputFile). `times`
// are the frames' times (one frame: a still mesh, no animation); they must
// be >= 0 and strictly increasing as float32 (std::invalid_argument names
// the offending pair). Throws std::runtime_error on I/O failure.
void write_glb(const std::string& path, const TriMesh& mesh, const std::vector<double>& times,
               const GltfFrameSource& frame);
// Is PATH a .glb whose asset.generator is this writer's?
bool is_wavetank_glb(const std::string& path);

}  // namespace wavetank
