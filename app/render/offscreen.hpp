// Off-screen OpenGL through Mesa's OSMesa (software rasteriser: runs without
// a GPU or display). One context per renderer, made current on render().
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "app/render/gl_draw.hpp"

namespace wavetank {

class OffscreenRenderer {
 public:
  OffscreenRenderer(int width, int height);  // throws std::runtime_error without OSMesa
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // cam.width/height are overridden by the renderer's size.
  Image render(const TriMesh& mesh, const double* pos3, const float* rgb, Camera cam, const DrawOptions& opt);
  std::string gl_renderer() const;  // GL_RENDERER string, for provenance

 private:
  void make_current();
  int w_, h_;
  void* ctx_ = nullptr;
  std::vector<unsigned char> buf_;  // RGBA colour buffer OSMesa draws into
};

// Encodes frame_%05d.png in dir into an H.264 video with ffmpeg; returns
// false (doing nothing) when ffmpeg is not on PATH.
bool frames_to_video(const std::string& dir, const std::string& out_mp4, int fps);

}  // namespace wavetank
