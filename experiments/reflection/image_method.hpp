// The image method of docs/theory.md s.7 for a pulse meeting a straight wall at
// the west edge (x = 0, node column i = 0) of a y-periodic strip:
//   walled run  W: nx_w x ny, west = the edge under test, east fixed (far),
//   free run    F: nx_f x ny periodic, same source (walled node i = free node i + off),
//   mirror run  M: F with the source mirrored about the plane x = x_m,
//                  x_m = 0 (through the edge nodes) or -h/2 (half a cell outside).
// If the wall is a perfect mirror, W = F + R M on the walled nodes; R is the
// least-squares projection of (W - F) onto M over a window of node columns
// i < window and sample times t_k, and the fit residual ||W - F - R M|| /
// ||W - F|| says how good the image picture is. All three runs share the same
// y period, so the y-wraps cancel exactly; the sizes keep every other
// reflection and wrap out of the window until t_end (see the README).
#pragma once
#include <string>
#include <vector>

#include "experiments/common/experiment.hpp"
#include "models/params.hpp"

namespace wavetank::reflect {

struct Setup {
  double s = 0.8, amplitude = 0.01, radius = 2.0;  // position pulse at rest, Gaussian sigma
  bool velocity_kick = false;  // true: the Gaussian is a velocity kick at rest position (the paper's Fig. 4)
  bool plane = false;      // true: line source (u depends on x only); false: round pulse at y = ny/2
  int nx_w = 64, nx_f = 128, ny = 64, off = 48;
  double x0 = 16;          // source distance from the wall (h)
  int window = 32;         // node columns i < window enter the fit
  double dt = 0.1, t_end = 40, sample_dt = 1.0;
  double gamma = 0.0;
};

// Window heights of one run at every sample time: [sample][j][i < window].
struct Samples {
  std::vector<double> z;
  std::string status = "completed", message;
};

// edge: fixed, vertical or half_cell for the walled run (scenes/strip.toml).
Samples run_walled(const exp::Args& a, const Setup& s, EdgeKind edge);
// mirror_shift: 0 for the free run (source at x0), else the source sits at
// 2 x_m - x0 with x_m = 0 (mirror_plane = 0) or -h/2 (mirror_plane = -0.5).
Samples run_free(const exp::Args& a, const Setup& s, bool mirrored, double mirror_plane);

struct Fit {
  double r = 0;           // reflection coefficient
  double residual = 0;    // ||d - R m|| / ||d||
  double norm_d = 0, norm_m = 0;
};
Fit fit_image(const Samples& walled, const Samples& free, const Samples& mirror);

}  // namespace wavetank::reflect
