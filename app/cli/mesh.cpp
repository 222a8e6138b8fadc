// `wavetank mesh RESULT --snapshot K --out FILE.ply`: any snapshot of a
// result directory as a triangle mesh (the paper's two triangles per cell
// over the absolute node positions of positions.npy, with vertex normals:
// normals.npy's when the run recorded them, else the same formula applied to
// the positions, grid_normals in models/model.hpp) for Blender or ParaView. The file is
// written through io::OutputFile: a temporary file beside it renamed into
// place, never replacing a file that is not a PLY written by wavetank, and a
// wavetank PLY only with --force.
#include <filesystem>
#include <iostream>

#include "app/cli/commands.hpp"
#include "app/cli/result_surface.hpp"
#include "io/npy.hpp"
#include "surface/ply.hpp"

namespace wavetank {

namespace {
std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string s = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
  return s + ")";
}
}  // namespace

int cmd_mesh(const std::string& result, long snapshot, const std::string& out, bool ascii, bool force) {
  namespace fs = std::filesystem;
  // the output rules and the lock first: a refused --out costs no work
  std::optional<io::OutputFile> file;
  try {
    file.emplace(out, force, io::FileKind{"a PLY file written by wavetank", is_wavetank_ply});
  } catch (const std::exception& e) {
    std::cerr << "wavetank: refused: " << e.what() << "\n";
    return 2;
  }
  const std::string pos_path = result + "/positions.npy";
  if (!fs::exists(pos_path)) {
    std::cerr << "wavetank: mesh: '" << result << "' has no positions.npy (run with record.positions = true)\n";
    return 2;
  }
  return run_guarded([&] {
    // every header validated (io/npy.hpp) before anything is allocated; only the one frame is read
    const NpyHeader P = read_npy_header(pos_path);
    if (P.shape.size() != 4 || P.shape[3] != 3)
      throw NpyError(pos_path + ": expected the shape [S, ny, nx, 3], found " + shape_text(P.shape));
    const std::size_t ny = P.shape[1], nx = P.shape[2];
    if (nx < 2 || ny < 2 || nx > (1u << 26) || ny > (1u << 26) || nx * ny > (1u << 26))
      throw NpyError(pos_path + ": the grid " + std::to_string(nx) + " x " + std::to_string(ny) +
                     " is not a wavetank grid (nx ny <= 2^26)");
    const std::size_t S = P.shape[0];
    if (snapshot < 0 || static_cast<std::size_t>(snapshot) >= S) {
      std::cerr << "wavetank: mesh: --snapshot " << snapshot << " is not in 0.." << static_cast<long>(S) - 1
                << " (" << pos_path << " holds " << S << " frames)\n";
      return 2;
    }
    const auto k = static_cast<std::size_t>(snapshot);
    const std::vector<double> pos = read_npy_frames(pos_path, P, k, 1);
    std::vector<double> nrm;
    const std::string nrm_path = result + "/normals.npy";
    if (fs::exists(nrm_path)) {
      const NpyHeader N = read_npy_header(nrm_path);
      if (N.shape != P.shape)
        throw NpyError(nrm_path + ": its shape " + shape_text(N.shape) + " is not positions.npy's " +
                       shape_text(P.shape));
      nrm = read_npy_frames(nrm_path, N, k, 1);
    } else {
      // not recorded: the run's own normal formula on the positions, with the
      // grid step and edges of the result's scene (it wraps periodic edges)
      nrm = ResultSurface(result).normals(k, pos);
    }
    const PlyMesh mesh =
        make_ply_mesh(full_triangulation(static_cast<int>(nx), static_cast<int>(ny)), pos.data(), nrm.data());
    write_ply(file->temp_path(), mesh, !ascii);
    file->commit();
    std::cerr << "[mesh] snapshot " << snapshot << " of " << result << ": " << mesh.vertices() << " vertices, "
              << mesh.faces.size() << " triangles -> " << out << "\n";
    return 0;
  });
}

}  // namespace wavetank
