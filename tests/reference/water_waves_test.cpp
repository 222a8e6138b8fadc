// The linear water-wave references (reference/water_waves.hpp) against
// independent forms: the dispersion relation's inverse, Merian's shallow
// basin formula and the textbook shoaling coefficient.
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

}  // namespace
}  // namespace wavetank
