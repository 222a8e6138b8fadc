// reflection: a pulse meets a wall. Reflection coefficient, sign and fit
// residual of fixed, vertical-only and half-cell edges by the image method
// (docs/theory.md s.7; image_method.hpp), for a plane pulse (normal incidence)
// and a round pulse (all angles), both mirror planes; the paper's s = 1
// against amplitude; an island's shadow and a moving sphere's wake
// (island_wake.hpp). Model: full 3-D spring-mass grid, m 4, c 7, exact 1/l,
// gamma 0, symplectic Euler, double.
#include <cmath>

#include "io/scene_io.hpp"
#include "reference/dispersion.hpp"
#include "experiments/common/session.hpp"
#include "experiments/reflection/complex_reflection.hpp"
#include "experiments/reflection/image_method.hpp"
#include "experiments/reflection/island_wake.hpp"
#include "io/npy.hpp"

using namespace wavetank;
using namespace wavetank::reflect;

namespace {

struct Plane {
  const char* name;
  double x;  // mirror plane position (h)
};
const Plane kPlanes[] = {{"edge_nodes", 0.0}, {"half_cell_outside", -0.5}};
const EdgeKind kEdges[] = {EdgeKind::fixed, EdgeKind::vertical, EdgeKind::half_cell};

// What the lattice algebra predicts (README): the exact image and its plane.
double expected_r(EdgeKind e) { return e == EdgeKind::fixed ? -1.0 : 1.0; }
const char* exact_plane(EdgeKind e) { return e == EdgeKind::vertical ? "half_cell_outside" : "edge_nodes"; }

int run(int argc, char** argv) {
  exp::Session session(argc, argv, "reflection",
                       "image-method reflection coefficients of fixed / vertical / half_cell edges, "
                       "island shadow, moving-object wake (symplectic Euler)");
  auto& [a, out, check] = session;
  const std::vector<std::string> cols = {"geometry", "edge", "s", "amplitude", "radius", "dt", "mirror_plane",
                                         "mirror_x", "r", "residual", "norm_diff", "norm_mirror", "expected_r",
                                         "exact_plane", "status", "message"};
  exp::Table table(cols);
  // ---- 1. linear (s = 0.8, A = 0.01) coefficients, plane and round pulses
  const Setup plane_setup{.plane = true, .ny = 4};
  const Setup round_setup =
      a.quick ? Setup{.nx_w = 48, .nx_f = 96, .ny = 32, .off = 36, .x0 = 12, .window = 24, .t_end = 30} : Setup{};
  double fixed_r = NAN, fixed_res = NAN, wrong_plane_res = NAN;
  double worst_exact_err = 0, worst_exact_res = 0;
  auto add_row = [&](const char* geom, EdgeKind e, const Setup& su, const Plane& pl, const Fit& f,
                     const std::string& status, const std::string& msg) {
    table.row().add(geom).add(to_string(e)).add(su.s).add(su.amplitude).add(su.radius).add(su.dt).add(pl.name)
        .add(pl.x).add(f.r).add(f.residual).add(f.norm_d).add(f.norm_m).add(expected_r(e)).add(exact_plane(e))
        .add(status).add(msg);
  };
  for (int g = 0; g < 2; ++g) {
    const Setup& su = g == 0 ? plane_setup : round_setup;
    const char* geom = g == 0 ? "plane" : "round";
    exp::progress("reflection", std::string("image method, ") + geom + " pulse: free and mirrored runs");
    const Samples free_run = run_free(a, su, false, 0);
    std::vector<Samples> mirrors;
    for (const auto& pl : kPlanes) mirrors.push_back(run_free(a, su, true, pl.x));
    for (EdgeKind e : kEdges) {
      exp::progress("reflection", std::string("image method, ") + geom + " pulse: " + to_string(e) + " edge");
      const Samples w = run_walled(a, su, e);
      for (std::size_t pi = 0; pi < 2; ++pi) {
        const Plane& pl = kPlanes[pi];
        const bool bad = w.status != "completed" || free_run.status != "completed" || mirrors[pi].status != "completed";
        const Fit f = bad ? Fit{NAN, NAN, NAN, NAN} : fit_image(w, free_run, mirrors[pi]);
        add_row(geom, e, su, pl, f, bad ? "unstable" : "completed", w.message + free_run.message + mirrors[pi].message);
        const bool exact = std::string(pl.name) == exact_plane(e) && !(g == 1 && e == EdgeKind::vertical);
        if (exact) {
          worst_exact_err = std::max(worst_exact_err, std::abs(f.r - expected_r(e)));
          worst_exact_res = std::max(worst_exact_res, f.residual);
          if (bad) worst_exact_err = worst_exact_res = INFINITY;
        }
        if (g == 0 && e == EdgeKind::fixed && pi == 0) fixed_r = f.r, fixed_res = f.residual;
        if (g == 0 && e == EdgeKind::fixed && pi == 1) wrong_plane_res = f.residual;
      }
    }
  }
  // The image identity is exact for the LINEAR lattice and any dt (the walled
  // update equals the mirrored-extended update node by node, README); what
  // remains is the O((A/r)^2 / (1-s)) ~ 1e-4 nonlinearity at A = 0.01, r = 2.
  check(fixed_r < 0 && std::abs(fixed_r + 1) < 1e-3, "fixed edge reflects with R = -1 within 1e-3 (R = " +
                                                          std::to_string(fixed_r) + ")");
  check(fixed_res < 1e-3, "fixed edge: image fit residual < 1e-3 with the plane through the edge nodes");
  check(wrong_plane_res > 10 * fixed_res, "the wrong mirror plane (h/2 outside) fits the fixed edge visibly worse");
  check(worst_exact_err < 1e-3 && worst_exact_res < 1e-3,
        "every exact image case (fixed/half_cell: edge plane; vertical, plane pulse: h/2 outside) has |R - R_exact| "
        "and residual < 1e-3");

  // ---- 2. amplitude dependence: s = 1 (nonlinear) and s = 0.8, plane pulse
  const std::vector<double> amps1 = a.quick ? std::vector<double>{0.5, 1.0} : std::vector<double>{0.25, 0.5, 1.0, 1.5};
  const std::vector<double> amps08 = a.quick ? std::vector<double>{0.01} : std::vector<double>{0.01, 0.1, 0.3};
  for (double s : {1.0, 0.8})
    for (double A : (s == 1.0 ? amps1 : amps08)) {
      Setup su = plane_setup;
      su.s = s;
      su.amplitude = A;
      if (s == 1.0) {  // the paper's kind of source: a velocity kick; s = 1 waves are slow, so start nearer
        su.velocity_kick = true;
        su.x0 = 8;
        su.t_end = 60;
        su.nx_w = 160, su.nx_f = 320, su.off = 120;  // margins for any front speed below ~2.5 h per time unit
      }
      exp::progress("reflection", "amplitude sweep: s = " + std::to_string(s) + ", A = " + std::to_string(A));
      const Samples fr = run_free(a, su, false, 0);
      std::vector<Samples> mr;
      for (const auto& pl : kPlanes) mr.push_back(run_free(a, su, true, pl.x));
      for (EdgeKind e : {EdgeKind::fixed, EdgeKind::vertical}) {
        const Samples w = run_walled(a, su, e);
        for (std::size_t pi = 0; pi < 2; ++pi) {
          const bool bad = w.status != "completed" || fr.status != "completed" || mr[pi].status != "completed";
          const Fit f = bad ? Fit{NAN, NAN, NAN, NAN} : fit_image(w, fr, mr[pi]);
          add_row(s == 1.0 ? "plane_amplitude_s1" : "plane_amplitude_s08", e, su, kPlanes[pi], f,
                  bad ? "unstable" : "completed", w.message + fr.message + mr[pi].message);
        }
      }
    }
  table.write(out.path("reflection.csv"));

  // ---- 2b. the complex R(omega; ky) of each edge from plane packets (complex_reflection.hpp), and
  // the s = 1 odd mirror: what fails at s = 1 is superposition, not the fixed wall's mirror
  PacketSetup ps;
  const std::vector<double> carriers = a.quick ? std::vector<double>{0.6} : std::vector<double>{0.35, 0.7};
  const std::vector<int> modes = a.quick ? std::vector<int>{0, 2} : std::vector<int>{0, 1, 2, 3};
  exp::Table rk({"edge", "k0", "m", "ky", "t_end", "omega", "kx", "k", "theta_deg", "r_re", "r_im", "r_abs",
                 "r_phase", "wall_position", "mirror", "residual", "band_weight", "status", "message"});
  double worst_abs = 0, worst_fixed_wall = 0, worst_half_wall = 0, vert_normal_wall = NAN;
  const std::vector<EdgeKind> edges(std::begin(kEdges), std::end(kEdges));
  for (double k0 : carriers)
    for (int m : modes) {
      exp::progress("reflection", "R(k, theta): k0 = " + exp::fmt(k0) + ", y mode " + std::to_string(m) +
                                      ", free + mirrored + 3 walled runs");
      for (const PacketResult& pr : complex_reflection(a, ps, edges, k0, m)) {
        const EdgeKind e = pr.edge;
        if (pr.status != "completed") {
          rk.row().add(to_string(e)).add(k0).add(static_cast<long>(m)).add(2 * M_PI * m / ps.ny).add(pr.t_end);
          for (int q = 0; q < 9; ++q) rk.add(NAN);
          rk.add("").add(NAN).add(NAN).add(pr.status).add(pr.message);
          if (pr.status == "unstable") worst_abs = INFINITY;
          continue;
        }
        double best_w = 0;
        for (const auto& r : pr.rows) {
          rk.row().add(to_string(e)).add(k0).add(static_cast<long>(m)).add(r.ky).add(pr.t_end).add(r.omega)
              .add(r.kx).add(r.k).add(r.theta_deg).add(r.re).add(r.im).add(r.abs).add(r.phase).add(r.wall_position)
              .add(r.mirror).add(r.residual).add(r.weight).add("completed").add("");
          if (r.weight < 0.5) continue;  // the checks use the packet's core band
          worst_abs = std::max(worst_abs, std::abs(r.abs - 1));
          if (e == EdgeKind::fixed)
            worst_fixed_wall = std::max(worst_fixed_wall, r.mirror == "odd" ? std::abs(r.wall_position) : INFINITY);
          if (e == EdgeKind::half_cell)
            worst_half_wall = std::max(worst_half_wall, r.mirror == "even" ? std::abs(r.wall_position) : INFINITY);
          if (e == EdgeKind::vertical && m == 0 && r.weight > best_w) best_w = r.weight, vert_normal_wall = r.wall_position;
        }
      }
    }
  rk.write(out.path("reflection_k_theta.csv"));
  // A lossless linear edge reflects all the energy of a propagating mode (|R| = 1; the in-plane
  // motion decouples at linear order); what is left is the A = 0.01 nonlinearity (~1e-4, above) and
  // the transforms' truncation where the packet's tail is cut at t_end (weight >= 0.5: the core band).
  check(worst_abs < 1e-2, "|R(k, theta)| = 1 within 1e-2 for every edge over the packets' core bands (worst " +
                              exp::fmt(worst_abs) + ")");
  check(worst_fixed_wall < 1e-2, "fixed edge: an odd mirror through the edge nodes at every k, theta (|x_w| " +
                                     exp::fmt(worst_fixed_wall) + " h)");
  check(worst_half_wall < 1e-2, "half_cell edge: an even mirror through the edge nodes at every k, theta (|x_w| " +
                                    exp::fmt(worst_half_wall) + " h)");
  check(std::abs(vert_normal_wall + 0.5) < 2e-2, "vertical edge at normal incidence: an even mirror h/2 outside "
                                                 "(x_w = " + exp::fmt(vert_normal_wall) + " h)");
  exp::Table om({"s", "model", "amplitude", "mirror_dev", "superposition_residual", "status", "message"});
  double worst_mirror = 0, least_super = INFINITY;
  for (double A : a.quick ? std::vector<double>{0.5} : std::vector<double>{0.25, 0.5, 1.0}) {
    exp::progress("reflection", "s = 1 odd mirror, all vertical-only: A = " + exp::fmt(A));
    const OddMirror o = odd_mirror_s1(a, A);
    om.row().add(1.0).add("height (all vertical-only)").add(A).add(o.mirror_dev).add(o.superposition_residual)
        .add(o.status).add(o.message);
    worst_mirror = o.status == "completed" ? std::max(worst_mirror, o.mirror_dev) : INFINITY;
    least_super = std::min(least_super, o.superposition_residual);
  }
  om.write(out.path("odd_mirror_s1.csv"));
  // the walled run and the odd pair evolve the same node equations on the walled half (the forces
  // are odd in z and the lattice symmetric under i -> -i): equal to round-off over the run
  check(worst_mirror < 1e-10, "s = 1, all vertical-only: the fixed wall is an exact odd mirror (max dev " +
                                  exp::fmt(worst_mirror) + " of max |z|)");
  check(least_super > 0.1, "s = 1: the image superposition W = F - M fails (residual >= 0.1, least " +
                               exp::fmt(least_super) + ")");

  // ---- 3. island shadow
  IslandSetup is;
  if (a.quick) is.nx = 96, is.ny = 48, is.island_x = 40, is.island_r = 6, is.t_end = 70;
  exp::progress("reflection", "island shadow: without island");
  const IslandRun open = run_island(a, is, false);
  exp::progress("reflection", "island shadow: with island");
  const IslandRun isl = run_island(a, is, true);
  exp::Table shadow({"x", "y", "distance_behind", "max_height_open", "max_height_island", "ratio", "status"});
  double ratio_centre = NAN;
  const bool island_ok = open.status == "completed" && isl.status == "completed";
  if (island_ok) {
    write_npy(out.path("island_max_open.npy"), {std::size_t(is.ny), std::size_t(is.nx)}, open.max_height.data());
    write_npy(out.path("island_max.npy"), {std::size_t(is.ny), std::size_t(is.nx)}, isl.max_height.data());
    write_npy(out.path("island_snapshots.npy"), {isl.snapshot_t.size(), std::size_t(is.ny), std::size_t(is.nx)},
              isl.snapshots.data());
    const int behind[] = {1, 2, 3};  // columns island_r * k behind the island's centre
    for (int b : behind) {
      const int i = static_cast<int>(std::lround(is.island_x + b * is.island_r));
      if (i >= is.nx) continue;
      for (int j = 0; j < is.ny; ++j) {
        const std::size_t k = static_cast<std::size_t>(j) * is.nx + i;
        const double r = isl.max_height[k] / open.max_height[k];
        shadow.row().add(i).add(j).add(i - is.island_x).add(open.max_height[k]).add(isl.max_height[k]).add(r)
            .add("completed");
        if (b == 2 && j == is.ny / 2) ratio_centre = r;
      }
    }
  } else {
    shadow.row().add(NAN).add(NAN).add(NAN).add(NAN).add(NAN).add(NAN).add(open.status + "/" + isl.status);
  }
  shadow.write(out.path("island_shadow.csv"));
  // A disc of radius 8 h in a pulse of width ~3 h (wavelengths well below the
  // island) leaves a geometric shadow: the crest 2 radii behind the centre is
  // well below the open-water crest (< 0.7 of it, leaving room for the
  // diffracted fill-in of a finite island).
  check(island_ok && ratio_centre < 0.7, "island shadow: crest 2 radii behind the island < 0.7 x open water (" +
                                             std::to_string(ratio_centre) + ")");

  // ---- 4. moving sphere wake, super- and subsonic
  exp::Table wake({"speed", "speed_over_c0", "t", "object_x", "half_angle_deg", "mach_angle_deg", "status", "message"});
  ModelParams L = default_scene().params;
  L.s = 0.8;
  const double c0 = membrane_speed(L);
  double super_angle = NAN, mach = NAN;
  for (double ratio : {2.0, 0.5}) {
    WakeSetup ws;
    ws.speed = ratio * c0;
    if (a.quick) ws.nx = 120, ws.ny = 64, ws.t_end = 40;
    const std::vector<double> times = {ws.t_end / 3, 2 * ws.t_end / 3, ws.t_end};
    exp::progress("reflection", "wake: sphere at " + std::to_string(ratio) + " c0");
    const WakeRun wr = run_wake(a, ws, times);
    const double m_angle = ratio > 1 ? std::asin(1 / ratio) * 180 / 3.14159265358979323846 : NAN;
    if (wr.status == "completed") {
      write_npy(out.path("wake_" + std::string(ratio > 1 ? "supersonic" : "subsonic") + ".npy"),
                {times.size(), std::size_t(ws.ny), std::size_t(ws.nx)}, wr.snapshots.data());
      for (std::size_t q = 0; q < times.size(); ++q) {
        const std::vector<double> zq(wr.snapshots.begin() + q * ws.nx * ws.ny,
                                     wr.snapshots.begin() + (q + 1) * ws.nx * ws.ny);
        // behind the object but ahead of the starting ring (radius c0 t about x_start)
        const double bmax = std::min(wr.object_x[q] - ws.x_start - c0 * times[q] - 5, 0.5 * ws.ny / std::tan(m_angle * 3.14159265358979323846 / 180) - 5);
        const double ang = ratio > 1 ? wake_half_angle_deg(zq, ws.nx, ws.ny, wr.object_x[q], 0.1, 10, bmax) : NAN;
        wake.row().add(ws.speed).add(ratio).add(times[q]).add(wr.object_x[q]).add(ang).add(m_angle).add("completed").add("");
        if (ratio > 1 && q + 1 == times.size()) super_angle = ang, mach = m_angle;
      }
    } else {
      wake.row().add(ws.speed).add(ratio).add(NAN).add(NAN).add(NAN).add(m_angle).add(wr.status).add(wr.message);
    }
  }
  wake.write(out.path("wake.csv"));
  // The front of a non-dispersive membrane disturbance moving at U > c0 is the
  // Mach cone sin(alpha) = c0 / U; the lattice's long-wave speed is c0, the
  // threshold edge detection is good to ~1 node over a 10..40 node span: 5 deg.
  check(std::isfinite(super_angle) && std::abs(super_angle - mach) < 5,
        "supersonic wake half-angle within 5 deg of the Mach angle asin(c0/U) (" + std::to_string(super_angle) +
            " vs " + std::to_string(mach) + ")");

  nlohmann::json extra = {
      {"checks", check.json()},
      {"model", {{"kind", "spring_mass (full 3-D)"}, {"m", 4.0}, {"c", 7.0}, {"gamma", 0.0}, {"diagonals", true},
                 {"inv_sqrt", "exact"}}},
      {"integrator", "symplectic_euler"}, {"precision", "double"}, {"dt", plane_setup.dt},
      {"image_setup", {{"plane", {{"nx_walled", plane_setup.nx_w}, {"nx_free", plane_setup.nx_f}, {"ny", plane_setup.ny},
                                  {"x0", plane_setup.x0}, {"window", plane_setup.window}, {"t_end", plane_setup.t_end}}},
                       {"round", {{"nx_walled", round_setup.nx_w}, {"nx_free", round_setup.nx_f}, {"ny", round_setup.ny},
                                  {"x0", round_setup.x0}, {"window", round_setup.window}, {"t_end", round_setup.t_end}}}}},
      {"island", {{"nx", is.nx}, {"ny", is.ny}, {"island_x", is.island_x}, {"island_r", is.island_r},
                  {"pulse_radius", is.radius}, {"amplitude", is.amplitude}, {"t_end", is.t_end}, {"s", is.s}}},
      {"c0", c0}};
  exp::write_meta(a, out, extra);
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main("reflection", argc, argv, run); }
