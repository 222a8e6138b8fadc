// `wavetank view SCENE`: runs a scene live in a GLFW window with the scene's
// model and integrator through the one driver, at real time (simulated time
// advances with wall time, at most 8 steps of dt behind per frame; scripted
// runs take one dt per frame), drawing the shaded surface (four-neighbour
// normals, simplified diffuse lighting) through the adaptive triangulation.
// A run that goes unstable stops and says so in the title and the overlay.
// Mouse: left click drops a Gaussian velocity disturbance where the ray
// through the pixel first hits the surface (ray-triangle test on the full
// grid, hit mapped back to the parameter (u, v) of the grid).
// Keys: space pause, S single step, R reset, A adaptive triangulation on/off,
// W wireframe, B cycle boundary kind (fixed, vertical, periodic, half_cell;
// the run restarts), +/- error bound, Esc quit. The title bar shows ms per
// step, frame time and the triangle count.
#include "app/view/view.hpp"
#include "app/view/overlay.hpp"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "app/render/gl_draw.hpp"
#include "app/render/image.hpp"
#include "io/output_dir.hpp"
#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "io/scene_io.hpp"
#include "surface/shading.hpp"

namespace wavetank {

namespace {

// The live run: the scene's model and integrator through the one driver
// (run/driver.hpp), stepped in simulated time: each frame asks for the time
// it should show, and the driver takes the steps that time needs (whole
// steps of dt for a fixed-step method), so what is shown at a simulated time
// does not depend on the frame rate. The viewer's copy of the scene runs
// until stopped (t_end far away) and records nothing.
struct Live {
  Scene scene;  // as loaded (boundary cycling edits it)
  Scene run_scene;
  std::unique_ptr<Model<double>> model;
  std::unique_ptr<Integrator<double>> integ;
  std::unique_ptr<Driver<double>> driver;
  std::vector<double> pos, nrm;
  long steps = 0;
  double step_ms = 0;
  std::string status;  // empty while the run is fine, else what stopped it

  void restart() {
    run_scene = scene;
    run_scene.time.t_end = std::max(scene.time.t_end, 1e5);
    run_scene.time.max_steps = std::numeric_limits<long>::max();  // until the window closes
    run_scene.record.series_dt = 0;  // an event at every dt: the frames' stops
    run_scene.record.snapshots.clear();
    run_scene.record.probes.clear();
    validate_scene(run_scene);
    model = make_model<double>(run_scene);
    integ = make_integrator<double>(run_scene.time.integrator);
    driver = std::make_unique<Driver<double>>(run_scene, *model, *integ);
    driver->start();
    steps = 0;
    status.clear();
    refresh();
  }
  double t() const { return driver->time(); }
  // On to simulated time t_show (at least one step when `one` is set).
  void advance(double t_show) {
    if (!status.empty()) return;
    const auto t0 = std::chrono::steady_clock::now();
    const long before = integ->stats().steps;
    driver->advance_until(t_show);
    const RunReport& r = driver->report();
    if (r.status != RunStatus::completed || driver->finished())
      status = r.message.empty() ? std::string("finished at t = ") + std::to_string(t()) : r.message;
    const long taken = integ->stats().steps - before;
    if (taken > 0) {
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / taken;
      step_ms = steps == 0 ? ms : 0.9 * step_ms + 0.1 * ms;
      steps += taken;
    }
  }
  void step() { advance(t() + scene.time.dt); }
  void refresh() {
    pos.resize(3 * model->nodes());
    nrm.resize(3 * model->nodes());
    model->positions(driver->state(), pos.data());
    model->normals(driver->state(), nrm.data());
  }
  // Gaussian velocity kick (paper, "Disturbances") at (X, Y) in length units,
  // on the z velocity of the state.
  void kick(double X, double Y) {
    const SecondOrderModel<double>* so = model->second_order();
    if (!so) return;  // a first-order model has no velocity to kick
    DisturbanceSpec d = default_disturbance(run_scene);
    d.center = {X, Y};
    const GaussianTable g = sample_gaussian(model->params(), d);
    double* v = driver->state() + so->ndof();
    const std::size_t off = so->components() == 3 ? 2 * model->nodes() : 0;  // z velocity
    for (std::size_t q = 0; q < g.nodes.size(); ++q) v[off + g.nodes[q]] += g.weights[q];
    driver->state_changed();
  }
};

// Nearest hit of the ray (o, d) with the full grid's triangles; parameter
// coordinates of the hit in (u, v) = (i, j). Moller-Trumbore.
bool ray_cast(const Live& L, const Vec3& o, const Vec3& d, double& u, double& v) {
  const int nx = L.model->params().nx;
  const TriMesh full = full_triangulation(nx, L.model->params().ny);
  double best = 1e300;
  for (const auto& tr : full.tris) {
    const double* A = &L.pos[3 * tr[0]];
    const double* B = &L.pos[3 * tr[1]];
    const double* C = &L.pos[3 * tr[2]];
    const double e1[3] = {B[0] - A[0], B[1] - A[1], B[2] - A[2]}, e2[3] = {C[0] - A[0], C[1] - A[1], C[2] - A[2]};
    const double p[3] = {d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0]};
    const double det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
    if (std::abs(det) < 1e-14) continue;
    const double s[3] = {o[0] - A[0], o[1] - A[1], o[2] - A[2]};
    const double b1 = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) / det;
    const double q[3] = {s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2], s[0] * e1[1] - s[1] * e1[0]};
    const double b2 = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) / det;
    const double tt = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det;
    if (b1 < 0 || b2 < 0 || b1 + b2 > 1 || tt <= 0 || tt >= best) continue;
    best = tt;
    auto uv = [nx](int k, int c) { return c == 0 ? k % nx : k / nx; };
    for (int c = 0; c < 2; ++c) {
      const double val = (1 - b1 - b2) * uv(tr[0], c) + b1 * uv(tr[1], c) + b2 * uv(tr[2], c);
      (c == 0 ? u : v) = val;
    }
  }
  return best < 1e300;
}

struct UiState {
  Live* live = nullptr;
  Camera* cam = nullptr;
  bool paused = false, single = false, adaptive = true, wire = false, reset = false, cycle = false;
  double tau = 1;
  bool clicked = false;
  double cx = 0, cy = 0;
};

void on_key(GLFWwindow* w, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  auto* s = static_cast<UiState*>(glfwGetWindowUserPointer(w));
  switch (key) {
    case GLFW_KEY_SPACE: s->paused = !s->paused; break;
    case GLFW_KEY_S: s->single = true; s->paused = true; break;
    case GLFW_KEY_R: s->reset = true; break;
    case GLFW_KEY_A: s->adaptive = !s->adaptive; break;
    case GLFW_KEY_W: s->wire = !s->wire; break;
    case GLFW_KEY_B: s->cycle = true; break;
    case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: s->tau *= 2; break;
    case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: s->tau /= 2; break;
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(w, 1); break;
    default: break;
  }
}

void on_mouse(GLFWwindow* w, int button, int action, int) {
  if (button != GLFW_MOUSE_BUTTON_LEFT || action != GLFW_PRESS) return;
  auto* s = static_cast<UiState*>(glfwGetWindowUserPointer(w));
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  s->clicked = true;
  s->cx = x;
  s->cy = y;
}

}  // namespace

// The window's flags, before any window exists (GLFW asserts on a bad
// size); false after naming the flag.
static bool check_view_args(const ViewArgs& a) {
  auto bad = [](const std::string& flag, const std::string& what) {
    std::cerr << "wavetank: view: " << flag << ": " << what << "\n";
    return false;
  };
  constexpr int kMaxSide = 16384;
  if (a.width < 1 || a.width > kMaxSide)
    return bad("--width", "must be in [1, " + std::to_string(kMaxSide) + "] pixels, got " + std::to_string(a.width));
  if (a.height < 1 || a.height > kMaxSide)
    return bad("--height", "must be in [1, " + std::to_string(kMaxSide) + "] pixels, got " + std::to_string(a.height));
  if (!(std::isfinite(a.tau_px) && a.tau_px > 0)) return bad("--tau", "must be a finite number > 0 (pixels)");
  if (a.frames < 0) return bad("--frames", "must be >= 0 (0 = until the window closes), got " + std::to_string(a.frames));
  if (a.click_frame < 1) return bad("--click-frame", "must be >= 1, got " + std::to_string(a.click_frame));
  for (double c : a.click)
    if (!std::isfinite(c)) return bad("--click", "must be two finite pixel coordinates X,Y");
  return true;
}

int cmd_view(const ViewArgs& a) {
  if (!check_view_args(a)) return 2;
  // the output rules and the lock first: a refused --screenshot costs no work
  std::optional<io::OutputFile> shot;
  if (!a.screenshot.empty()) {
    try {
      shot.emplace(a.screenshot, a.force, io::FileKind{"a PNG file written by wavetank", is_wavetank_png});
    } catch (const std::exception& e) {
      std::cerr << "wavetank: refused: " << e.what() << "\n";
      return 2;
    }
  }
  Live L;
  try {
    L.scene = load_scene(a.scene, a.set);
    L.restart();
  } catch (const SceneError& e) {
    std::cerr << "wavetank: scene error: " << e.what() << "\n";
    return 2;
  }
  if (!glfwInit()) {
    std::cerr << "wavetank view: no display (glfwInit failed)\n";
    return 4;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  GLFWwindow* win = glfwCreateWindow(a.width, a.height, "wavetank view", nullptr, nullptr);
  if (!win) {
    std::cerr << "wavetank view: no OpenGL window/context\n";
    glfwTerminate();
    return 4;
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  const auto& p = L.model->params();
  const double cxm = 0.5 * (p.nx - 1) * p.h, cym = 0.5 * (p.ny - 1) * p.h, ext = std::max(p.nx, p.ny) * p.h;
  Camera cam;
  cam.target = {cxm, cym, 0};
  cam.eye = {cxm - 0.44 * ext, cym - 1.12 * ext, 0.8 * ext};
  UiState ui;
  ui.live = &L;
  ui.cam = &cam;
  ui.tau = a.tau_px;
  glfwSetWindowUserPointer(win, &ui);
  glfwSetKeyCallback(win, on_key);
  glfwSetMouseButtonCallback(win, on_mouse);
  std::optional<Overlay> overlay;
  try {
    if (a.overlay) overlay.emplace(win);
  } catch (const std::exception& e) {
    std::cerr << "wavetank view: " << e.what() << " (--no-overlay runs without it)\n";
    glfwDestroyWindow(win);
    glfwTerminate();
    return 4;
  }
  AdaptiveTriangulator tri(p.nx, p.ny);
  const EdgeKind kinds[4] = {EdgeKind::fixed, EdgeKind::vertical, EdgeKind::periodic, EdgeKind::half_cell};
  int kind_idx = 0;
  const bool scripted = a.frames > 0;
  auto last = std::chrono::steady_clock::now();
  double owed = 0, frame_ms = 0;
  int rc = 0;
  for (int frame = 1; !glfwWindowShouldClose(win); ++frame) {
    glfwPollEvents();
    int fw, fh;
    glfwGetFramebufferSize(win, &fw, &fh);
    cam.width = fw;
    cam.height = fh;
    if (scripted && a.click.size() == 2 && frame == a.click_frame) {
      ui.clicked = true;
      ui.cx = a.click[0];
      ui.cy = a.click[1];
    }
    if (ui.reset) {
      L.restart();
      ui.reset = false;
    }
    if (ui.cycle) {
      ui.cycle = false;
      for (int tries = 0; tries < 4; ++tries) {
        kind_idx = (kind_idx + 1) % 4;
        Scene s2 = L.scene;
        s2.params.edges.fill(kinds[kind_idx]);
        try {
          Live probe;
          probe.scene = s2;
          probe.restart();
          L.scene = s2;
          L.restart();
          break;
        } catch (const std::exception& e) {
          std::cerr << "wavetank view: boundary " << to_string(kinds[kind_idx]) << " not possible: " << e.what() << "\n";
        }
      }
    }
    if (ui.clicked) {
      ui.clicked = false;
      double u = 0, v = 0;
      if (ray_cast(L, cam.eye, cam.ray_direction(ui.cx, ui.cy), u, v)) L.kick(u * p.h, v * p.h);
    }
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - last).count();
    last = now;
    frame_ms = 0.9 * frame_ms + 0.1 * wall * 1e3;
    if (scripted) {
      L.step();
    } else if (ui.single) {
      L.step();
      ui.single = false;
    } else if (!ui.paused) {
      // simulated time follows wall time, at most 8 steps behind
      owed = std::min(owed + wall, 8 * L.scene.time.dt);
      const double t_show = L.t() + owed;
      L.advance(t_show);
      owed = std::max(0.0, t_show - L.t());
    }
    L.refresh();
    const auto rgb = diffuse_colours(L.nrm.data(), L.model->nodes());
    const TriMesh mesh = ui.adaptive ? tri.build(L.pos.data(), cam, ui.tau) : full_triangulation(p.nx, p.ny);
    DrawOptions opt;
    opt.wireframe = ui.wire;
    opt.background = {0.92f, 0.94f, 0.97f};
    gl_draw_surface(mesh, L.pos.data(), rgb.data(), cam, opt);
    char title[256];
    std::snprintf(title, sizeof title,
                  "wavetank view %s | %s | t %.1f | %.3f ms/step | frame %.1f ms | %zu triangles (%s, tau %.2g px) | %s%s%s",
                  L.scene.name.c_str(), L.integ->name().c_str(), L.t(), L.step_ms, frame_ms, mesh.triangles(),
                  ui.adaptive ? "adaptive" : "full", ui.tau, to_string(L.scene.params.edges[0]),
                  ui.paused ? " | paused" : "", L.status.empty() ? "" : (" | STOPPED: " + L.status).c_str());
    glfwSetWindowTitle(win, title);
    if (overlay) {
      OverlayInfo info;
      info.t = L.t();
      info.dt = L.scene.time.dt;
      info.integrator = L.integ->name();
      info.step_ms = L.step_ms;
      info.frame_ms = frame_ms;
      info.triangles = mesh.triangles();
      info.adaptive = ui.adaptive;
      info.tau_px = ui.tau;
      info.boundary = to_string(L.scene.params.edges[0]);
      info.paused = ui.paused;
      info.status = L.status;
      overlay->draw(info, fw, fh);
    }
    if (scripted && frame >= a.frames) {
      if (!a.screenshot.empty()) {
        try {
          write_png(shot->temp_path(), gl_read_image(fw, fh));
          shot->commit();
        } catch (const std::exception& e) {
          std::cerr << "wavetank view: " << e.what() << "\n";
          rc = 1;
        }
      }
      std::cerr << title << "\n";
      break;
    }
    glfwSwapBuffers(win);
  }
  overlay.reset();  // ImGui's backends shut down while the window and its context exist
  glfwDestroyWindow(win);
  glfwTerminate();
  return rc;
}

}  // namespace wavetank
