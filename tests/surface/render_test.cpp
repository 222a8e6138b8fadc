// Off-screen rendering (app/render): a flat lit surface covers the
// image region its corners project to and leaves the rest background; the
// software renderer is deterministic; PNG round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/render/offscreen.hpp"
#include "surface/shading.hpp"

namespace wavetank {
namespace {

struct Flat {
  int nx = 30, ny = 20;
  std::vector<double> pos, nrm;
  Flat() {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        pos.insert(pos.end(), {double(i), double(j), 0.0});
        nrm.insert(nrm.end(), {0.0, 0.0, 1.0});
      }
  }
};

Camera overhead() {
  Camera c;
  c.eye = {14.5, 9.5, 40};
  c.target = {14.5, 9.5, 0};
  c.up = {0, 1, 0};
  c.width = 320;
  c.height = 240;
  return c;
}

bool is_background(const Image& im, int x, int y) {
  const auto* p = im.at(x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

TEST(Render, FlatLitSurfaceFillsItsProjection) {
  Flat f;
  const auto rgb = diffuse_colours(f.nrm.data(), f.nrm.size() / 3);
  OffscreenRenderer r(320, 240);
  const Camera cam = overhead();
  const Image im = r.render(full_triangulation(f.nx, f.ny), f.pos.data(), rgb.data(), cam, {});
  // Corners project to the rectangle [x0, x1] x [y0, y1]; 2 px margins
  // absorb rasterisation rounding (pixel centres, top-left fill rule).
  const auto a = cam.project({0, f.ny - 1.0, 0}), b = cam.project({f.nx - 1.0, 0, 0});
  long inside = 0, inside_lit = 0, outside = 0, outside_bg = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      if (x > a[0] + 2 && x < b[0] - 2 && y > a[1] + 2 && y < b[1] - 2) {
        ++inside;
        inside_lit += !is_background(im, x, y);
      } else if (x < a[0] - 2 || x > b[0] + 2 || y < a[1] - 2 || y > b[1] + 2) {
        ++outside;
        outside_bg += is_background(im, x, y);
      }
    }
  EXPECT_GT(inside, 1000);
  EXPECT_EQ(inside_lit, inside);
  EXPECT_EQ(outside_bg, outside);
  // The flat surface faces the light with n.l = 0.77 (shading.hpp defaults,
  // l normalised): blue = 255 * 0.85 * (0.25 + 0.75 * l_z) within rounding.
  const double lz = 0.77 / std::sqrt(0.4 * 0.4 + 0.5 * 0.5 + 0.77 * 0.77);
  const auto* c = im.at(static_cast<int>((a[0] + b[0]) / 2), static_cast<int>((a[1] + b[1]) / 2));
  EXPECT_NEAR(c[2], 255 * 0.85 * (0.25 + 0.75 * lz), 1.5);
}

TEST(Render, DeterministicAndPngRoundTrip) {
  Flat f;
  for (int k = 0; k < f.nx * f.ny; ++k) f.pos[3 * k + 2] = 0.8 * std::sin(0.7 * f.pos[3 * k]) * std::cos(0.5 * f.pos[3 * k + 1]);
  const auto rgb = diffuse_colours(f.nrm.data(), f.nrm.size() / 3);
  OffscreenRenderer r(320, 240);
  DrawOptions o;
  o.wireframe = true;
  const Image a = r.render(full_triangulation(f.nx, f.ny), f.pos.data(), rgb.data(), overhead(), o);
  const Image b = r.render(full_triangulation(f.nx, f.ny), f.pos.data(), rgb.data(), overhead(), o);
  EXPECT_EQ(a.rgb, b.rgb);
  const auto path = std::filesystem::temp_directory_path() / ("wt_render_" + std::to_string(::getpid()) + ".png");
  write_png(path.string(), a);
  const Image c = read_png(path.string());
  EXPECT_EQ(c.width, a.width);
  EXPECT_EQ(c.height, a.height);
  EXPECT_EQ(c.rgb, a.rgb);
  EXPECT_TRUE(is_wavetank_png(path.string()));  // the marker the output rules recognise
  { std::ofstream(path, std::ios::binary | std::ios::trunc) << "\x89PNG\r\n\x1a\n"; }
  EXPECT_FALSE(is_wavetank_png(path.string()));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace wavetank
