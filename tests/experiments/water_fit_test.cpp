// The GSL fit of the lattice to a dispersion relation (experiments/dispersion/
// water_fit.hpp): it recovers a lattice from the lattice's own frequencies,
// its omega is the reference lattice's along the axis and undefined beyond
// the Brillouin zone, and on shallow water its long-wave speed L sqrt(3 kappa)
// approaches sqrt(g d).
#include <gtest/gtest.h>

#include <cmath>

#include "io/scene_io.hpp"
#include "experiments/dispersion/water_fit.hpp"

using namespace wavetank;
using namespace wavetank::exp;

TEST(WaterFit, RecoversALatticeFromItsOwnFrequencies) {
  const WaterFitBand band{"self", 0.05, 1.0, 40};
  const auto k = band_wavenumbers(band);
  for (bool diag : {true, false}) {
    std::vector<double> t(k.size());
    for (std::size_t i = 0; i < k.size(); ++i) t[i] = fitted_lattice_omega(2.5, 0.015, k[i], diag);
    const WaterFit f = fit_lattice(band, k, t, diag);
    ASSERT_TRUE(f.converged) << f.message;
    // noise-free two-parameter problem, GSL tolerances 1e-12: 1e-7 leaves room for the FD Jacobian
    EXPECT_NEAR(f.kappa_per_s2 / 2.5, 1.0, 1e-7);
    EXPECT_NEAR(f.metres_per_h / 0.015, 1.0, 1e-7);
    EXPECT_LT(f.max_rel_err, 1e-9);
  }
}

TEST(WaterFit, LatticeOmegaIsTheReferenceLatticeAlongTheAxis) {
  ModelParams p = default_scene().params;
  p.s = 0.8;
  const double kappa = p.c * (1 - p.s) / p.m;
  for (double kh : {0.1, 1.0, 2.0, 3.0})
    EXPECT_NEAR(fitted_lattice_omega(kappa, 1.0, kh), lattice_omega(p, kh, 0.0), 1e-14);
  EXPECT_TRUE(std::isnan(fitted_lattice_omega(kappa, 1.0, 3.2)));  // beyond k L = pi
}

TEST(WaterFit, ShallowWaterFitHasTheShallowWaterSpeed) {
  // d = 0.05 m, wavelengths 1-4 m: k d <= 0.31, water within ~2 % of sqrt(g d) (tanh expansion
  // (k d)^2 / 6); the lattice fitted there must carry about that long-wave speed
  const WaterFitBand band{"shallow", 1.0, 4.0, 40};
  const WaterFit f = fit_lattice_to_water(band, 0.05);
  ASSERT_TRUE(f.converged) << f.message;
  EXPECT_NEAR(f.metres_per_h * std::sqrt(3 * f.kappa_per_s2) / std::sqrt(9.81 * 0.05), 1.0, 0.02);
  EXPECT_LT(f.max_rel_err, 0.02);
}
