// Exact linear water-wave references (potential flow, small amplitude;
// docs/theory.md s.6), for the water models' scenes. Units: metres and
// seconds with WaterConstants (g, sigma, rho); depths in metres.
//
//   wavenumber          k of angular frequency omega on depth d: the root of
//                       omega^2 = (g k + sigma/rho k^3) tanh(k d) (Newton on
//                       a bracket; the dispersion relation is monotone in k).
//   seiche_omega        standing waves in a closed rectangular basin of
//                       reflecting walls at x = 0, Lx and y = 0, Ly:
//                       eta = cos(m pi x / Lx) cos(n pi y / Ly) cos(omega t),
//                       k = pi sqrt((m/Lx)^2 + (n/Ly)^2) exactly; the
//                       period is 2 pi / omega(k).
//   shoaling_coefficient the amplitude ratio A(d) / A(d0) of a wave of fixed
//                       frequency running at normal incidence from depth d0
//                       to d over a gentle slope, from the conserved energy
//                       flux E cg: Ks = sqrt(cg(d0) / cg(d)).
//   greens_law          its shallow-water limit (k d << 1): (d0 / d)^(1/4).
// The cylinder-diffraction solution is reference/maccamy_fuchs.hpp.
#pragma once
#include <cmath>

#include "reference/dispersion.hpp"

namespace wavetank {

double water_wavenumber(double omega, double depth, const WaterConstants& w = {});

double seiche_omega(int m, int n, double Lx, double Ly, double depth, const WaterConstants& w = {});

double shoaling_coefficient(double omega, double d0, double d, const WaterConstants& w = {});
inline double greens_law(double d0, double d) { return std::pow(d0 / d, 0.25); }

}  // namespace wavetank
