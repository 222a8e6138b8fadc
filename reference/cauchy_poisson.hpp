// Circular waves from a Gaussian hump at rest (Cauchy-Poisson, docs/theory.md s.6):
//   eta0(r) = A exp(-r^2 / (2 R^2)),  its Hankel transform
//   eta0_hat(k) = int_0^inf eta0(r) J0(k r) r dr = A R^2 exp(-k^2 R^2 / 2),
//   eta(r, t) = int_0^inf k eta0_hat(k) J0(k r) cos(omega(k) t) dk,
// by direct quadrature (GSL gsl_sf_bessel_J0, gsl_integration_qag, 61-point
// Gauss-Kronrod) on [0, kmax], kmax R = sqrt(80) (the integrand there is
// below e^-40 of its peak). Metres and seconds.
#pragma once
#include "reference/dispersion.hpp"

namespace wavetank {

double cauchy_poisson_gaussian(double r, double t, double A, double R, double depth_m,
                               const WaterConstants& w = {}, double epsrel = 1e-11);

}  // namespace wavetank
