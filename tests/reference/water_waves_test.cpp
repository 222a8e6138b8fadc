// The linear water-wave references (reference/water_waves.hpp) against
// independent forms: the dispersion relation's inverse, Merian's shallow
// basin formula, the textbook shoaling coefficient, the cylinder's no-flux
// wall and the Jacobi-Anger expansion of the incident wave.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "reference/water_waves.hpp"

namespace wavetank {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(WaterWaves, WavenumberInvertsTheDispersionRelation) {
  const WaterConstants w;
  for (double d : {0.01, 0.1, 1.0, 100.0})
    for (double omega : {0.5, 3.0, 20.0, 300.0}) {
      const double k = water_wavenumber(omega, d, w);
      EXPECT_NEAR(water_omega(k, d, w), omega, 1e-12 * omega) << "d " << d << " omega " << omega;
    }
}

TEST(WaterWaves, ShallowSeichesHaveMeriansPeriods) {
  // gravity only, k d -> 0: omega = k sqrt(g d) (1 - (k d)^2 / 6 + ...), so
  // the relative difference from Merian's T = 2 L / (m sqrt(g d)) is (k d)^2 / 6
  WaterConstants w;
  w.sigma = 0;
  const double L = 10.0, d = 0.05;
  for (int m = 1; m <= 3; ++m) {
    const double T = 2 * kPi / seiche_omega(m, 0, L, 4.0, d, w);
    const double merian = 2 * L / (m * std::sqrt(w.g * d));
    const double kd = m * kPi / L * d;
    EXPECT_NEAR(T / merian - 1, kd * kd / 6, 0.1 * kd * kd / 6) << "mode " << m;
  }
  // a 2-D mode: k = pi sqrt((m/Lx)^2 + (n/Ly)^2)
  EXPECT_DOUBLE_EQ(seiche_omega(1, 1, 3.0, 4.0, 0.5, w), water_omega(kPi * std::hypot(1 / 3.0, 1 / 4.0), 0.5, w));
}

TEST(WaterWaves, ShoalingMatchesTheTextbookFormulaAndGreensLaw) {
  WaterConstants w;
  w.sigma = 0;
  const double omega = 2 * kPi / 8.0;  // an 8 s swell from deep water
  for (double d : {20.0, 5.0, 1.0}) {
    // from deep water: Ks = [tanh(kd) (1 + 2 kd / sinh(2 kd))]^(-1/2)
    const double k = water_wavenumber(omega, d, w), kd = k * d;
    const double textbook = 1 / std::sqrt(std::tanh(kd) * (1 + 2 * kd / std::sinh(2 * kd)));
    EXPECT_NEAR(shoaling_coefficient(omega, 1e4, d, w), textbook, 1e-9 * textbook) << "d " << d;
  }
  // both depths shallow: Green's law, to O((k d)^2)
  const double d0 = 0.2, d1 = 0.05, om = 0.5;
  const double kd0 = water_wavenumber(om, d0, w) * d0;
  EXPECT_NEAR(shoaling_coefficient(om, d0, d1, w) / greens_law(d0, d1) - 1, 0, kd0 * kd0);
}

TEST(WaterWaves, MacCamyFuchsHasNoFluxThroughTheCylinder) {
  // d eta / d r = 0 at r = a (the radial velocity vanishes), checked by a
  // central difference of step 1e-5 a: truncation O(1e-10), far below |eta|
  for (double ka : {0.3, 1.0, 3.0})
    for (double theta : {0.0, 1.0, kPi}) {
      const double a = 1.0, k = ka / a, e = 1e-5 * a;
      const auto d = (maccamy_fuchs_eta(k, a, a + 2 * e, theta) - maccamy_fuchs_eta(k, a, a, theta)) / (2 * e);
      const auto c = (maccamy_fuchs_eta(k, a, a + e, theta) - maccamy_fuchs_eta(k, a, a, theta)) / e;
      // one-sided differences at the wall: first- and second-order estimates of the slope
      const auto slope = 2.0 * c - d;  // Richardson: O(e^2)
      EXPECT_LT(std::abs(slope), 1e-6 * k) << "ka " << ka << " theta " << theta;
    }
}

TEST(WaterWaves, MacCamyFuchsTendsToTheIncidentWaveForSmallCylinders) {
  // Jacobi-Anger: exp(i k r cos theta) = sum eps_m i^m J_m(k r) cos(m theta);
  // the scattered part falls as (k a)^2 for a thin cylinder
  const double k = 1.0, r = 5.0;
  for (double theta : {0.0, 0.7, 2.0, kPi}) {
    const std::complex<double> incident = std::exp(std::complex<double>(0, k * r * std::cos(theta)));
    const double e1 = std::abs(maccamy_fuchs_eta(k, 0.02, r, theta) - incident);
    const double e2 = std::abs(maccamy_fuchs_eta(k, 0.01, r, theta) - incident);
    EXPECT_LT(e1, 5e-3);
    EXPECT_NEAR(e1 / e2, 4.0, 0.4) << theta;  // (ka)^2 scaling
  }
}

}  // namespace
}  // namespace wavetank
