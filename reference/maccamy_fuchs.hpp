// Diffraction of a plane wave by a vertical circular cylinder (MacCamy and
// Fuchs 1954; linear finite-depth theory, docs/theory.md s.16). A plane
// incident wave eta_i = A exp(i (k x - omega t)) meets a bottom-mounted,
// reflecting cylinder r <= a (no flux through the wall: d eta / d r = 0 at
// r = a). The depth enters only through k, so the same solution serves the
// linear wave equation (k = omega / c) and water (omega^2 = g k tanh k d):
//   eta / A = sum_m eps_m i^m [J_m(k r) - J_m'(k a) / H_m'(k a) H_m(k r)] cos(m theta)
// eps_0 = 1, eps_m = 2 (m >= 1), H_m = J_m + i Y_m (outgoing for the
// exp(-i omega t) convention), theta from the incident direction: theta = 0
// behind the cylinder (the shadow), theta = pi in front (the lit side).
//
// Truncation: past m = kr the terms fall faster than geometrically. By
// Debye's (Airy) form, J_m(x) at m = x + t x^(1/3) is of order
// exp(-(2/3) (2^(1/3) t)^(3/2)), below 1e-16 at t = 12; the scattered term
// J_m'(ka) / H_m'(ka) H_m(kr) falls at least as fast (its ratio to J_m(kr)
// is of order (a / r)^m). So the series is summed to M = ceil(kr + 12
// (kr)^(1/3)) + 10 terms (the 10 for small kr, where J_10(x <= 1) is already
// below 3e-10 and falls as x^m / (2^m m!)); tests/reference/maccamy_fuchs_test.cpp
// checks that more terms change nothing.
#pragma once
#include <complex>

namespace wavetank {

// The number of terms summed for argument kr (the rule above).
int maccamy_fuchs_terms(double kr);

// eta / A at polar (r, theta) about the cylinder's centre, r >= a; `terms` > 0
// overrides the rule (for the convergence test).
std::complex<double> maccamy_fuchs_eta(double k, double a, double r, double theta, int terms = 0);

// The same at (x, y) for a cylinder centred at (cx, cy) and a wave running
// along +x (NaN inside the cylinder).
std::complex<double> maccamy_fuchs_eta_xy(double k, double a, double x, double y, double cx, double cy);

// The far-field scattering amplitude f(theta) = - sum_m eps_m J_m'(ka) /
// H_m'(ka) cos(m theta): eta - eta_i -> A f(theta) sqrt(2 / (pi k r))
// exp(i (k r - pi / 4)) as k r -> infinity.
std::complex<double> maccamy_fuchs_far_field(double k, double a, double theta);

}  // namespace wavetank
