// `wavetank mesh RESULT --snapshot K --out FILE.ply`: any snapshot of a
// result directory as a triangle mesh (the paper's two triangles per cell
// over the absolute node positions of positions.npy; normals.npy adds vertex
// normals when the run recorded them) for Blender or ParaView. The file is
// written through io::OutputFile: a temporary file beside it renamed into
// place, never replacing a file that is not a PLY written by wavetank, and a
// wavetank PLY only with --force.
#include <filesystem>
#include <iostream>

#include "app/cli/commands.hpp"
#include "io/npy.hpp"
#include "surface/ply.hpp"

namespace wavetank {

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
    const NpyArray P = read_npy(pos_path);
    if (P.shape.size() != 4 || P.shape[3] != 3)
      throw std::runtime_error(pos_path + ": expected shape [S, ny, nx, 3]");
    const long S = static_cast<long>(P.shape[0]);
    if (snapshot < 0 || snapshot >= S) {
      std::cerr << "wavetank: mesh: --snapshot " << snapshot << " is not in 0.." << S - 1 << "\n";
      return 2;
    }
    const int ny = static_cast<int>(P.shape[1]), nx = static_cast<int>(P.shape[2]);
    const std::size_t frame = static_cast<std::size_t>(nx) * ny * 3;
    const double* pos = P.data.data() + frame * static_cast<std::size_t>(snapshot);
    NpyArray N;
    const double* nrm = nullptr;
    if (fs::exists(result + "/normals.npy")) {
      N = read_npy(result + "/normals.npy");
      if (N.data.size() == P.data.size()) nrm = N.data.data() + frame * static_cast<std::size_t>(snapshot);
    }
    const PlyMesh mesh = make_ply_mesh(full_triangulation(nx, ny), pos, nrm);
    write_ply(file->temp_path(), mesh, !ascii);
    file->commit();
    std::cerr << "[mesh] snapshot " << snapshot << " of " << result << ": " << mesh.vertices() << " vertices, "
              << mesh.faces.size() << " triangles -> " << out << "\n";
    return 0;
  });
}

}  // namespace wavetank
