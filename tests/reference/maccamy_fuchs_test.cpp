// The cylinder-diffraction reference (reference/maccamy_fuchs.hpp) against
// what it must satisfy independently of its series: the no-flux wall, the
// Helmholtz equation away from the cylinder, the incident wave far in front
// and the far-field form, the mirror symmetry, the Jacobi-Anger expansion of
// a vanishing cylinder, and the two limits derived in docs/theory.md s.16
// (long waves: eta(a, theta) = 1 + 2 i ka cos(theta) + O((ka)^2 log ka); short
// waves: total reflection in front, |eta(a, pi)| -> 2).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "reference/maccamy_fuchs.hpp"

namespace wavetank {
namespace {

constexpr double kPi = std::numbers::pi;
using cplx = std::complex<double>;

TEST(MacCamyFuchs, MoreTermsThanTheRuleChangeNothing) {
  // the truncation rule's tail: 40 terms more move the sum by rounding only
  for (double ka : {0.1, 1.0, 5.0})
    for (double kr_over_ka : {1.0, 3.0, 20.0})
      for (double theta : {0.0, 0.7, kPi}) {
        const double kr = ka * kr_over_ka;
        const cplx e = maccamy_fuchs_eta(1.0, ka, kr, theta);
        const cplx more = maccamy_fuchs_eta(1.0, ka, kr, theta, maccamy_fuchs_terms(kr) + 40);
        EXPECT_LT(std::abs(e - more), 1e-13) << "ka " << ka << " kr " << kr << " theta " << theta;
        // and the margin past kr is needed: stopping at m = kr is visibly wrong
        if (kr >= 3) {
          EXPECT_GT(std::abs(e - maccamy_fuchs_eta(1.0, ka, kr, theta, static_cast<int>(std::ceil(kr)))), 1e-6)
              << "kr " << kr;
        }
      }
}

TEST(MacCamyFuchs, HasNoFluxThroughTheCylinder) {
  // d eta / d r = 0 at r = a; one-sided differences of step e combined by
  // Richardson (2 D(e) - D(2e)) are O(e^2 k^3) = O(1e-10 k) off the slope,
  // against a slope of order k |eta| elsewhere
  for (double ka : {0.3, 1.0, 3.0})
    for (double theta : {0.0, 1.0, kPi}) {
      const double a = 1.0, k = ka / a, e = 1e-5 * a;
      const cplx e0 = maccamy_fuchs_eta(k, a, a, theta);
      const cplx d1 = (maccamy_fuchs_eta(k, a, a + e, theta) - e0) / e;
      const cplx d2 = (maccamy_fuchs_eta(k, a, a + 2 * e, theta) - e0) / (2 * e);
      EXPECT_LT(std::abs(2.0 * d1 - d2), 1e-6 * k) << "ka " << ka << " theta " << theta;
      // the incident wave alone has a slope there: the condition is not trivial
      const double inc = std::abs(k * std::cos(theta) * std::exp(cplx(0, ka * std::cos(theta))));
      if (std::abs(std::cos(theta)) > 0.5) {
        EXPECT_GT(inc, 0.25 * k);
      }
    }
}

TEST(MacCamyFuchs, SolvesHelmholtzAwayFromTheCylinder) {
  // lap eta + k^2 eta = 0 by the 5-point Laplacian of step e = 1e-3 / k:
  // truncation (e^2 / 12) (eta_xxxx + eta_yyyy) <= k^4 e^2 / 6 |eta|_max, i.e.
  // 2e-7 k^2 relative; rounding 8e-16 / e^2 = 8e-10 k^2
  const double k = 2.0, a = 0.5, e = 1e-3 / k;
  for (double x : {-2.0, -0.9, 0.0, 0.8, 3.0})
    for (double y : {-1.5, 0.0, 0.7}) {
      if (std::hypot(x, y) < a + 2 * e) continue;
      auto f = [&](double px, double py) { return maccamy_fuchs_eta_xy(k, a, px, py, 0.0, 0.0); };
      const cplx lap = (f(x + e, y) + f(x - e, y) + f(x, y + e) + f(x, y - e) - 4.0 * f(x, y)) / (e * e);
      EXPECT_LT(std::abs(lap + k * k * f(x, y)), 2e-6 * k * k) << x << ", " << y;
    }
}

TEST(MacCamyFuchs, IsSymmetricAboutTheIncidentDirection) {
  for (double theta : {0.3, 1.2, 2.5})
    for (double r : {1.0, 1.7, 4.0}) {
      const cplx p = maccamy_fuchs_eta(1.3, 1.0, r, theta), m = maccamy_fuchs_eta(1.3, 1.0, r, -theta);
      EXPECT_LT(std::abs(p - m), 1e-13);
      const cplx px = maccamy_fuchs_eta_xy(1.3, 1.0, r * std::cos(theta), r * std::sin(theta), 0, 0);
      const cplx mx = maccamy_fuchs_eta_xy(1.3, 1.0, r * std::cos(theta), -r * std::sin(theta), 0, 0);
      EXPECT_LT(std::abs(px - p) + std::abs(mx - p), 1e-12);
    }
  EXPECT_TRUE(std::isnan(maccamy_fuchs_eta_xy(1.0, 1.0, 0.5, 0.0, 0.0, 0.0).real()));  // inside
}

TEST(MacCamyFuchs, TendsToTheIncidentWaveForVanishingCylinders) {
  // Jacobi-Anger: exp(i k r cos theta) = sum eps_m i^m J_m(k r) cos(m theta);
  // the scattered part falls as (k a)^2 for a thin cylinder
  const double k = 1.0, r = 5.0;
  for (double theta : {0.0, 0.7, 2.0, kPi}) {
    const cplx incident = std::exp(cplx(0, k * r * std::cos(theta)));
    const double e1 = std::abs(maccamy_fuchs_eta(k, 0.02, r, theta) - incident);
    const double e2 = std::abs(maccamy_fuchs_eta(k, 0.01, r, theta) - incident);
    EXPECT_LT(e1, 5e-3);
    EXPECT_NEAR(e1 / e2, 4.0, 0.4) << theta;  // (ka)^2 up to a log factor
  }
}

TEST(MacCamyFuchs, ScatteredWaveHasTheFarFieldForm) {
  // eta - eta_i = f(theta) sqrt(2 / (pi k r)) exp(i (k r - pi/4)) (1 + O(1/kr)):
  // the relative misfit falls as 1 / kr (the next term of Hankel's expansion),
  // so by about 4 from kr = 200 to 800; in front (the lit side) |eta| -> |eta_i| = 1
  for (double theta : {0.0, 1.0, kPi}) {
    auto misfit = [&](double kr) {
      const cplx scat = maccamy_fuchs_eta(1.0, 1.0, kr, theta) - std::exp(cplx(0, kr * std::cos(theta)));
      const cplx far = maccamy_fuchs_far_field(1.0, 1.0, theta) * std::sqrt(2 / (kPi * kr)) *
                       std::exp(cplx(0, kr - kPi / 4));
      return std::abs(scat - far) / std::abs(far);
    };
    const double m200 = misfit(200), m800 = misfit(800);
    EXPECT_LT(m800, 1e-2) << theta;
    EXPECT_NEAR(m200 / m800, 4.0, 0.4) << theta;
  }
  // the lit side's envelope: | |eta| - 1 | <= |f(pi)| sqrt(2 / (pi k r)), shrinking as r^(-1/2)
  const double f = std::abs(maccamy_fuchs_far_field(1.0, 1.0, kPi));
  for (double kr : {50.0, 500.0})
    EXPECT_LT(std::abs(std::abs(maccamy_fuchs_eta(1.0, 1.0, kr, kPi)) - 1), 1.05 * f * std::sqrt(2 / (kPi * kr)));
}

TEST(MacCamyFuchs, LongWaveLimitAtTheWall) {
  // by the Wronskian J_m H_m' - J_m' H_m = 2 i / (pi x), eta(a, theta) =
  // (2 i / (pi ka)) sum eps_m i^m cos(m theta) / H_m'(ka); for ka -> 0 the
  // m = 0 term is 1 + O((ka)^2 log ka) and the m = 1 term 2 i ka cos(theta):
  // the wall doubles the incident wave's first-order phase term i ka cos(theta),
  // as a cylinder doubles the tangential speed of a potential flow past it
  for (double ka : {1e-2, 1e-3}) {
    const cplx front = maccamy_fuchs_eta(ka, 1.0, 1.0, kPi);
    EXPECT_NEAR(std::abs(front), 1.0, 2 * ka * ka * std::abs(std::log(ka)));
    EXPECT_NEAR(front.imag() / (-ka), 2.0, ka);  // correction O(ka)
  }
}

TEST(MacCamyFuchs, ShortWavesAreReflectedInFront) {
  // ka -> infinity: the front point sees a plane wall, a standing wave of
  // twice the incident amplitude; the curvature's correction falls as
  // (ka)^(-2) (ka^2 (2 - |eta|) settles at a constant), and the shadow behind empties
  double prev = 0;
  for (double ka : {25.0, 50.0, 100.0}) {
    const double gap = 2 - std::abs(maccamy_fuchs_eta(ka, 1.0, 1.0, kPi));
    EXPECT_GT(gap, 0);
    if (prev > 0) {
      EXPECT_NEAR(prev / gap, 4.0, 0.4) << ka;
    }
    prev = gap;
  }
  EXPECT_LT(std::abs(maccamy_fuchs_eta(100.0, 1.0, 1.0, 0.0)), 0.05);
}

}  // namespace
}  // namespace wavetank
