// surface_lod: how much the view-dependent adaptive triangulation
// (surface/adaptive_mesh.hpp) saves on the paper's 50 x 50 surface,
// at what screen-space error, and what it costs to render. Reproduces the
// paper's Figs. 8 and 9 (full vs simplified, wireframe and shaded).
// Surface: experiments/scenes/paper_fig4.toml (or --scene) stepped with the paper's
// symplectic Euler (dt 0.4) to t_snap; camera: oblique view of the tank.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/render/offscreen.hpp"
#include "experiments/common/experiment.hpp"
#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "io/scene_io.hpp"
#include "surface/mesh_check.hpp"
#include "surface/ply.hpp"
#include "surface/shading.hpp"

namespace fs = std::filesystem;
using namespace wavetank;

namespace {

// Reference camera: from the south-west, above the tank, looking at its
// centre; `dist` scales the eye's offset from the target.
Camera camera_at(double dist, int w, int h) {
  Camera c;
  c.target = {24.5, 24.5, 0};
  c.eye = {24.5 - 22 * dist, 24.5 - 56 * dist, 40 * dist};
  c.width = w;
  c.height = h;
  c.fov_y_deg = 45;
  return c;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const char* kName = "surface_lod";

int run(int argc, char** argv) {
  std::string scene_path;  // empty: the shared paper_fig4.toml
  double t_snap = 24.0;
  const exp::Args args = exp::parse_args(
      argc, argv, kName,
      "triangle count and screen-space error of the adaptive triangulation against camera distance and error "
      "bound, rendering cost with and without it, Figs. 8/9 images",
      exp::Options()
          .option("--scene", scene_path, "scene TOML (default REPO/experiments/scenes/paper_fig4.toml)")
          .option("--t-snap", t_snap, "time of the snapshot shown"));
  const bool quick = args.quick;
  exp::Output output(args);  // the lock is held from here to the commit
  exp::Checks check(kName);
  {
    const Overrides ov = {{"record.snapshots", std::vector<double>{t_snap}}, {"time.t_end", t_snap}};
    const Scene sc = scene_path.empty() ? exp::shared_scene(args, "paper_fig4.toml", ov)
                                        : exp::scene_at(args, scene_path, ov);
    auto model = make_model<double>(sc);
    auto integ = make_integrator<double>(sc.time.integrator);
    struct {
      std::vector<double> pos, nrm;
      double t = -1;
    } cap;
    CallbackObserver<double> capture([&](const Sample<double>& s) {  // positions and normals at the snapshot
      if (!(s.what & kSnapshot)) return true;
      cap.t = s.t;
      cap.pos.resize(3 * s.model.nodes());
      cap.nrm.resize(3 * s.model.nodes());
      s.model.positions(s.y, cap.pos.data());
      s.model.normals(s.y, cap.nrm.data());
      return true;
    });
    const RunReport rep = run_observed<double>(sc, *model, *integ, integrator_config(sc), &capture);
    if (rep.status != RunStatus::completed || cap.pos.empty() || cap.nrm.empty())
      throw std::runtime_error("run did not reach the snapshot: " + rep.message);
    const int nx = sc.params.nx, ny = sc.params.ny;
    const std::size_t n = model->nodes();
    const auto rgb = diffuse_colours(cap.nrm.data(), n);

    const fs::path tmp(output.partial_dir());

    // ---- sweep: distance x bound -> triangles, error, triangulation time
    const std::vector<double> dists = quick ? std::vector<double>{0.5, 1, 3} : std::vector<double>{0.4, 0.5, 0.7, 1, 1.5, 2, 3, 4, 6};
    const std::vector<double> taus = quick ? std::vector<double>{0, 1, 4, 16}
                                           : std::vector<double>{0, 0.25, 0.5, 1, 2, 4, 8, 16, 32};
    const int W = 800, H = 600, reps = quick ? 3 : 30;
    AdaptiveTriangulator tri(nx, ny);
    std::ofstream csv(tmp / "lod.csv");
    csv << "camera_distance_factor,eye_distance,tau_px,triangles,triangles_full,kept_nodes,dropped_nodes,"
           "max_err_px,mean_err_px,bad_edges,passes,triangulate_s\n";
    bool all_ok = true, monotone = true;
    for (double d : dists) {
      std::size_t prev = static_cast<std::size_t>(-1);
      for (double tau : taus) {
        const Camera cam = camera_at(d, W, H);
        TriMesh m;
        LodStats st;
        const auto t0 = std::chrono::steady_clock::now();
        for (int r = 0; r < reps; ++r) m = tri.build(cap.pos.data(), cam, tau, &st);
        const double tb = seconds_since(t0) / reps;
        const MeshTopology topo = check_topology(m);
        const DroppedError e = dropped_error(m, cap.pos.data(), cam);
        all_ok = all_ok && topo.ok(m) && e.uncovered == 0 && (e.dropped == 0 || e.max_px < tau) &&
                 (tau > 0 || m.triangles() == 2u * (nx - 1) * (ny - 1));
        monotone = monotone && m.triangles() <= prev;  // taus ascend: the count may only fall
        prev = m.triangles();
        const double eye_dist = std::hypot(cam.eye[0] - cam.target[0], cam.eye[1] - cam.target[1], cam.eye[2] - cam.target[2]);
        char line[400];
        std::snprintf(line, sizeof line, "%g,%.4f,%g,%zu,%d,%ld,%ld,%.6g,%.6g,%ld,%d,%.6g\n", d, eye_dist, tau,
                      m.triangles(), 2 * (nx - 1) * (ny - 1), e.kept, e.dropped, e.max_px, e.mean_px,
                      topo.bad_edges, st.passes, tb);
        csv << line;
      }
    }
    csv.close();

    // ---- figures and rendering cost at the reference view, bound 1 px
    const double fig_tau = 1.0;
    const Camera cam = camera_at(1.0, W, H);
    const TriMesh full = full_triangulation(nx, ny);
    const TriMesh simp = tri.build(cap.pos.data(), cam, fig_tau);
    OffscreenRenderer ren(W, H);
    DrawOptions wire, shade, both;
    wire.shaded = false;
    wire.wireframe = true;
    both.wireframe = true;
    shade.background = both.background = {0.92f, 0.94f, 0.97f};
    write_png((tmp / "fig8_full_wireframe.png").string(), ren.render(full, cap.pos.data(), rgb.data(), cam, wire));
    write_png((tmp / "fig8_simplified_wireframe.png").string(), ren.render(simp, cap.pos.data(), rgb.data(), cam, wire));
    write_png((tmp / "fig9_full_shaded.png").string(), ren.render(full, cap.pos.data(), rgb.data(), cam, shade));
    write_png((tmp / "fig9_simplified_shaded.png").string(), ren.render(simp, cap.pos.data(), rgb.data(), cam, shade));
    write_png((tmp / "fig9_simplified_shaded_wire.png").string(), ren.render(simp, cap.pos.data(), rgb.data(), cam, both));
    // Pixel difference between full and simplified shaded images.
    const Image fa = ren.render(full, cap.pos.data(), rgb.data(), cam, shade);
    const Image fb = ren.render(simp, cap.pos.data(), rgb.data(), cam, shade);
    long diff_px = 0;
    int max_diff = 0;
    for (std::size_t p = 0; p < fa.rgb.size(); p += 3) {
      int dmax = 0;
      for (int c = 0; c < 3; ++c) dmax = std::max(dmax, std::abs(int(fa.rgb[p + c]) - int(fb.rgb[p + c])));
      diff_px += dmax > 0;
      max_diff = std::max(max_diff, dmax);
    }

    std::ofstream rc(tmp / "render_cost.csv");
    rc << "mesh,tau_px,triangles,mode,width_px,height_px,frames,render_s_per_frame\n";
    nlohmann::json cost = nlohmann::json::array();
    for (const auto* mesh : {&full, &simp})
      for (const auto& [mode, opt] : {std::pair{"shaded", shade}, {"wireframe", wire}}) {
        ren.render(*mesh, cap.pos.data(), rgb.data(), cam, opt);  // warm-up
        const auto t0 = std::chrono::steady_clock::now();
        for (int r = 0; r < reps; ++r) ren.render(*mesh, cap.pos.data(), rgb.data(), cam, opt);
        const double s = seconds_since(t0) / reps;
        rc << (mesh == &full ? "full" : "simplified") << "," << (mesh == &full ? 0.0 : fig_tau) << ","
           << mesh->triangles() << "," << mode << "," << W << "," << H << "," << reps << "," << s << "\n";
      }
    rc.close();

    // ---- meshes for Blender / ParaView
    write_ply((tmp / "mesh_full.ply").string(), make_ply_mesh(full, cap.pos.data(), cap.nrm.data(), rgb.data()));
    write_ply((tmp / "mesh_simplified.ply").string(), make_ply_mesh(simp, cap.pos.data(), cap.nrm.data(), rgb.data()));

    const DroppedError fe = dropped_error(simp, cap.pos.data(), cam);
    check(all_ok, "no cracks, the bound held at every dropped node, full detail at bound 0");
    check(monotone, "the triangle count does not increase with the bound");
    nlohmann::json meta;
    meta["checks"] = check.json();
    meta["scene"] = scene_to_json(sc);
    meta["snapshot"] = {{"t", cap.t}, {"integrator", sc.time.integrator}, {"dt", sc.time.dt}, {"precision", "double"},
                        {"run_status", to_string(rep.status)}};
    meta["camera"] = {{"eye", cam.eye}, {"target", cam.target}, {"up", cam.up}, {"fov_y_deg", cam.fov_y_deg},
                      {"width_px", W}, {"height_px", H},
                      {"distance_factor_note", "eye = target + factor * (-22, -56, 40)"}};
    meta["figures"] = {{"tau_px", fig_tau}, {"triangles_full", full.triangles()},
                       {"triangles_simplified", simp.triangles()}, {"max_err_px", fe.max_px},
                       {"mean_err_px", fe.mean_px}, {"shaded_pixels_differing", diff_px},
                       {"shaded_max_channel_diff", max_diff}, {"paper_triangles_full", 4802},
                       {"paper_triangles_simplified", 2431}};
    meta["renderer"] = ren.gl_renderer();
    meta["timing_repetitions"] = reps;
    meta["invariants_ok"] = all_ok;  // no cracks, bound held, full detail at tau 0
    meta["count_monotone_in_tau"] = monotone;
    exp::write_meta(args, output, meta);
    exp::progress(kName, "t = " + exp::fmt(cap.t) + ": full " + std::to_string(full.triangles()) + " -> " +
                             std::to_string(simp.triangles()) + " triangles at " + exp::fmt(fig_tau) +
                             " px (max err " + exp::fmt(fe.max_px) + " px) -> " + args.out);
  }
  return exp::finish(args, output, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main(kName, argc, argv, run); }
