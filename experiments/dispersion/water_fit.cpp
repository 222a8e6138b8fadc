#include "io/scene_io.hpp"
#include "experiments/dispersion/water_fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>

namespace wavetank::exp {

double fitted_lattice_omega(double kappa, double L, double k_m, bool diagonals) {
  const double kh = k_m * L;
  if (kh > M_PI * (1 + 1e-12)) return NAN;
  ModelParams p = default_scene().params;  // omega^2 = 2 (c (1-s)/m) f(kh): c = kappa, s = 0, m = 1
  p.m = 1;
  p.c = kappa;
  p.s = 0;
  p.diagonals = diagonals;
  return std::sqrt(std::max(0.0, lattice_omega2(p, kh, 0.0)));
}

double WaterFit::omega_max() const { return std::sqrt(12 * kappa_per_s2); }

std::vector<double> band_wavenumbers(const WaterFitBand& b) {
  std::vector<double> k(b.points);
  for (int i = 0; i < b.points; ++i) {
    const double lam = b.lambda_lo_m * std::pow(b.lambda_hi_m / b.lambda_lo_m, i / double(b.points - 1));
    k[i] = 2 * M_PI / lam;
  }
  return k;
}

namespace {

// Parameters x = (ln kappa, u), L = L_max / (1 + e^-u) with L_max = lambda_lo / 2:
// every wavelength of the band stays inside the lattice's Brillouin zone
// (k L <= pi), so every residual is a real lattice wave.
struct Data {
  const std::vector<double>* k;
  const std::vector<double>* target;
  bool diagonals;
  double L_max;
  double length(double u) const { return L_max / (1 + std::exp(-u)); }
};

// Residual i: omega_lattice / omega_target - 1.
int residuals(const gsl_vector* x, void* params, gsl_vector* f) {
  const auto* d = static_cast<const Data*>(params);
  const double kappa = std::exp(gsl_vector_get(x, 0)), L = d->length(gsl_vector_get(x, 1));
  for (std::size_t i = 0; i < d->k->size(); ++i)
    gsl_vector_set(f, i, fitted_lattice_omega(kappa, L, std::min((*d->k)[i], M_PI / L), d->diagonals) /
                             (*d->target)[i] - 1);
  return GSL_SUCCESS;
}

}  // namespace

WaterFit fit_lattice(const WaterFitBand& band, const std::vector<double>& k, const std::vector<double>& target,
                     bool diagonals) {
  WaterFit out;
  const std::size_t n = k.size(), p = 2;
  // start: the shortest wavelength spans 6 cells, long-wave speeds equal at
  // the band's longest wavelength (c0 = L sqrt(3 kappa) with diagonals)
  const double L0 = band.lambda_lo_m / 6, c_long = target.back() / k.back();
  const double kappa0 = c_long * c_long / ((diagonals ? 3.0 : 1.0) * L0 * L0);
  Data data{&k, &target, diagonals, 0.5 * band.lambda_lo_m};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residuals;
  fdf.df = nullptr;  // forward-difference Jacobian
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &data;
  gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
  gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, p);
  gsl_vector* x0 = gsl_vector_alloc(p);
  gsl_vector_set(x0, 0, std::log(kappa0));
  gsl_vector_set(x0, 1, -std::log(data.L_max / L0 - 1));
  gsl_multifit_nlinear_init(x0, &fdf, w);
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(500, 1e-12, 1e-12, 1e-12, nullptr, nullptr, &info, w);
  const gsl_vector* x = gsl_multifit_nlinear_position(w);
  out.kappa_per_s2 = std::exp(gsl_vector_get(x, 0));
  out.metres_per_h = data.length(gsl_vector_get(x, 1));
  out.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w));
  out.converged = status == GSL_SUCCESS;
  out.message = std::string(gsl_strerror(status)) + (out.converged ? (info == 1 ? " (step)" : info == 2 ? " (gradient)" : " (cost)") : "");
  double ss = 0, mx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double om = fitted_lattice_omega(out.kappa_per_s2, out.metres_per_h, k[i], diagonals);
    const double e = std::isfinite(om) ? om / target[i] - 1 : 1.0;  // beyond the zone: counts as 100 % off
    ss += e * e;
    mx = std::max(mx, std::abs(e));
  }
  out.rms_rel_err = std::sqrt(ss / n);
  out.max_rel_err = mx;
  gsl_vector_free(x0);
  gsl_multifit_nlinear_free(w);
  return out;
}

WaterFit fit_lattice_to_water(const WaterFitBand& band, double depth_m, const WaterConstants& wc, bool diagonals) {
  const auto k = band_wavenumbers(band);
  std::vector<double> t(k.size());
  for (std::size_t i = 0; i < k.size(); ++i) t[i] = water_omega(k[i], depth_m, wc);
  return fit_lattice(band, k, t, diagonals);
}

}  // namespace wavetank::exp
