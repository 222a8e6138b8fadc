// The dam-break references (reference/dam_break.hpp) against forms that do
// not use their construction: conservation of mass and the momentum balance
// of the whole solution, the Rankine-Hugoniot relations at Stoker's shock,
// the characteristic speeds, and Stoker -> Ritter as h_right -> 0.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/dam_break.hpp"

namespace wavetank {
namespace {

constexpr double g = 9.81;

// Simpson's rule of f on [a, b] in m panels: exact for the cubics the
// solution is piecewise (h quadratic, h u cubic in x), so split at the kinks.
template <class F>
double simpson(F f, double a, double b, int m = 64) {
  if (b <= a) return 0;
  const double w = (b - a) / m;
  double s = f(a) + f(b);
  for (int q = 1; q < m; ++q) s += (q % 2 ? 4 : 2) * f(a + q * w);
  return s * w / 3;
}

// integral of f over [a, b] with the solution's breakpoints at time t
template <class F>
double integral(const DamBreak& db, F f, double a, double b, double t) {
  const double cl = std::sqrt(g * db.h_left), hm = db.h_middle(), um = db.u_middle();
  const double tail = db.h_right == 0 ? db.shock_speed() : um - std::sqrt(g * hm);
  const double cuts[] = {a, db.x0 - cl * t, db.x0 + tail * t, db.x0 + db.shock_speed() * t, b};
  double s = 0;
  for (int q = 0; q < 4; ++q) {
    const double lo = cuts[q] + 1e-13, hi = cuts[q + 1] - 1e-13;  // stay off the jumps
    s += simpson(f, lo, hi);
  }
  return s;
}

TEST(DamBreak, MassIsConservedAndTheMomentumGrowsByThePressureDifference) {
  // d/dt int h dx = 0 and d/dt int h u dx = g (h_l^2 - h_r^2) / 2 over a
  // domain the waves have not left: both integrals exact up to the 2e-13
  // left out at each jump.
  for (const double hr : {0.0, 0.05, 0.3, 0.7}) {
    const DamBreak db{g, 1.0, hr, 0.0};
    const double t = 0.7, a = -5, b = 5;
    const double mass = integral(db, [&](double x) { return db.at(x, t).h; }, a, b, t);
    const double mom = integral(db, [&](double x) { auto s = db.at(x, t); return s.h * s.u; }, a, b, t);
    EXPECT_NEAR(mass, 5 * 1.0 + 5 * hr, 1e-11) << hr;
    EXPECT_NEAR(mom, t * 0.5 * g * (1.0 - hr * hr), 1e-11) << hr;
  }
}

TEST(DamBreak, StokerShockSatisfiesRankineHugoniotAndLax) {
  for (const double hr : {0.01, 0.1, 0.5, 0.9}) {
    const DamBreak db{g, 1.0, hr, 2.0};
    const double t = 0.5, xs = db.x0 + db.shock_speed() * t;
    const auto l = db.at(xs - 1e-9, t), r = db.at(xs + 1e-9, t);
    const double s = db.shock_speed();
    // s [U] = [F] for mass and momentum
    EXPECT_NEAR(s * (l.h - r.h), l.h * l.u - r.h * r.u, 1e-12) << hr;
    EXPECT_NEAR(s * (l.h * l.u - r.h * r.u),
                (l.h * l.u * l.u + 0.5 * g * l.h * l.h) - (r.h * r.u * r.u + 0.5 * g * r.h * r.h), 1e-11)
        << hr;
    // Lax: the 2-characteristics run into the shock from both sides
    EXPECT_LT(r.u + std::sqrt(g * r.h), s);
    EXPECT_GT(l.u + std::sqrt(g * l.h), s);
    EXPECT_GT(l.h, hr);
    EXPECT_LT(l.h, 1.0);
  }
}

TEST(DamBreak, TheFanIsCenteredAndCarriesTheRiemannInvariant) {
  // Inside the rarefaction the 1-characteristic speed u - c equals x / t
  // and u + 2 c keeps its reservoir value; its head runs at -sqrt(g h_l);
  // Ritter's front runs at 2 sqrt(g h_l).
  for (const double hr : {0.0, 0.2}) {
    const DamBreak db{g, 2.0, hr, 0.0};
    const double t = 0.3, cl = std::sqrt(g * 2.0);
    for (double xi : {-0.9 * cl, -0.5 * cl, 0.0, 0.3 * cl}) {
      const auto s = db.at(xi * t, t);
      if (s.h == db.h_middle()) continue;  // past the fan's tail (Stoker)
      EXPECT_NEAR(s.u - std::sqrt(g * s.h), xi, 1e-12);
      EXPECT_NEAR(s.u + 2 * std::sqrt(g * s.h), 2 * cl, 1e-12);
    }
    EXPECT_EQ(db.at(-cl * t - 1e-9, t).h, 2.0);
    EXPECT_LT(db.at(-cl * t + 1e-6, t).h, 2.0);
  }
  const DamBreak ritter{g, 1.0, 0.0, 0.0};
  const double c = std::sqrt(g), t = 0.8;
  EXPECT_GT(ritter.at(2 * c * t - 1e-6, t).h, 0.0);
  EXPECT_EQ(ritter.at(2 * c * t + 1e-9, t).h, 0.0);
  EXPECT_NEAR(ritter.at(0.0, t).h, 4.0 / 9.0, 1e-15);  // the dam site: 4/9 h_l, u = 2/3 c
  EXPECT_NEAR(ritter.at(0.0, t).u, 2.0 / 3.0 * c, 1e-15);
}

TEST(DamBreak, StokerTendsToRitterAsTheBedDries) {
  // The L1 distance of the depths shrinks with h_right: the bore's height
  // h_m and the water ahead of it vanish, and its speed tends to Ritter's
  // front speed 2 sqrt(g h_l) (slowly: logarithmically in h_right).
  const DamBreak ritter{g, 1.0, 0.0, 0.0};
  const double t = 0.5;
  double prev = 1e9;
  for (const double hr : {1e-2, 1e-4, 1e-6, 1e-8}) {
    const DamBreak db{g, 1.0, hr, 0.0};
    double l1 = 0;
    const int m = 20000;
    for (int q = 0; q < m; ++q) {
      const double x = -3 + 6 * (q + 0.5) / m;
      l1 += std::abs(db.at(x, t).h - ritter.at(x, t).h) * 6.0 / m;
    }
    EXPECT_LT(l1, prev) << hr;
    prev = l1;
  }
  EXPECT_LT(prev, 1e-3);
}

}  // namespace
}  // namespace wavetank
