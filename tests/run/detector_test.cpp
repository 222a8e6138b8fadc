// The driver's instability detector near symplectic Euler's stability limit,
// on a scene whose limit is known exactly: the pre-tensioned (s < 1),
// undamped lattice at tiny amplitude (linear to far below the margin tested),
// whose omega_max comes from the dense eigen-solve of reference/stability_bound
// and whose limit is then dt = 2 / omega_max. The start is the top mode itself
// as a velocity: the worst case for a bound on the plain energy, which that
// mode swings up to 1 / (1 - omega dt / 2) times its start (about 1000 at 0.999
// of the limit), while the modified energy stays put (run/modified_energy.hpp).
// A long run at 0.999 of the limit must complete; at 1.01 the detector (not an
// overflow) must stop it.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cmath>

#include "integrators/registry.hpp"
#include "reference/stability_bound.hpp"
#include "run/driver.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

const char* kScene =
    "[grid]\nnx = 10\nny = 9\n[model]\ngamma = 0.0\ns = 0.9\n[record]\nsnapshots = []\n";

// The top mode of -d a / d x at rest on the free components (the operator
// omega_max_squared solves), as a full-length displacement vector, norm 1.
std::vector<double> top_mode(const SecondOrderModel<double>& m, double& omega2) { return top_rest_mode(m, &omega2); }

struct NearLimit {
  RunReport rep;
  double plain_swing = 0;     // max (E - E_rest) / E_start over the run
  double modified_drift = 0;  // max |E~ - E~_start| / E~_start (motion parts)
};

// `steps` steps of `integ` at `factor` x the exact limit from the top mode as
// a velocity of norm `amp`; the detector runs at every series row.
NearLimit run_near_limit(const std::string& integ, double factor, long steps, double amp = 1e-4) {
  Scene sc = test::scene_from(kScene);
  auto model = make_second_order_model<double>(sc);
  double w2 = 0;
  const std::vector<double> u = top_mode(*model, w2);
  EXPECT_NEAR(w2, omega_max_squared(*model), 1e-12 * w2);  // the same operator as the bound
  const double dt = factor * symplectic_euler_dt_bound(w2, 0.0);
  sc.time.integrator = integ;
  sc.time.dt = dt;
  sc.time.t_end = dt * steps;
  sc.record.series_dt = 5 * dt;
  const std::size_t nd = model->ndof();
  const AlignedVector<double> zero(2 * nd, 0.0);
  const double e_rest = model->energy(zero.data()).total();
  NearLimit out;
  double e0 = NAN, em0 = NAN;
  CallbackObserver<double> obs([&](const Sample<double>& s) {
    const double e = s.energy.total() - e_rest, em = s.modified_energy - e_rest;  // v = 0 at rest: E~ = E
    if (std::isnan(e0)) e0 = e, em0 = em;
    out.plain_swing = std::max(out.plain_swing, e / e0);
    if (!std::isnan(em)) out.modified_drift = std::max(out.modified_drift, std::abs(em / em0 - 1));
    return true;
  });
  auto in = make_integrator<double>(integ);
  Driver<double> d(sc, *model, *in, &obs);
  for (std::size_t k = 0; k < nd; ++k) d.state()[nd + k] = amp * u[k];
  out.rep = d.run();
  return out;
}

TEST(Detector, TopModeJustBelowTheLimitIsNotFlagged) {
  for (const std::string integ : {"symplectic_euler", "symplectic_euler_fused", "velocity_verlet"}) {
    const long steps = 20000;  // ~ 700 beats of the top mode's slow envelope
    const NearLimit r = run_near_limit(integ, 0.999, steps);
    EXPECT_EQ(r.rep.status, RunStatus::completed) << integ << ": " << r.rep.message;
    EXPECT_EQ(r.rep.steps, steps) << integ;
    // the plain energy's swing is what the old bound (100 x the start) would
    // have flagged: this start is a test of the detector, not a quiet run
    EXPECT_GT(r.plain_swing, 100.0) << integ;
    // the modified energy is an exact invariant of the linear map; what is
    // left is the lattice's nonlinearity at this amplitude (relative strain
    // ~ 1e-4: O(1e-4) in the energy) and round-off on a motion energy ~1e-9
    // of the stored pre-tension energy
    EXPECT_LT(r.modified_drift, 1e-3) << integ;
  }
}

TEST(Detector, TopModeJustAboveTheLimitIsFlaggedByTheDetector) {
  for (const std::string integ : {"symplectic_euler", "symplectic_euler_fused", "velocity_verlet"}) {
    const NearLimit r = run_near_limit(integ, 1.01, 20000);
    EXPECT_EQ(r.rep.status, RunStatus::unstable) << integ;
    // caught by the plain-energy bound while the modified energy is constant,
    // long before an overflow (the mode grows ~ 1.3 x a step at 1.01)
    EXPECT_NE(r.rep.message.find("past the stability limit"), std::string::npos) << integ << ": " << r.rep.message;
    EXPECT_LT(r.rep.steps, 1000) << integ;
  }
}

TEST(Detector, ModifiedEnergyIsInTheSeriesOfSymplecticMethodsOnly) {
  Scene sc = test::scene_from(std::string(kScene) + "[[disturbance]]\ncenter = [4.5, 4.0]\namplitude = 0.05\n");
  sc.time.t_end = 4.0;
  for (const std::string integ : {"symplectic_euler", "velocity_verlet", "rk4"}) {
    sc.time.integrator = integ;
    auto model = make_second_order_model<double>(sc);
    auto in = make_integrator<double>(integ);
    long rows = 0, with = 0;
    CallbackObserver<double> obs([&](const Sample<double>& s) {
      ++rows;
      with += !std::isnan(s.modified_energy);
      return true;
    });
    const RunReport rep = run_observed<double>(sc, *model, *in, integrator_config(sc), &obs);
    EXPECT_EQ(rep.status, RunStatus::completed) << integ;
    EXPECT_GT(rows, 2);
    EXPECT_EQ(with, integ == "rk4" ? 0 : rows) << integ;
  }
}

}  // namespace
}  // namespace wavetank
