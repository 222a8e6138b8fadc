// The live viewer's on-screen panel through Dear ImGui (Debian's
// libimgui-dev, which ships the GLFW and OpenGL 2 backends in libimgui.a): a
// read-only window in the bottom-left corner with what the run is doing.
// The viewer's context is OpenGL 2.1 (app/view/view.cpp), hence the OpenGL 2
// backend. The off-screen renderer (OSMesa, app/render/) does not link ImGui.
#pragma once
#include <cstddef>
#include <string>

struct GLFWwindow;

namespace wavetank {

struct OverlayInfo {
  double t = 0, dt = 0;        // simulated time, the scene's step
  std::string integrator;      // time.integrator
  double step_ms = 0;          // wall time of one model step
  double frame_ms = 0;         // smoothed wall time of one frame (fps = 1000 / frame_ms)
  std::size_t triangles = 0;
  bool adaptive = false;       // adaptive triangulation (else the full grid)
  double tau_px = 0;           // its error bound
  std::string boundary;        // the edge kind of the west edge (B cycles all four)
  bool paused = false;
  std::string status;          // empty while running; why the run stopped otherwise
};

// One ImGui context bound to `win` for the overlay's lifetime. ImGui gets no
// input callbacks: the panel is read-only and the keys and clicks stay the
// viewer's. No imgui.ini is written (nothing outside the output rules).
class Overlay {
 public:
  explicit Overlay(GLFWwindow* win);
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;
  // Draws the panel over the current frame of a w x h framebuffer.
  void draw(const OverlayInfo& info, int w, int h);
};

}  // namespace wavetank
