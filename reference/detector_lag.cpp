#include "reference/detector_lag.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "models/aligned.hpp"
#include "reference/stability_bound.hpp"
#include "run/driver.hpp"
#include "run/modified_energy.hpp"

namespace wavetank {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A mode's plain and modified energies at (q, p = dt v): H = (M/2)(v^2 +
// omega^2 q^2) and H~ = H + (dt/2) v f with f = -M omega^2 q (the mode's
// force), as run/modified_energy.hpp evaluates them on the lattice.
struct ModeEnergy {
  double plain, modified;
};
ModeEnergy mode_energy(double q, double p, double mass, double omega2, double dt) {
  const double v = p / dt;
  const double h = 0.5 * mass * (v * v + omega2 * q * q);
  return {h, h - 0.5 * dt * v * mass * omega2 * q};
}

// steps for an energy e0 growing by r2 a step to reach `target`
double steps_to(double e0, double r2, double target) {
  if (e0 >= target) return 0;
  if (e0 <= 0 || r2 <= 1) return kInf;
  return std::log(target / e0) / std::log(r2);
}

}  // namespace

ModeGrowth symplectic_euler_mode_growth(double omega2, double g, double dt) {
  const double th2 = omega2 * dt * dt, beta = g * dt;
  const double tr = 2 - beta - th2, det = 1 - beta;
  const double disc = tr * tr - 4 * det;
  ModeGrowth out;
  if (disc < 0) {  // a complex pair: both of modulus sqrt(det)
    out.radius = out.lambda = std::sqrt(det);
    return out;
  }
  out.real_roots = true;
  // the root of larger modulus: on the side of the trace's sign
  out.lambda = tr < 0 ? 0.5 * (tr - std::sqrt(disc)) : 0.5 * (tr + std::sqrt(disc));
  out.radius = std::abs(out.lambda);
  // from the map's second row, -theta^2 q + (1 - beta - lambda) p = 0
  out.eq = 1 - beta - out.lambda;
  out.ep = th2;
  return out;
}

TopModeStart top_mode_start(const SecondOrderModel<double>& m, const double* y) {
  const std::size_t nd = m.ndof(), n = m.nodes();
  for (std::size_t d = 0; d < nd; ++d)  // before the dense solve
    if (y[d] != 0) throw std::invalid_argument("top_mode_start: the start must be a velocity (x = 0)");
  TopModeStart s;
  s.u = top_rest_mode(m, &s.omega2);
  for (std::size_t d = 0; d < nd; ++d) {
    s.mass += s.u[d] * s.u[d] * m.node_mass(static_cast<int>(d % n));
    s.q0 += s.u[d] * y[d];
    s.v0 += s.u[d] * y[nd + d];
  }
  const AlignedVector<double> zero(m.state_size(), 0.0);
  // the driver's reference (run/driver.cpp): H~ of the motion right after the
  // disturbances, which at x = 0 (the rest state, f = 0) is H's
  s.e_ref = m.energy(y).total() - m.energy(zero.data()).total();
  return s;
}

TripPrediction predict_trip(const TopModeStart& s, double g, double dt, long every, long horizon) {
  TripPrediction t;
  t.growth = symplectic_euler_mode_growth(s.omega2, g, dt);
  t.steps_modified = t.steps_plain = kInf;
  if (!t.growth.real_roots || t.growth.radius <= 1 || s.e_ref <= 0) return t;
  // the start (q0, p0) on the two eigenvectors: a_g e_g + a_d e_d
  const ModeGrowth& gr = t.growth;
  const double th2 = s.omega2 * dt * dt, beta = g * dt;
  const double lam_d = (1 - beta) / gr.lambda;  // det / lambda
  const double dq = 1 - beta - lam_d, dp = th2;
  const double q0 = s.q0, p0 = dt * s.v0;
  const double den = gr.eq * dp - gr.ep * dq;
  if (den == 0) return t;
  const double ag = (q0 * dp - p0 * dq) / den;
  const ModeEnergy eg = mode_energy(ag * gr.eq, ag * gr.ep, s.mass, s.omega2, dt);
  t.share_modified = eg.modified / s.e_ref;
  t.share_plain = eg.plain / s.e_ref;
  const double r2 = gr.radius * gr.radius;
  t.steps_modified = steps_to(eg.modified, r2, detector::kGrowth * s.e_ref);
  t.steps_plain = steps_to(eg.plain, r2, detector::kPlainGrowth * s.e_ref);
  t.by_modified = t.steps_modified <= t.steps_plain;
  const double n = std::min(t.steps_modified, t.steps_plain);
  if (std::isfinite(n)) {
    // the detector looks only at recording events, the first at `every`
    const long k = std::max(1L, static_cast<long>(std::ceil(n / static_cast<double>(every) - 1e-12)));
    if (k * every <= horizon) t.trip_step = k * every;
  }
  return t;
}

double predicted_trip_dt(const TopModeStart& s, double g, long every, long horizon, double rel, double span) {
  double lo = symplectic_euler_dt_bound(s.omega2, g), hi = lo * (1 + span);
  if (predict_trip(s, g, hi, every, horizon).trip_step < 0) return NAN;
  while (hi / lo - 1 > rel) {
    const double mid = std::sqrt(lo * hi);
    (predict_trip(s, g, mid, every, horizon).trip_step < 0 ? lo : hi) = mid;
  }
  return hi;
}

ModalStart modal_start(const SecondOrderModel<double>& m, const double* y) {
  const std::size_t nd = m.ndof(), n = m.nodes();
  ModalStart s;
  s.mass = m.node_mass(0);
  for (std::size_t d = 0; d < nd; ++d) {
    if (y[d] != 0) throw std::invalid_argument("modal_start: the start must be a velocity (x = 0)");
    // rest_operator's symmetrisation is exact only for equal masses: there
    // the modes are orthogonal and the energies add mode by mode
    if (m.is_free(d) && m.node_mass(static_cast<int>(d % n)) != s.mass)
      throw std::invalid_argument("modal_start: the lattice's node masses differ (half-cell edges)");
  }
  const Eigen::MatrixXd A(rest_operator(m));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
  Eigen::VectorXd v(A.rows());
  Eigen::Index r = 0;
  for (std::size_t d = 0; d < nd; ++d)
    if (m.is_free(d)) v(r++) = y[nd + d];
  const Eigen::VectorXd c = es.eigenvectors().transpose() * v;
  s.omega2.assign(es.eigenvalues().data(), es.eigenvalues().data() + A.rows());
  s.v0.assign(c.data(), c.data() + A.rows());
  s.q0.assign(s.omega2.size(), 0.0);
  const AlignedVector<double> zero(m.state_size(), 0.0);
  s.e_ref = m.energy(y).total() - m.energy(zero.data()).total();
  return s;
}

long predict_trip_modes(const ModalStart& s, double g, double dt, long every, long horizon) {
  const std::size_t nm = s.omega2.size();
  const double beta = g * dt;
  // each mode's map to the power `every` (by squaring), then its state at
  // every recording step
  struct M2 {
    double a, b, c, d;
    M2 operator*(const M2& o) const {
      return {a * o.a + b * o.c, a * o.b + b * o.d, c * o.a + d * o.c, c * o.b + d * o.d};
    }
  };
  std::vector<M2> pw(nm);
  std::vector<double> q(s.q0), p(nm);
  for (std::size_t k = 0; k < nm; ++k) {
    const double th2 = s.omega2[k] * dt * dt;
    M2 base{1 - th2, 1 - beta, -th2, 1 - beta}, acc{1, 0, 0, 1};
    for (long e = every; e > 0; e >>= 1, base = base * base)
      if (e & 1) acc = acc * base;
    pw[k] = acc;
    p[k] = dt * s.v0[k];
  }
  for (long step = every; step <= horizon; step += every) {
    double h = 0, hm = 0;
    for (std::size_t k = 0; k < nm; ++k) {
      const double qn = pw[k].a * q[k] + pw[k].b * p[k], pn = pw[k].c * q[k] + pw[k].d * p[k];
      q[k] = qn, p[k] = pn;
      const ModeEnergy e = mode_energy(qn, pn, s.mass, s.omega2[k], dt);
      h += e.plain, hm += e.modified;
    }
    if (!std::isfinite(h) || hm > detector::kGrowth * s.e_ref || h > detector::kPlainGrowth * s.e_ref) return step;
  }
  return -1;
}

double predicted_trip_dt_modes(const ModalStart& s, double g, long every, long horizon, double rel, double span) {
  double lo = symplectic_euler_dt_bound(s.omega2.back(), g), hi = lo * (1 + span);
  if (predict_trip_modes(s, g, hi, every, horizon) < 0) return NAN;
  while (hi / lo - 1 > rel) {
    const double mid = std::sqrt(lo * hi);
    (predict_trip_modes(s, g, mid, every, horizon) < 0 ? lo : hi) = mid;
  }
  return hi;
}

double top_mode_secant_shift(const SecondOrderModel<double>& m, const TopModeStart& s, double a) {
  const std::size_t nd = m.ndof();
  AlignedVector<double> x(nd), fp(nd), fm(nd);
  for (std::size_t d = 0; d < nd; ++d) x[d] = a * s.u[d];
  m.spring_forces(x.data(), fp.data());
  for (std::size_t d = 0; d < nd; ++d) x[d] = -a * s.u[d];
  m.spring_forces(x.data(), fm.data());
  double w = 0;
  for (std::size_t d = 0; d < nd; ++d) w -= s.u[d] * (fp[d] - fm[d]);
  return w / (2 * a * s.mass) / s.omega2 - 1;
}

double trip_amplitude(const TopModeStart& s, const TripPrediction& t, double dt) {
  const ModeEnergy e = mode_energy(t.growth.eq, t.growth.ep, s.mass, s.omega2, dt);
  const double per = t.by_modified ? e.modified : e.plain;
  const double target = (t.by_modified ? detector::kGrowth : detector::kPlainGrowth) * s.e_ref;
  // the growing eigenvector alternates between q = +-eq (after a step) and
  // its partner; its largest displacement along u is |eq| per unit
  return per > 0 ? std::abs(t.growth.eq) * std::sqrt(target / per) : NAN;
}

}  // namespace wavetank
