// GSL 2.7 odeiv2 adapters (double only). Adaptive steppers use the objects of a
// gsl_odeiv2_driver (standard control on y with atol/rtol), stepped by
// gsl_odeiv2_evolve_apply so that the run-wide step limit is exact; gsl_rk4 is
// fixed-step (gsl_odeiv2_step_apply with dt). Steppers that need a Jacobian
// (rk2imp, rk4imp, bsimp, msbdf) get the model's, as a DENSE row-major
// (2 ndof)^2 matrix: small grids only (refused above 2400 unknowns).
#pragma once
#include <memory>
#include <string>

#include "integrators/integrator.hpp"

namespace wavetank {

enum class GslStepper { rk4, rkf45, rkck, rk8pd, rk2imp, rk4imp, bsimp, msadams, msbdf };

struct GslSpec {
  std::string name;
  GslStepper stepper = GslStepper::rk8pd;
  bool fixed = false;
  bool needs_jacobian = false;
};

std::unique_ptr<Integrator<double>> make_gsl(const GslSpec& spec);

}  // namespace wavetank
