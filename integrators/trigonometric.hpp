// A Gautschi-type trigonometric integrator (Hochbruck & Lubich 1999; Hairer,
// Lubich & Wanner, Geometric Numerical Integration, ch. XIII) for
//   x'' + beta x' + L x = g(t, x),   g = a_c(t, x) + L x,
// where L is the pre-tensioned lattice's linear operator at rest
// (integrators/linear_functions.hpp), beta = gamma / m the damping rate
// (uniform on free components) and a_c = (f(x) + f_ext(t)) / m the model's
// conservative acceleration; g is the nonlinear remainder (and the external
// force), O(|x|^3) for the vertical lattice. L is the model's exact-1/l
// Jacobian at rest; with the paper's fast 1/l (model.inv_sqrt = "fast") the
// forces differ from it by the approximation's ~1e-3 relative error, which g
// then carries: still second order, no longer exact on the linear lattice.
// Damping is exact in the linear part: with x(t_n + tau) = e^{-beta tau / 2}
// y(tau) the equation becomes y'' + Omega^2 y = G(tau) with
// Omega^2 = L - beta^2/4 and G = e^{beta tau/2} g(e^{-beta tau/2} y), the
// undamped form, whose one-step method (GNI XIII (2.7)-(2.8)) is
//   y1  = cos(h Omega) y0 + h sinc(h Omega) y0' + h^2/2 Psi G0
//   y1' = -Omega sin(h Omega) y0 + cos(h Omega) y0' + h/2 (Psi0 G0 + Psi1 G1)
// with y0 = x_n, y0' = v_n + beta/2 x_n, G0 = g(t_n, Phi x_n),
// G1 = e^{beta h/2} g(t_n + h, Phi x_{n+1}), Psi = psi(h Omega), ...;
// then x_{n+1} = e^{-beta h/2} y1, v_{n+1} = e^{-beta h/2} y1' - beta/2 x_{n+1}.
// For g = 0 this is the exact damped propagator of every mode
// (reference/mode_propagator.hpp), at any h: the method is exact in time for
// the linear lattice; for g != 0 it is second order. Omega^2 may be
// negative (over-damped modes, and the zero modes of L): every function is
// an entire function of z = h^2 Omega^2 (cos -> cosh).
// Filters (integrator.filter), with xi = h Omega:
//   hochbruck_lubich (default)  psi = sinc^2(xi/2), phi = sinc(xi) (1 + sin^2(xi/2) / 3)
//   gautschi                    psi = sinc^2(xi/2), phi = 1
//   garcia_archilla             psi = sinc^2(xi),   phi = sinc(xi)   (the mollified impulse method)
//   hairer_lubich               psi = sinc^2(xi),   phi = 1
//   deuflhard                   psi = sinc(xi),     phi = 1
// Velocity weights: where psi / sinc is entire (the last three) the
// symmetric choice psi1 = psi / sinc, psi0 = cos psi1; for psi = sinc^2(xi/2)
// that quotient is singular at xi = odd multiples of pi, so the velocity
// takes the exact variation-of-constants weights of g interpolated linearly
// over the step, psi1 = sinc^2(xi/2), psi0 = 2 sinc(xi) - sinc^2(xi/2)
// (bounded; the resulting one-step method is second order, not symmetric).
// For s = 1 (the paper's springs) L has no vertical part: the vertical
// functions are those of z = -h^2 beta^2/4 ~ 0, the vertical motion is
// velocity-Verlet-like with exact damping, and only the in-plane motion is
// treated exactly; the method's large-step stability then rests on the
// nonlinear vertical dynamics. Options: filter, route ("auto": transforms
// where the edges allow, else Lanczos; "krylov": Lanczos everywhere),
// krylov_tol, krylov_max. Cost per step: one acceleration, one L x, three
// applications of the matrix functions (velocity, new position with the
// next step's, the new g), each one forward and two to four backward
// transforms, or one Lanczos run.
#pragma once
#include <string>
#include <vector>

#include "integrators/fixed_step.hpp"
#include "integrators/linear_functions.hpp"

namespace wavetank {

struct TrigDefaults {
  static constexpr const char* filter = "hochbruck_lubich";
  static constexpr const char* route = "auto";
  static constexpr double krylov_tol = 1e-12;
  static constexpr long long krylov_max = 200;
};

class Trigonometric final : public FixedStepIntegrator<double> {
 public:
  std::string name() const override { return "gautschi"; }
  // The route the matrix functions take (after init).
  std::string route() const { return lin_.route(); }

 protected:
  void allocate() override;
  void invalidate() override { cached_ = false; }
  bool step(double h) override;

 private:
  // g(t, xbar) = a_c(t, xbar) + L xbar into g_
  void remainder(double t, const double* xbar);

  LinearFunctions lin_;
  double beta_ = 0, h_ = -1;
  bool cached_ = false;  // cx_, sx_, zx_, pg_, p0g_ hold the functions of the current x and g at step h_
  std::vector<double> x0_, v0_, cx_, sx_, zx_, cv_, sv_, xb_, g_, pg_, p0g_, p1g_, zero_, lx_;
};

}  // namespace wavetank
