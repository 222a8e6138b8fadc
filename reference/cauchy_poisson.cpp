#include "reference/cauchy_poisson.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace wavetank {

namespace {
struct Args {
  double r, t, A, R, d;
  WaterConstants w;
};
double integrand(double k, void* p) {
  const auto* a = static_cast<const Args*>(p);
  const double hat = a->A * a->R * a->R * std::exp(-0.5 * k * k * a->R * a->R);
  return k * hat * gsl_sf_bessel_J0(k * a->r) * std::cos(water_omega(k, a->d, a->w) * a->t);
}
struct WorkspaceDeleter {
  void operator()(gsl_integration_workspace* w) const { gsl_integration_workspace_free(w); }
};
}  // namespace

double cauchy_poisson_gaussian(double r, double t, double A, double R, double depth_m, const WaterConstants& w,
                               double epsrel) {
  gsl_set_error_handler_off();  // errors come back as status codes, turned into exceptions here
  const std::size_t limit = 2000;
  std::unique_ptr<gsl_integration_workspace, WorkspaceDeleter> ws(gsl_integration_workspace_alloc(limit));
  Args args{r, t, A, R, depth_m, w};
  gsl_function f{&integrand, &args};
  double result = 0, abserr = 0;
  const double kmax = std::sqrt(80.0) / R;
  const int st = gsl_integration_qag(&f, 0.0, kmax, 1e-14 * std::abs(A), epsrel, limit, GSL_INTEG_GAUSS61, ws.get(),
                                     &result, &abserr);
  if (st != GSL_SUCCESS)
    throw std::runtime_error(std::string("cauchy_poisson_gaussian: GSL qag: ") + gsl_strerror(st));
  return result;
}

}  // namespace wavetank
