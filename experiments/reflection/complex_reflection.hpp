// The reflection coefficient as a complex function R(k, theta) of the
// incident wave (docs/theory.md s.7), not a single image-fit number.
//
// A narrow-band plane packet (y-periodic strip, one y wavenumber ky = 2 pi m
// / ny exactly, carrier kx0, Gaussian envelope in x) is launched towards the
// west wall of a long strip (walled run W) and, unchanged, in a free periodic
// strip (F), and its mirror image through the edge nodes (M, moving away from
// the wall position). D = W - F is the reflected wave alone on the walled
// side. At probe columns a few h off the wall, both D and M are transients
// that pass completely within the run; their Fourier transforms in y (at ky)
// and in time (at each frequency omega of the packet's band) give
//   R(omega; ky) = D^(omega) / M^(omega)
// (least squares over the probe columns), exact for a linear time-invariant
// edge: at fixed (ky, omega) an outgoing wave has one kx. The incident angle
// is theta = atan(ky / kx) with kx from the scheme's own dispersion
// (symplectic Euler: Omega = 2 asin(omega dt / 2) / dt of the lattice omega).
// R = +-exp(-2 i kx x_w) for an even (+) or odd (-) mirror at x = x_w, so the
// phase gives the effective wall position: the plane the edge reflects about.
#pragma once
#include <string>
#include <vector>

#include "experiments/common/experiment.hpp"
#include "models/params.hpp"

namespace wavetank::reflect {

struct PacketSetup {
  // linear lattice; the Gaussian envelope is wide (narrow band, 1/sigma in k) so that no part of an
  // oblique packet's band grazes the wall (kx -> 0 lingers at the probes and is never transformed whole)
  double s = 0.8, amplitude = 0.01, sigma = 10.0;
  int ny = 32, nx_w = 300, nx_f = 600;            // strip widths (y period) and lengths
  double x0 = 60;                                  // packet centre, h from the wall (6 sigma)
  int probe_lo = 8, probe_hi = 24;                 // probe columns [lo, hi] off the wall
  double dt = 0.1, sample_dt = 0.5;
  // The run lasts until the packet's envelope (8 sigma wide) has gone to the wall and back past the
  // last probe at the x group speed of the carrier, and at most t_max: before any other reflection
  // or wrap (east wall, periodic free strip) can reach a probe (paths >= 2 nx_w - probe_hi).
  double t_max = 560;
  double band = 0.1;      // frequencies where |M^| >= band x its peak enter the table ...
  double band_k = 2.5;    // ... within |k - k0| <= band_k / sigma of the carrier
};

struct ROmega {
  int m = 0;                          // y mode: ky = 2 pi m / ny
  double k0 = 0;                      // the packet's carrier |k|
  double omega = 0, kx = 0, ky = 0, k = 0, theta_deg = 0;
  double re = 0, im = 0, abs = 0, phase = 0;  // R = re + i im = abs e^(i phase)
  double wall_position = 0;           // x_w (h, from the edge nodes, + into the water)
  std::string mirror;                 // "even" (R ~ +1) or "odd" (R ~ -1)
  double residual = 0;                // ||D^ - R M^|| / ||D^|| over the probes
  double weight = 0;                  // |M^| / its peak over the band
};

struct PacketResult {
  EdgeKind edge = EdgeKind::fixed;
  double t_end = 0;
  std::vector<ROmega> rows;
  std::string status = "completed", message;
};

// One packet (carrier |k| = k0, y mode m) against each of `edges` (the free
// and mirrored runs shared): one result per edge.
std::vector<PacketResult> complex_reflection(const exp::Args& a, const PacketSetup& ps,
                                             const std::vector<EdgeKind>& edges, double k0, int m);

// The paper's s = 1 in the all-vertical-only heights model: a fixed wall is
// an exact odd mirror at any amplitude (the walled run equals a free run with
// an odd source pair), while the image superposition W = F - M does not hold.
struct OddMirror {
  double amplitude = 0;
  double mirror_dev = 0;             // max |W - P| / max |W| (P: odd source pair, free run)
  double superposition_residual = 0; // ||W - (F - M)|| / ||W - F||
  std::string status = "completed", message;
};
OddMirror odd_mirror_s1(const exp::Args& a, double amplitude);

}  // namespace wavetank::reflect
