// Least-squares fit of the pre-tensioned lattice to real water (docs/theory.md
// s.2, s.6). Along the grid axis the lattice with diagonals has
//   omega^2 = 6 kappa (1 - cos(k L)),   kappa = c (1 - s) / m,
// (sides only: 2 kappa (1 - cos(k L))) with L metres per grid step h and
// kappa in 1/s^2 once the model's time unit is mapped to seconds. kappa and
// the seconds per time unit T enter only as kappa_model / T^2, so the fit
// determines kappa (per s^2) and L; T then follows from the model's own
// c (1-s)/m: T = sqrt(c (1-s) / (m kappa)).
// The fit minimises sum_i (omega_lattice(k_i) / omega_water(k_i) - 1)^2 over
// log-spaced wavelengths of the band, parameters (ln kappa, u) with
// L = (lambda_lo / 2) / (1 + e^-u), so kappa > 0 and every wavelength of the
// band lies inside the lattice's Brillouin zone (lambda >= 2 L); GSL
// gsl_multifit_nlinear, Levenberg-Marquardt trust region, finite-difference
// Jacobian.
// The lattice cannot match: above its Brillouin zone (wavelengths < 2 L, no
// wave exists), near its top (omega saturates at sqrt(12 kappa) while water
// keeps rising), and capillary waves (phase speed rising with k where the
// lattice's falls).
#pragma once
#include <string>
#include <vector>

#include "reference/dispersion.hpp"

namespace wavetank::exp {

struct WaterFitBand {
  std::string name;
  double lambda_lo_m = 0.2, lambda_hi_m = 2.0;
  int points = 60;
};

struct WaterFit {
  double kappa_per_s2 = NAN;  // c (1-s)/m with the time unit mapped to 1 s
  double metres_per_h = NAN;
  double rms_rel_err = NAN, max_rel_err = NAN;  // over the fitted band
  int iterations = 0;
  bool converged = false;
  std::string message;
  double omega_max() const;  // axis top of the Brillouin zone, rad/s (diagonals)
};

// omega (rad/s) of the fitted lattice along the axis at k rad/m; NaN beyond
// the Brillouin zone (k L > pi), where the lattice has no wave of that length.
double fitted_lattice_omega(double kappa_per_s2, double metres_per_h, double k_m, bool diagonals = true);

// target(k) gives omega (rad/s) of the medium to fit; water by default.
WaterFit fit_lattice(const WaterFitBand& band, const std::vector<double>& k_m, const std::vector<double>& target,
                     bool diagonals = true);
WaterFit fit_lattice_to_water(const WaterFitBand& band, double depth_m, const WaterConstants& w = {},
                              bool diagonals = true);
// log-spaced wavenumbers (rad/m) of the band's wavelengths
std::vector<double> band_wavenumbers(const WaterFitBand& band);

}  // namespace wavetank::exp
