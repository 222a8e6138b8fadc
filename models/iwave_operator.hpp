// The vertical-derivative operator of iWave (Tessendorf 2004, "Interactive
// Water Surfaces"): z_tt = -g L z, where L has the symbol
//   S(k) = omega^2(k) / g:  deep      k
//                           finite    k tanh(k d)
//                           capillary (k + (sigma/rho) k^3 / g) tanh(k d)
// (for deep water L = sqrt(-lap)). On the grid, Tessendorf writes L as a
// convolution with a (2P+1)^2 kernel sampled from the smoothed symbol's
// inverse Hankel transform (in grid units, q = k h, rho = |(i, j)|):
//   K(i, j) = (1/2 pi) int_0^inf S(q / h) exp(-sigma q^2) J0(q rho) q dq,
// and normalises it to G(i, j) = K(i, j) / K(0, 0) (G(0, 0) = 1, his
// G0 = sum q_n^2 exp(-sigma q_n^2)). The operator is then
// (L z)_ij = K(0, 0) sum G(a, b) z_{i+a, j+b}: its symbol is the truncated
// sum kernel_symbol(), which tends to S(k) exp(-sigma (k h)^2) as P grows
// (docs/theory.md s.11). The integral is Simpson's rule on [0, sqrt(36 /
// sigma)] with 4000 intervals (the integrand there is below e^-36 of its
// size; the Bessel factor has >= 80 points a period up to rho = sqrt 2 x 32).
#pragma once
#include <vector>

namespace wavetank {

enum class IwaveDispersion { deep, finite_depth, capillary };

struct IwaveOperatorSpec {
  IwaveDispersion dispersion = IwaveDispersion::deep;
  double g = 9.81;
  double depth = 1;           // finite_depth, capillary
  double sigma_over_rho = 0;  // capillary
  double h = 1;               // grid step
  double kernel_sigma = 1;    // Tessendorf's smoothing sigma (grid units^2)
  int P = 6;                  // kernel half-width
};

// S(k) = omega^2(k) / g of the exact operator.
double iwave_symbol(const IwaveOperatorSpec& s, double k);

struct IwaveKernel {
  int P = 0;
  double scale = 0;       // K(0, 0) (per length unit)
  std::vector<double> G;  // G(a, b) at [(b + P)(2P + 1) + a + P], G(0, 0) = 1
  double at(int a, int b) const { return G[static_cast<std::size_t>((b + P) * (2 * P + 1) + a + P)]; }
};

// Tessendorf's normalised kernel of spec (computed once per spec, cached).
const IwaveKernel& iwave_kernel(const IwaveOperatorSpec& s);

// The symbol of the truncated kernel on a grid of step h:
// scale sum_{a, b} G(a, b) cos(kx a h + ky b h).
double kernel_symbol(const IwaveKernel& K, double h, double kx, double ky);

}  // namespace wavetank
