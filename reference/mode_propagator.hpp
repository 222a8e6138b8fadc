// Per-mode time evolution of  q'' + g q' + lambda q = 0  (g = gamma/m, lambda
// = omega^2 >= 0), docs/theory.md s.3. With a = g/2 and x = lambda - a^2:
//   q(t) = e^{-a t} [ q0 C + (v0 + a q0) S ]
//   v(t) = e^{-a t} [ v0 C - (a v0 + lambda q0) S ]
// where C = cos(sqrt(x) t), S = sin(sqrt(x) t)/sqrt(x) (under-damped, x > 0),
// C = cosh, S = sinh(sqrt(-x) t)/sqrt(-x) (over-damped), and the series
// C = 1 - x t^2/2 + ..., S = t (1 - x t^2/6 + ...) near critical damping and
// for omega = 0 (both limits are continuous in x).
// The paper's symplectic Euler (a = -lambda q - g v; v += a h; q += v h) is
// linear per mode: (q, v) <- M(h) (q, v) with
//   M(h) = [[1 - lambda h^2, h (1 - g h)], [-lambda h, 1 - g h]],
// so n steps are the matrix power M(h)^n (repeated squaring).
#pragma once
#include <array>
#include <cmath>

namespace wavetank {

// (A, B, C, D) with q(t) = A q0 + B v0, v(t) = C q0 + D v0.
struct ModeMap {
  double qq = 1, qv = 0, vq = 0, vv = 1;
  ModeMap then(const ModeMap& o) const {  // o applied after *this
    return {o.qq * qq + o.qv * vq, o.qq * qv + o.qv * vv, o.vq * qq + o.vv * vq, o.vq * qv + o.vv * vv};
  }
};

inline ModeMap exact_mode_map(double lambda, double g, double t) {
  const double a = 0.5 * g;
  const double x = lambda - a * a;
  double eC, eS;  // e^{-a t} C and e^{-a t} S
  const double z = x * t * t;
  if (std::abs(z) < 1e-3) {  // series to z^4: truncation < 1e-3^5/9! ~ 3e-21
    const double C = 1 - z / 2 * (1 - z / 12 * (1 - z / 30 * (1 - z / 56)));
    const double S = t * (1 - z / 6 * (1 - z / 20 * (1 - z / 42 * (1 - z / 72))));
    const double e = std::exp(-a * t);
    eC = e * C;
    eS = e * S;
  } else if (x > 0) {
    const double w = std::sqrt(x), e = std::exp(-a * t);
    eC = e * std::cos(w * t);
    eS = e * std::sin(w * t) / w;
  } else {  // over-damped: combine exponentials so large t cannot overflow
    const double mu = std::sqrt(-x);
    const double ep = std::exp((mu - a) * t), em = std::exp(-(mu + a) * t);
    eC = 0.5 * (ep + em);
    eS = 0.5 * (ep - em) / mu;
  }
  return {eC + a * eS, eS, -lambda * eS, eC - a * eS};
}

inline ModeMap scheme_step_map(double lambda, double g, double h) {
  const double d = 1 - g * h;
  return {1 - lambda * h * h, h * d, -lambda * h, d};
}

inline ModeMap power(ModeMap m, long n) {
  ModeMap r;
  while (n > 0) {
    if (n & 1) r = r.then(m);
    m = m.then(m);
    n >>= 1;
  }
  return r;
}

}  // namespace wavetank
