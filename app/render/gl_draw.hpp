// Draws a triangulated surface into the CURRENT OpenGL context (legacy
// fixed-function GL 1.1 vertex arrays, which both Mesa's OSMesa and a GLFW
// window provide): the projection and view matrices are the Camera's own,
// so what surface/camera.hpp measures in pixels is what is drawn.
// Colours are per vertex (shading.hpp: the paper's simplified diffuse
// lighting), interpolated by the rasteriser; optional wireframe overlay.
// This file is compiled into each GL-using target (it names no GL library).
#pragma once
#include <array>

#include "app/render/image.hpp"
#include "surface/adaptive_mesh.hpp"

namespace wavetank {

struct DrawOptions {
  bool shaded = true;      // filled triangles in their vertex colours
  bool wireframe = false;  // edges drawn over (or alone when !shaded)
  std::array<float, 3> background{1, 1, 1};
  std::array<float, 3> wire_colour{0.05f, 0.1f, 0.2f};
};

// pos3: absolute positions per grid node; rgb: colours per grid node.
void gl_draw_surface(const TriMesh& mesh, const double* pos3, const float* rgb, const Camera& cam,
                     const DrawOptions& opt);
// Reads the colour buffer (viewport size) into an image, top row first.
Image gl_read_image(int width, int height);

}  // namespace wavetank
