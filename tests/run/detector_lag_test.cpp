// The detector's trip step just past symplectic Euler's limit on a small
// damped lattice, against its prediction (reference/detector_lag.hpp,
// docs/theory.md s.4). Pre-tensioned (s < 1) so that every mode, the vertical
// ones included, has a restoring force and the lattice is linear at the tiny
// amplitudes used: the prediction is then exact but for where the crossing of
// the detector's factor falls between two recording events. A wrong growth
// rate (the undamped |lambda| - 1 ~ sqrt(eps) instead of the damped ~ eps /
// beta), a wrong share of the start in the growing eigenvector, or a detector
// that used other factors or bounds moves the trip by many steps.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/registry.hpp"
#include "reference/detector_lag.hpp"
#include "reference/stability_bound.hpp"
#include "run/driver.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

std::string with_gamma(double gamma) {
  return "[grid]\nnx = 10\nny = 9\n[model]\ns = 0.9\ngamma = " + std::to_string(gamma) + "\n[record]\nsnapshots = []\n";
}

TEST(DetectorLag, ModeGrowthIsOneExactlyAtTheBound) {
  const double w2 = 13.7, g = 0.5;
  const double bound = symplectic_euler_dt_bound(w2, g);
  EXPECT_NEAR(symplectic_euler_mode_growth(w2, g, bound).radius, 1.0, 1e-9);
  // inside: a complex pair of modulus sqrt(1 - beta), or real roots inside
  EXPECT_LT(symplectic_euler_mode_growth(w2, g, bound * (1 - 1e-6)).radius, 1.0);
  const ModeGrowth past = symplectic_euler_mode_growth(w2, g, bound * (1 + 1e-3));
  ASSERT_TRUE(past.real_roots);
  EXPECT_GT(past.radius, 1.0);
  EXPECT_LT(past.lambda, -1.0);  // the top mode alternates sign every step
  // (eq, ep) is the map's eigenvector: one step of v += dt (f - gamma v)/m,
  // x += dt v on it multiplies it by lambda
  const double dt = bound * (1 + 1e-3), th2 = w2 * dt * dt, beta = g * dt;
  const double p1 = (1 - beta) * past.ep - th2 * past.eq, q1 = past.eq + p1;
  EXPECT_NEAR(q1, past.lambda * past.eq, 1e-12 * std::abs(past.eq));
  EXPECT_NEAR(p1, past.lambda * past.ep, 1e-12 * std::abs(past.ep));
  // damped, the growth near the bound is ~ eps / beta a step, far slower than
  // the undamped ~ sqrt(eps): the lag the experiment measures
  EXPECT_LT(past.radius - 1, 0.5 * symplectic_euler_mode_growth(w2, 0.0, symplectic_euler_dt_bound(w2, 0.0) *
                                                                          (1 + 1e-3)).radius - 0.5);
}

struct Trip {
  RunReport rep;
  TripPrediction top;
  long modes = -1;
};

// `integ` at factor x the damped bound from the start `vel` (x = 0) for up to
// `steps` steps, the detector looking every `every` steps.
template <class Start>
Trip run_past(const std::string& toml, const std::string& integ, double factor, long steps, long every, Start vel) {
  Scene sc = test::scene_from(toml);
  auto model = make_second_order_model<double>(sc);
  const std::size_t nd = model->ndof();
  AlignedVector<double> y(model->state_size(), 0.0);
  vel(*model, y);
  const TopModeStart top = top_mode_start(*model, y.data());
  const double g = sc.params.gamma / sc.params.m;
  const double dt = factor * symplectic_euler_dt_bound(top.omega2, g);
  sc.time.integrator = integ;
  sc.time.dt = dt;
  sc.time.t_end = dt * steps;
  sc.record.series_dt = every * dt;
  Trip out;
  out.top = predict_trip(top, g, dt, every, steps);
  out.modes = predict_trip_modes(modal_start(*model, y.data()), g, dt, every, steps);
  auto in = make_integrator<double>(integ);
  Driver<double> d(sc, *model, *in, nullptr);
  for (std::size_t k = 0; k < 2 * nd; ++k) d.state()[k] = y[k];
  out.rep = d.run();
  return out;
}

// The top mode as a velocity: the closed form holds the whole start's share,
// so its trip step is the detector's to the step (the decaying eigenvector's
// part is below 1e-6 of the growing one's energy within a few steps).
TEST(DetectorLag, TopModeStartTripsAtThePredictedStep) {
  auto top_start = [](const SecondOrderModel<double>& m, AlignedVector<double>& y) {
    const std::vector<double> u = top_rest_mode(m);
    for (std::size_t k = 0; k < m.ndof(); ++k) y[m.ndof() + k] = 1e-4 * u[k];
  };
  for (const std::string integ : {"symplectic_euler", "symplectic_euler_fused"})
    for (const double f : {1.0005, 1.002, 1.01, 1.05}) {
      const Trip r = run_past(with_gamma(2.0), integ, f, 20000, 1, top_start);
      ASSERT_EQ(r.rep.status, RunStatus::unstable) << integ << " at " << f;
      ASSERT_GT(r.top.trip_step, 0) << integ << " at " << f;
      // with damping the modified energy's bound trips, as predicted
      EXPECT_TRUE(r.top.by_modified) << f;
      EXPECT_NE(r.rep.message.find("modified energy"), std::string::npos) << r.rep.message;
      // the crossing lies between two steps: the recorded one is within 1
      EXPECT_LE(std::abs(r.rep.steps - r.top.trip_step), 1) << integ << " at " << f << ": predicted "
                                                             << r.top.trip_step << ", tripped " << r.rep.message;
      EXPECT_LE(std::abs(r.rep.steps - r.modes), 1) << integ << " at " << f;
    }
  // undamped the growing mode's modified energy is zero: the plain bound
  // trips, after about ln(1e6 / share) / (2 ln |lambda|) steps
  const Trip u = run_past(with_gamma(0.0), "symplectic_euler", 1.01, 20000, 1, top_start);
  ASSERT_EQ(u.rep.status, RunStatus::unstable);
  EXPECT_FALSE(u.top.by_modified);
  EXPECT_NE(u.rep.message.find("past the stability limit"), std::string::npos) << u.rep.message;
  EXPECT_LE(std::abs(u.rep.steps - u.top.trip_step), 1) << "predicted " << u.top.trip_step << ": " << u.rep.message;
}

// Seeded noise on every velocity component: every mode stepped by its exact
// map predicts the trip to the recording event, and so does the top mode
// alone (the closed form of the explanation): on this small lattice the next
// modes lie far enough below the top that they are inside their own limits
// at these steps and decay, and the stable modes' modified energy (at most
// the start's) is within 1% of the factor 100, a fraction of a step.
TEST(DetectorLag, NoiseStartTripsWhereTheModesPredict) {
  auto noise = [](const SecondOrderModel<double>& m, AlignedVector<double>& y) {
    const AlignedVector<double> r = test::random_vector<double>(m.ndof(), 1e-4, 7);
    for (std::size_t k = 0; k < m.ndof(); ++k) y[m.ndof() + k] = m.is_free(k) ? r[k] : 0.0;
  };
  const long every = 10;
  for (const double gamma : {0.5, 2.0, 8.0})
    for (const double f : {1.0005, 1.002, 1.01}) {
      const Trip r = run_past(with_gamma(gamma), "symplectic_euler", f, 20000, every, noise);
      ASSERT_EQ(r.rep.status, RunStatus::unstable) << gamma << " at " << f;
      EXPECT_LE(std::abs(r.rep.steps - r.modes), every) << gamma << " at " << f << ": modes predict " << r.modes
                                                         << ", " << r.rep.message;
      EXPECT_LE(std::abs(r.rep.steps - r.top.trip_step), every) << gamma << " at " << f << ": the top mode predicts "
                                                                 << r.top.trip_step;
    }
}

TEST(DetectorLag, AStartWithADisplacementIsRefused) {
  Scene sc = test::scene_from(with_gamma(2.0));
  auto model = make_second_order_model<double>(sc);
  AlignedVector<double> y(model->state_size(), 0.0);
  y[0] = 1e-3;
  EXPECT_THROW(top_mode_start(*model, y.data()), std::invalid_argument);
  EXPECT_THROW(modal_start(*model, y.data()), std::invalid_argument);
}

}  // namespace
}  // namespace wavetank
