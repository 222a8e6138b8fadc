// Checks the viewer's scripted screenshots (tests/surface/view.cmake):
// usage: view_shot_check STILL.png CLICKED.png X Y. The still frame must
// show a lit surface (a large non-background region of one flat-surface
// colour); the clicked frame must differ from it near (X, Y): the ripple.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/render/image.hpp"

int main(int argc, char** argv) {
  using namespace wavetank;
  if (argc != 5) return std::fprintf(stderr, "usage: view_shot_check STILL CLICKED X Y\n"), 2;
  const Image a = read_png(argv[1]), b = read_png(argv[2]);
  const int cx = std::atoi(argv[3]), cy = std::atoi(argv[4]);
  if (a.width != b.width || a.height != b.height) return std::fprintf(stderr, "size mismatch\n"), 1;
  const auto* bg = a.at(0, 0);  // a corner above the horizon: background
  long surface = 0, near_diff = 0;
  int bmin = 255, bmax = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto *p = a.at(x, y), *q = b.at(x, y);
      if (p[0] != bg[0] || p[1] != bg[1] || p[2] != bg[2]) {
        ++surface;
        bmin = std::min<int>(bmin, p[2]);
        bmax = std::max<int>(bmax, p[2]);
      }
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(q[c])));
      if (d > 8 && std::abs(x - cx) < 150 && std::abs(y - cy) < 150) ++near_diff;
    }
  const double frac = double(surface) / (double(a.width) * a.height);
  std::printf("surface fraction %.3f, still blue range [%d, %d], pixels changed near click %ld\n", frac, bmin, bmax,
              near_diff);
  // A flat surface under one directional light is one colour up to edge
  // anti-aliasing-free rasterisation: spread <= 2 levels allowed; it fills
  // a fifth of the frame in the default camera; the ripple of a radius-2
  // kick after ~10 time units covers thousands of pixels, 300 is a floor.
  // The clicked frame carries the overlay (the still one runs --no-overlay):
  // white font pixels on a dark panel in the bottom-left corner.
  long white = 0;
  for (int y = b.height - 40; y < b.height; ++y)
    for (int x = 0; x < 200; ++x) {
      const auto* q = b.at(x, y);
      if (q[0] == 255 && q[1] == 255 && q[2] == 255) ++white;
    }
  std::printf("overlay: %ld white text pixels in the bottom-left corner\n", white);
  const bool ok = frac > 0.2 && bmax - bmin <= 2 && bmax > 100 && near_diff > 300 && white > 100;
  return ok ? 0 : 1;
}
