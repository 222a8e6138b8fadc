// How far past symplectic Euler's stability limit a step still looks stable
// to the driver's instability detector (docs/theory.md s.4, "How far past the
// limit a step still looks stable"). Past the limit only the top mode grows;
// the detector stops a run at the first recording event where the modified
// motion energy exceeds detector::kGrowth times its reference (the motion
// energy right after the disturbances) or the plain one detector::kPlainGrowth
// times it (run/driver.hpp). So a trial of N steps trips only if the top mode,
// from its share of the start, reaches that factor within N steps: the
// stability experiment's bracket sits above the bound by this horizon lag.
// Predicted here for the linear lattice from the dense eigen-solve of the
// rest operator: the top mode's 2 x 2 step map (damping applied as the code
// does: v += dt (f - gamma v) / m, then x += dt v) grows by its spectral
// radius |lambda| a step, and the trip step follows in closed form from the
// start's share in the growing eigenvector and the detector's factors; every
// mode stepped by its own map gives the exact linear answer. What the
// lattice's nonlinearity can change is bounded by the top mode's secant
// stiffness at the amplitude it reaches at the trip.
#pragma once
#include <vector>

#include "models/second_order_model.hpp"

namespace wavetank {

// One mode of frequency omega (omega2 = omega^2) under symplectic Euler with
// the damping rate g = gamma / m, on (q, p = dt v) with v the velocity that
// reached q: q' = (1 - theta^2) q + (1 - beta) p, p' = -theta^2 q + (1 - beta) p
// (theta = omega dt, beta = g dt). Its eigenvalue of largest modulus and that
// eigenvalue's eigenvector.
struct ModeGrowth {
  double lambda = 0;  // real when real_roots; else the modulus of the complex pair
  double radius = 0;  // |lambda|: the growth of the mode's amplitude per step
  bool real_roots = false;
  double eq = 0, ep = 0;  // eigenvector (q, p) of lambda (real roots only)
};
ModeGrowth symplectic_euler_mode_growth(double omega2, double g, double dt);

// The top mode of a lattice and its content right after the disturbances.
struct TopModeStart {
  std::vector<double> u;  // the top rest mode (reference/stability_bound.hpp), norm 1 on the free components
  double omega2 = 0;      // its eigenvalue, omega_max^2
  double mass = 0;        // sum u_d^2 m_d: the mode's mass (m for uniform nodes)
  double q0 = 0, v0 = 0;  // u . x and u . v of the start
  double e_ref = 0;       // the detector's reference: the start's motion energy (x = 0 there: H~ = H)
};
// y: the state right after the disturbances ([x; v], model.state_size()), a
// velocity start (x = 0, as the noise and kick disturbances give: there H~ =
// H for every dt); a start with x != 0 is refused (std::invalid_argument).
TopModeStart top_mode_start(const SecondOrderModel<double>& m, const double* y);

// The linear prediction of the detector on the top mode alone at step dt:
// the start decomposed on the map's eigenvectors, the growing part's
// modified and plain energies grow by lambda^2 a step, the trip is at the
// first recording step (a multiple of `every`) at or after the step where
// either reaches its factor.
struct TripPrediction {
  ModeGrowth growth;
  double share_modified = 0;  // the growing part's H~ at step 0 over e_ref
  double share_plain = 0;     // its H at step 0 over e_ref
  double steps_modified = 0;  // steps until kGrowth on H~ (infinite: never)
  double steps_plain = 0;     // steps until kPlainGrowth on H
  long trip_step = -1;        // the predicted trip (a multiple of every), -1: not within horizon
  bool by_modified = false;   // which bound trips first
};
TripPrediction predict_trip(const TopModeStart& s, double g, double dt, long every, long horizon);

// The smallest dt in (bound, bound (1 + span)] at which predict_trip trips
// within horizon, to relative precision rel (bisection; the trip step only
// falls as dt grows): the linear prediction of a bracket's stable end.
double predicted_trip_dt(const TopModeStart& s, double g, long every, long horizon, double rel, double span = 0.1);

// Every mode of the lattice linearised at rest (the dense eigen-solve of
// rest_operator) with the start's content: the exact linear answer, where
// predict_trip keeps the top mode alone. Near the top several modes are past
// their own limit too (their frequencies lie within the margin of omega_max),
// so together they reach the factor a little sooner than the top one alone.
struct ModalStart {
  std::vector<double> omega2, q0, v0;  // per mode, ascending omega2
  double mass = 0;                     // the node mass (uniform masses only: refused otherwise)
  double e_ref = 0;                    // as TopModeStart's
};
ModalStart modal_start(const SecondOrderModel<double>& m, const double* y);
// The first recording step (multiple of every, <= horizon) at which the sum
// over the modes of H~ (or of H) passes the detector's factor, every mode
// stepped by its exact 2 x 2 map; -1: none within horizon.
long predict_trip_modes(const ModalStart& s, double g, double dt, long every, long horizon);
// predicted_trip_dt's bracket end from predict_trip_modes.
double predicted_trip_dt_modes(const ModalStart& s, double g, long every, long horizon, double rel, double span = 0.1);

// The relative change of the top mode's secant stiffness at amplitude a:
// -u . (f(a u) - f(-a u)) / (2 a mass omega2) - 1 (the lattice's nonlinearity
// along the mode, even part: the growing mode alternates sign every step).
double top_mode_secant_shift(const SecondOrderModel<double>& m, const TopModeStart& s, double a);
// The top mode's amplitude (along u) when its growing part reaches the
// detector's factor, from a prediction at dt.
double trip_amplitude(const TopModeStart& s, const TripPrediction& t, double dt);
// How far the limit moves, relative in dt, when the top mode's stiffness
// changes by the relative sigma: from omega^2 dt^2 + 2 g dt = 4 at the limit,
// d dt / dt = -sigma theta^2 / (2 (theta^2 + beta)).
inline double limit_shift(double sigma, double omega2, double g, double dt) {
  const double th2 = omega2 * dt * dt, beta = g * dt;
  return -sigma * th2 / (2 * (th2 + beta));
}

}  // namespace wavetank
