// The pieces of the shallow-water finite-volume scheme that act on one face
// or one cell, written once for the model's sweeps (models/shallow_water.cpp):
// slope limiters, the desingularised velocity, the numerical fluxes (HLL with
// dry-bed wave speeds, Rusanov) and the hydrostatic reconstruction of
// Audusse et al. (2004) at a face. Everything is per unit density; q = h u is
// the normal momentum, r = h v the tangential one (docs/theory.md s.12).
#pragma once
#include <algorithm>
#include <cmath>

namespace wavetank::swe {

enum class Limiter { first_order, minmod, mc };
enum class Flux { hll, rusanov };

template <class T>
T minmod(T a, T b) {
  if (a * b <= T(0)) return T(0);
  return std::abs(a) < std::abs(b) ? a : b;
}

// Limited slope (change across one cell) from the backward and forward
// differences: minmod, or the monotonised central limiter
// minmod(2 a, (a + b) / 2, 2 b); both are TVD and give 0 at an extremum.
template <class T>
T limited_slope(Limiter lim, T a, T b) {
  switch (lim) {
    case Limiter::first_order: return T(0);
    case Limiter::minmod: return minmod(a, b);
    case Limiter::mc: return minmod(minmod(T(2) * a, T(2) * b), T(0.5) * (a + b));
  }
  return T(0);
}

// u = q / h on wet cells, 0 where h <= tol (dry: the velocity of a
// vanishing column is not defined by its momentum).
template <class T>
T velocity(T h, T q, T tol) {
  return h > tol ? q / h : T(0);
}

// A face state: depth, normal and tangential velocity.
template <class T>
struct FaceState {
  T h, u, v;
};

// The numerical flux (mass, normal momentum, tangential momentum) through a
// face between states a (behind) and b (ahead), g the gravity.
template <class T>
void numerical_flux(Flux kind, T g, const FaceState<T>& a, const FaceState<T>& b, T* F) {
  const T ca = std::sqrt(g * a.h), cb = std::sqrt(g * b.h);
  const T qa = a.h * a.u, qb = b.h * b.u;
  const T Fa[3] = {qa, qa * a.u + T(0.5) * g * a.h * a.h, qa * a.v};
  const T Fb[3] = {qb, qb * b.u + T(0.5) * g * b.h * b.h, qb * b.v};
  const T Ua[3] = {a.h, qa, a.h * a.v}, Ub[3] = {b.h, qb, b.h * b.v};
  if (a.h <= T(0) && b.h <= T(0)) {
    F[0] = F[1] = F[2] = T(0);
    return;
  }
  if (kind == Flux::rusanov) {
    const T s = std::max(std::abs(a.u) + ca, std::abs(b.u) + cb);
    for (int c = 0; c < 3; ++c) F[c] = T(0.5) * (Fa[c] + Fb[c]) - T(0.5) * s * (Ub[c] - Ua[c]);
    return;
  }
  // HLL; next to a dry state the wet side's rarefaction reaches u -+ 2 c
  // (the dry front speed), Toro, "Shock-capturing methods for free-surface
  // shallow flows" (2001), s.10.
  T sa, sb;
  if (b.h <= T(0)) {
    sa = a.u - ca;
    sb = a.u + T(2) * ca;
  } else if (a.h <= T(0)) {
    sa = b.u - T(2) * cb;
    sb = b.u + cb;
  } else {
    sa = std::min(a.u - ca, b.u - cb);
    sb = std::max(a.u + ca, b.u + cb);
  }
  if (sa >= T(0)) {
    for (int c = 0; c < 3; ++c) F[c] = Fa[c];
  } else if (sb <= T(0)) {
    for (int c = 0; c < 3; ++c) F[c] = Fb[c];
  } else {
    const T w = T(1) / (sb - sa);
    for (int c = 0; c < 3; ++c) F[c] = (sb * Fa[c] - sa * Fb[c] + sa * sb * (Ub[c] - Ua[c])) * w;
  }
}

// The face's contribution with the hydrostatic reconstruction: from face
// states with surface eta_a, eta_b and bottoms b_a, b_b, the depths are
// re-formed over the higher bottom b* = max(b_a, b_b),
// h*_a = max(0, eta_a - b*), h*_b = max(0, eta_b - b*), the flux is taken
// between the * states, and each side adds the pressure of the difference,
// g/2 (h^2 - h*^2), so that a lake at rest (eta_a = eta_b, u = 0) balances
// the cells' own bottom-slope source exactly. out_a: what leaves the cell
// behind, in_b: what enters the cell ahead (they differ only in the normal
// momentum).
template <class T>
void hydrostatic_face(Flux kind, T g, const FaceState<T>& a, T eta_a, const FaceState<T>& b, T eta_b, T* out_a,
                      T* in_b) {
  const T bstar = std::max(eta_a - a.h, eta_b - b.h);
  const FaceState<T> as{std::max(T(0), eta_a - bstar), a.u, a.v};
  const FaceState<T> bs{std::max(T(0), eta_b - bstar), b.u, b.v};
  T F[3];
  numerical_flux(kind, g, as, bs, F);
  out_a[0] = in_b[0] = F[0];
  out_a[2] = in_b[2] = F[2];
  out_a[1] = F[1] + T(0.5) * g * (a.h * a.h - as.h * as.h);
  in_b[1] = F[1] + T(0.5) * g * (b.h * b.h - bs.h * bs.h);
}

}  // namespace wavetank::swe
