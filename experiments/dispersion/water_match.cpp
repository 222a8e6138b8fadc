// GSL fit of the lattice (kappa = c (1-s)/m per s^2, metres per h) to linear
// gravity-capillary water over wavelength bands (water_fit.hpp): where the
// lattice can match (shallow-to-intermediate gravity waves) and where it
// cannot (deep gravity, capillary, the band across both). The error of the
// fit is then scanned over 1 mm .. 20 m: the wavelengths where it stays
// below 5 %, and where the lattice has no wave (below 2 L).
#include <cmath>
#include <string>

#include "experiments/dispersion/parts.hpp"

namespace wavetank::exp {

namespace {

// Contiguous wavelengths around lambda_mid with |error| < tol (NaN if none).
void band_below(double kappa, double L, double depth, const WaterConstants& w, double lambda_mid, double tol,
                double& lo, double& hi) {
  auto err = [&](double lam) {
    const double k = 2 * M_PI / lam, om = fitted_lattice_omega(kappa, L, k);
    return std::isfinite(om) ? std::abs(om / water_omega(k, depth, w) - 1) : INFINITY;
  };
  lo = hi = NAN;
  if (!(err(lambda_mid) < tol)) return;
  const double f = std::pow(10.0, 1.0 / 400);  // 400 steps per decade
  lo = hi = lambda_mid;
  while (lo > 1e-4 && err(lo / f) < tol) lo /= f;
  while (hi < 1e3 && err(hi * f) < tol) hi *= f;
}

}  // namespace

WaterMatch run_water_fit(bool quick, const Output& out, Checks& check, nlohmann::json& meta) {
  WaterMatch wm;
  const int pts = quick ? 30 : 80;
  const std::vector<WaterFitBand> bands = {{"gravity_shallow", 0.4, 4.0, pts},
                                           {"gravity_deep", 0.03, 0.2, pts},
                                           {"capillary", 0.002, 0.017, pts},
                                           {"gravity_capillary", 0.005, 2.0, pts}};
  Table fits({"band", "depth_m", "lambda_lo_m", "lambda_hi_m", "points", "kappa_per_s2", "metres_per_h",
              "omega_max_rad_s", "seconds_per_unit_s08", "rms_rel_err", "max_rel_err", "band5_lo_m", "band5_hi_m",
              "brillouin_lambda_min_m", "iterations", "status", "message"});
  Table curves({"band", "lambda_m", "k_rad_m", "omega_water_rad_s", "omega_lattice_fit_rad_s", "rel_err", "status"});
  nlohmann::json jf = nlohmann::json::object();
  for (const auto& b : bands) {
    progress("dispersion", "water fit: " + b.name);
    const WaterFit f = fit_lattice_to_water(b, wm.depth_m, wm.water);
    const double T = std::sqrt(7.0 * (1 - wm.model_s) / 4.0 / f.kappa_per_s2);
    double lo, hi;
    band_below(f.kappa_per_s2, f.metres_per_h, wm.depth_m, wm.water, std::sqrt(b.lambda_lo_m * b.lambda_hi_m), 0.05,
               lo, hi);
    fits.row().add(b.name).add(wm.depth_m).add(b.lambda_lo_m).add(b.lambda_hi_m).add(b.points).add(f.kappa_per_s2)
        .add(f.metres_per_h).add(f.omega_max()).add(T).add(f.rms_rel_err).add(f.max_rel_err).add(lo).add(hi)
        .add(2 * f.metres_per_h).add(f.iterations).add(f.converged ? "converged" : "not_converged").add(f.message);
    jf[b.name] = {{"kappa_per_s2", f.kappa_per_s2}, {"metres_per_h", f.metres_per_h}, {"max_rel_err", f.max_rel_err},
                  {"band5_m", {lo, hi}}};
    check(f.converged, "water fit " + b.name + ": GSL nlinear converged (" + f.message + ")");
    for (int i = 0; i <= 240; ++i) {  // 1 mm .. 20 m
      const double lam = 1e-3 * std::pow(2e4, i / 240.0), k = 2 * M_PI / lam;
      const double ow = water_omega(k, wm.depth_m, wm.water);
      const double ol = fitted_lattice_omega(f.kappa_per_s2, f.metres_per_h, k);
      curves.row().add(b.name).add(lam).add(k).add(ow).add(ol).add(ol / ow - 1)
          .add(std::isfinite(ol) ? "ok" : "beyond_brillouin_zone");
    }
    if (b.name == "gravity_shallow") {
      wm.fit = f;
      wm.seconds_per_unit = T;
      wm.band5_lo_m = lo;
      wm.band5_hi_m = hi;
      // shallow-to-intermediate gravity waves (k d = 0.16 .. 1.6): both media start at a common
      // long-wave speed (sqrt(g d) = c0 L / T) and both bend down with k (water as (k d)^2 / 6,
      // the lattice as (k L)^2 / 24, so L ~ 2 d), so two parameters hold the decade: the claim
      // is the 5 % criterion. (Shorter bands at this depth reach deep water, which bends
      // more than the lattice can before its zone edge: gravity_deep.)
      check(f.max_rel_err < 0.05, "gravity_shallow band (0.4 - 4 m, d = 0.1 m): fitted lattice within 5 % of water "
                                  "(worst " + std::to_string(f.max_rel_err) + ")");
    }
    if (b.name == "capillary")  // phase speed rises with k there, the lattice's only falls: no fit can hold 5 %
      check(f.max_rel_err > 0.05, "capillary band (2 - 17 mm): no lattice fit reaches 5 % (best worst error " +
                                      std::to_string(f.max_rel_err) + ")");
  }
  fits.write(out.path("water_fit.csv"));
  curves.write(out.path("water_fit_curves.csv"));
  {  // the fit recovers a lattice exactly: synthetic data from kappa = 3 /s^2, L = 2 cm
    const WaterFitBand b{"self", 0.05, 1.0, pts};
    const auto k = band_wavenumbers(b);
    std::vector<double> t(k.size());
    for (std::size_t i = 0; i < k.size(); ++i) t[i] = fitted_lattice_omega(3.0, 0.02, k[i]);
    const WaterFit f = fit_lattice(b, k, t);
    // noise-free, well-posed 2-parameter problem: recovery to ~1e-8 (GSL tolerances 1e-12); 1e-6 allowed
    check(std::abs(f.kappa_per_s2 / 3.0 - 1) < 1e-6 && std::abs(f.metres_per_h / 0.02 - 1) < 1e-6,
          "fit of lattice-generated data recovers kappa and L to 1e-6");
  }
  meta["water_fit"] = {{"depth_m", wm.depth_m}, {"g", wm.water.g}, {"sigma", wm.water.sigma}, {"rho", wm.water.rho},
                       {"method", "gsl_multifit_nlinear trust region (LM), FD Jacobian, residual omega_lat/omega_w - 1, "
                                  "params ln kappa, ln L; axis, diagonals on"},
                       {"bands", jf}, {"mapping_model_s", wm.model_s},
                       {"mapping_seconds_per_unit", wm.seconds_per_unit}};
  return wm;
}

}  // namespace wavetank::exp
