// `wavetank export RESULT --xdmf OUT.xdmf | --glb OUT.glb [--snapshot K]`:
// a result directory's surface in the formats other tools open, converted
// after the run (so recording them never changes what is simulated):
//   --xdmf  OUT.xdmf + OUT.h5 beside it (io/xdmf.hpp): every snapshot as an
//           animated mesh in ParaView, with height and normal per node
//           (and velocity, when the run recorded velocities.npy);
//   --glb   one binary glTF 2.0 file (surface/gltf.hpp): every snapshot as
//           morph targets with an animation, or one still mesh (--snapshot).
// Normals are the recorded ones (normals.npy) or the run's own formula on the
// positions (ResultSurface). Every output goes through io::OutputFile (a
// temporary file beside it renamed into place; an existing file replaced
// only with --force and only when wavetank wrote it), opened before any work.
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "app/cli/commands.hpp"
#include "app/cli/result_surface.hpp"
#include "io/interrupt.hpp"
#include "io/xdmf.hpp"
#include "surface/gltf.hpp"

namespace wavetank {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The frames to export: all, or the one --snapshot names (none: refused).
std::optional<std::vector<std::size_t>> pick_frames(const ResultSurface& surf, const std::optional<long>& snapshot) {
  std::vector<std::size_t> ks;
  if (!snapshot) {  // ResultSurface refuses a result without snapshots
    for (std::size_t k = 0; k < surf.frames(); ++k) ks.push_back(k);
    return ks;
  }
  if (*snapshot < 0 || static_cast<std::size_t>(*snapshot) >= surf.frames()) {
    std::cerr << "wavetank: export: --snapshot " << *snapshot << " is not in 0.."
              << static_cast<long>(surf.frames()) - 1 << " ('" << surf.dir() << "' holds " << surf.frames()
              << " snapshots)\n";
    return std::nullopt;
  }
  return std::vector<std::size_t>{static_cast<std::size_t>(*snapshot)};
}

int export_xdmf(const ExportArgs& a) {
  if (!ends_with(a.xdmf, ".xdmf")) {
    std::cerr << "wavetank: export: --xdmf " << a.xdmf << ": the file name must end in .xdmf (OUT.h5 goes beside it)\n";
    return 2;
  }
  const std::string h5 = a.xdmf.substr(0, a.xdmf.size() - 5) + ".h5";
  std::optional<io::OutputFile> xf, hf;
  if (!open_output_file(xf, a.xdmf, a.force, {"an XDMF file written by wavetank", io::is_wavetank_xdmf}) ||
      !open_output_file(hf, h5, a.force, {"an HDF5 file written by wavetank", io::is_wavetank_h5}))
    return 2;
  return run_guarded([&] {
    const ResultSurface surf(a.result);
    const auto ks = pick_frames(surf, a.snapshot);
    if (!ks) return 2;
    const auto& p = surf.params();
    io::XdmfSeriesWriter w(hf->temp_path(), p.nx, p.ny, full_triangulation(p.nx, p.ny).tris);
    for (std::size_t k : *ks) {
      io::throw_if_interrupted();
      const auto pos = surf.positions(k);
      const auto vel = surf.recorded_velocities() ? surf.velocities(k) : std::vector<double>();
      w.frame(surf.times()[k], surf.heights(k).data(), pos.data(), surf.normals(k, pos).data(),
              vel.empty() ? nullptr : vel.data());
    }
    w.finish(xf->temp_path(), std::filesystem::path(h5).filename().string());
    hf->commit();  // the data first: an .xdmf never names an .h5 that is not there
    xf->commit();
    std::cerr << "[export] " << ks->size() << " snapshots of " << a.result << " -> " << a.xdmf << " + " << h5 << "\n";
    return 0;
  });
}

int export_glb(const ExportArgs& a) {
  if (!ends_with(a.glb, ".glb")) {
    std::cerr << "wavetank: export: --glb " << a.glb << ": the file name must end in .glb (binary glTF)\n";
    return 2;
  }
  std::optional<io::OutputFile> file;
  if (!open_output_file(file, a.glb, a.force, {"a glTF file written by wavetank", is_wavetank_glb})) return 2;
  return run_guarded([&] {
    const ResultSurface surf(a.result);
    const auto ks = pick_frames(surf, a.snapshot);
    if (!ks) return 2;
    std::vector<double> times;
    for (std::size_t k : *ks) times.push_back(surf.times()[k]);
    const auto& p = surf.params();
    try {
      write_glb(file->temp_path(), full_triangulation(p.nx, p.ny), times,
                [&](std::size_t i, std::vector<double>& pos, std::vector<double>& nrm) {
                  io::throw_if_interrupted();
                  pos = surf.positions((*ks)[i]);
                  nrm = surf.normals((*ks)[i], pos);
                });
    } catch (const std::invalid_argument& e) {  // times glTF cannot animate, a file past 4 GiB
      std::cerr << "wavetank: export: " << a.result << ": " << e.what() << "\n";
      return 2;
    }
    file->commit();
    std::cerr << "[export] " << ks->size() << " snapshots of " << a.result << " -> " << a.glb << "\n";
    return 0;
  });
}

}  // namespace

int cmd_export(const ExportArgs& a) {
  if (a.xdmf.empty() == a.glb.empty()) {
    std::cerr << "wavetank: export: give exactly one of --xdmf OUT.xdmf and --glb OUT.glb\n";
    return 2;
  }
  return a.xdmf.empty() ? export_glb(a) : export_xdmf(a);
}

}  // namespace wavetank
