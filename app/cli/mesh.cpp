// `wavetank mesh RESULT --snapshot K --out FILE.ply`: any snapshot of a
// result directory as a triangle mesh (the paper's two triangles per cell
// over the absolute node positions of positions.npy, with vertex normals:
// normals.npy's when the run recorded them, else the same formula applied to
// the positions, grid_normals in models/model.hpp) for Blender or ParaView. The file is
// written through io::OutputFile: a temporary file beside it renamed into
// place, never replacing a file that is not a PLY written by wavetank, and a
// wavetank PLY only with --force.
#include <iostream>

#include "app/cli/commands.hpp"
#include "app/cli/result_surface.hpp"
#include "surface/ply.hpp"

namespace wavetank {

int cmd_mesh(const std::string& result, long snapshot, const std::string& out, bool ascii, bool force) {
  // the output rules and the lock first: a refused --out costs no work
  std::optional<io::OutputFile> file;
  if (!open_output_file(file, out, force, {"a PLY file written by wavetank", is_wavetank_ply})) return 2;
  return run_guarded([&] {
    // the one reader of export and render: every header validated before
    // anything is allocated; only the one frame is read
    const ResultSurface surf(result);
    if (snapshot < 0 || static_cast<std::size_t>(snapshot) >= surf.frames()) {
      std::cerr << "wavetank: mesh: --snapshot " << snapshot << " is not in 0.." << static_cast<long>(surf.frames()) - 1
                << " ('" << result << "' holds " << surf.frames() << " frames)\n";
      return 2;
    }
    const auto k = static_cast<std::size_t>(snapshot);
    const std::vector<double> pos = surf.positions(k);
    const std::vector<double> nrm = surf.normals(k, pos);
    const auto& p = surf.params();
    const PlyMesh mesh = make_ply_mesh(full_triangulation(p.nx, p.ny), pos.data(), nrm.data());
    write_ply(file->temp_path(), mesh, !ascii);
    file->commit();
    std::cerr << "[mesh] snapshot " << snapshot << " of " << result << ": " << mesh.vertices() << " vertices, "
              << mesh.faces.size() << " triangles -> " << out << "\n";
    return 0;
  });
}

}  // namespace wavetank
