// Fixed-function OpenGL drawing of the surface (gl_draw.hpp).
#include "app/render/gl_draw.hpp"

#include <GL/gl.h>

#include <vector>

namespace wavetank {

void gl_draw_surface(const TriMesh& mesh, const double* pos, const float* rgb, const Camera& cam,
                     const DrawOptions& opt) {
  const std::size_t n = static_cast<std::size_t>(mesh.nx) * mesh.ny;
  std::vector<float> v(3 * n);
  for (std::size_t k = 0; k < 3 * n; ++k) v[k] = static_cast<float>(pos[k]);
  std::vector<unsigned> idx;
  idx.reserve(3 * mesh.tris.size());
  for (const auto& t : mesh.tris) idx.insert(idx.end(), t.begin(), t.end());

  glViewport(0, 0, cam.width, cam.height);
  glClearColor(opt.background[0], opt.background[1], opt.background[2], 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_LIGHTING);  // lighting is the CPU's per-vertex diffuse term
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(cam.projection_matrix().data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(cam.view_matrix().data());

  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, v.data());
  const auto count = static_cast<GLsizei>(idx.size());
  if (opt.shaded) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, rgb);
    // Push filled depth back a little so the wire overlay wins the depth test.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, idx.data());
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisableClientState(GL_COLOR_ARRAY);
  }
  if (opt.wireframe) {
    glColor3f(opt.wire_colour[0], opt.wire_colour[1], opt.wire_colour[2]);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, idx.data());
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glFinish();
}

Image gl_read_image(int width, int height) {
  Image img;
  img.width = width;
  img.height = height;
  std::vector<std::uint8_t> buf(3 * static_cast<std::size_t>(width) * height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, buf.data());
  img.rgb.resize(buf.size());
  const std::size_t row = 3 * static_cast<std::size_t>(width);
  for (int y = 0; y < height; ++y)  // GL rows are bottom-up
    std::copy(buf.begin() + (height - 1 - y) * row, buf.begin() + (height - y) * row, img.rgb.begin() + y * row);
  return img;
}

}  // namespace wavetank
