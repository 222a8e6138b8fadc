// OSMesa off-screen renderer (offscreen.hpp).
#include "app/render/offscreen.hpp"

#include <GL/osmesa.h>

#include <cstdlib>
#include <stdexcept>

namespace wavetank {

OffscreenRenderer::OffscreenRenderer(int width, int height) : w_(width), h_(height) {
  ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx_) throw std::runtime_error("OSMesaCreateContextExt failed");
  buf_.assign(4 * static_cast<std::size_t>(w_) * h_, 0);
  make_current();
}

OffscreenRenderer::~OffscreenRenderer() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

void OffscreenRenderer::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), buf_.data(), GL_UNSIGNED_BYTE, w_, h_))
    throw std::runtime_error("OSMesaMakeCurrent failed");
}

Image OffscreenRenderer::render(const TriMesh& mesh, const double* pos3, const float* rgb, Camera cam,
                                const DrawOptions& opt) {
  make_current();
  cam.width = w_;
  cam.height = h_;
  gl_draw_surface(mesh, pos3, rgb, cam, opt);
  return gl_read_image(w_, h_);
}

std::string OffscreenRenderer::gl_renderer() const {
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(r ? r : "?") + " / " + (v ? v : "?");
}

bool frames_to_video(const std::string& dir, const std::string& out_mp4, int fps) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) return false;
  const std::string cmd = "ffmpeg -loglevel error -y -framerate " + std::to_string(fps) + " -i '" + dir +
                          "/frame_%05d.png' -pix_fmt yuv420p -c:v libx264 '" + out_mp4 + "'";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace wavetank
