// The shallow-water model's sweep: one line of cells (a row for the x faces,
// a column for the y faces) from the state to its contribution to y' -- the
// reconstruction, the ghost states of the edges, the faces' hydrostatic
// fluxes and the cells' bottom source, with the formulas of
// models/shallow_water_flux.hpp. The clear scalar code every path runs.
#include <algorithm>
#include <cmath>

#include "models/grid.hpp"
#include "models/shallow_water.hpp"

namespace wavetank {

// One line of cells (a row for along_x, else a column) as the sweep sees it:
// normal velocity u along the line, tangential v.
template <class T>
struct ShallowWaterModel<T>::Line {
  std::vector<T> eta, h, u, v, seta, sh, su, sv, dm, dq, dr;
  void resize(std::size_t n) {
    for (auto* a : {&eta, &h, &u, &v, &seta, &sh, &su, &sv, &dm, &dq, &dr}) a->assign(n, T(0));
  }
};

// The ghost cell of a wave-maker edge at row/column q: the prescribed
// surface over the edge cell's bottom and the linear progressive wave's
// velocity eta sqrt(g / d), inward along the wave's direction.
template <class T>
void ShallowWaterModel<T>::ghost(double t, int side, int q, T& eta, T& h, T& un, T& ut) const {
  const Wavemaker& w = this->wavemakers_[static_cast<std::size_t>(wavemaker_of_[static_cast<std::size_t>(side)])];
  const std::size_t k = static_cast<std::size_t>(w.nodes()[static_cast<std::size_t>(q)]);
  const double e = std::max(w.eta(t, static_cast<std::size_t>(q)), b_[k]);
  const double d = still_[k] - b_[k];  // still depth of the edge cell
  const double U = d > 0 ? w.eta(t, static_cast<std::size_t>(q)) * std::sqrt(g_ / d) : 0.0;
  const double th = w.spec().angle_deg * 3.141592653589793 / 180;
  const double inward = (side == static_cast<int>(Side::west) || side == static_cast<int>(Side::south)) ? 1.0 : -1.0;
  eta = static_cast<T>(e);
  h = static_cast<T>(e - b_[k]);
  un = static_cast<T>(inward * U * std::cos(th));
  ut = static_cast<T>(U * std::sin(th));
}

template <class T>
void ShallowWaterModel<T>::sweep(double t, const T* y, T* ydot, bool along_x, int line) const {
  const ModelParams& p = this->params_;
  const std::size_t n = this->nodes();
  const int L = along_x ? p.nx : p.ny;
  const std::size_t stride = along_x ? 1 : static_cast<std::size_t>(p.nx);
  const std::size_t start = along_x ? static_cast<std::size_t>(line) * p.nx : static_cast<std::size_t>(line);
  const T* qn = y + (along_x ? n : 2 * n);
  const T* qt = y + (along_x ? 2 * n : n);
  const int lo_side = static_cast<int>(along_x ? Side::west : Side::south);
  const int hi_side = static_cast<int>(along_x ? Side::east : Side::north);
  auto end_kind = [&](int side) {
    if (p.edges[static_cast<std::size_t>(side)] == EdgeKind::periodic) return End::periodic;
    return wavemaker_of_[static_cast<std::size_t>(side)] >= 0 ? End::ghost : End::wall;
  };
  const End lo = end_kind(lo_side), hi = end_kind(hi_side);
  const T tol = static_cast<T>(tol_), g = static_cast<T>(g_), half = T(0.5);
  const std::uint8_t* W = wall_.empty() ? nullptr : wall_.data();
  auto wall_cell = [&](int c) { return W && W[start + c * stride] != 0; };

  thread_local Line ln;
  ln.resize(static_cast<std::size_t>(L));
  for (int c = 0; c < L; ++c) {
    const std::size_t k = start + c * stride;
    const T b = static_cast<T>(b_[k]);
    const T h = std::max(y[k] - b, T(0));
    ln.h[c] = h;
    ln.eta[c] = b + h;
    ln.u[c] = swe::velocity(h, qn[k], tol);
    ln.v[c] = swe::velocity(h, qt[k], tol);
  }
  // ghost states (eta, h, u, v) beyond each end
  T ge[2], gh[2], gu[2], gv[2];
  for (int e = 0; e < 2; ++e) {
    const End kind = e == 0 ? lo : hi;
    const int c = e == 0 ? 0 : L - 1, other = e == 0 ? L - 1 : 0;
    if (kind == End::periodic) {
      ge[e] = ln.eta[other]; gh[e] = ln.h[other]; gu[e] = ln.u[other]; gv[e] = ln.v[other];
    } else if (kind == End::wall) {
      ge[e] = ln.eta[c]; gh[e] = ln.h[c]; gu[e] = -ln.u[c]; gv[e] = ln.v[c];
    } else {
      ghost(t, e == 0 ? lo_side : hi_side, line, ge[e], gh[e], gu[e], gv[e]);
    }
  }
  // limited slopes; none next to a dry cell (the reconstruction there could
  // put a dry face below a wet neighbour's surface)
  for (int c = 0; c < L; ++c) {
    const bool first = c == 0, last = c == L - 1;
    T em = first ? ge[0] : ln.eta[c - 1], ep = last ? ge[1] : ln.eta[c + 1];
    T hm = first ? gh[0] : ln.h[c - 1], hp = last ? gh[1] : ln.h[c + 1];
    T um = first ? gu[0] : ln.u[c - 1], up = last ? gu[1] : ln.u[c + 1];
    T vm = first ? gv[0] : ln.v[c - 1], vp = last ? gv[1] : ln.v[c + 1];
    if (W) {  // beyond a wall face: the cell's own mirror state
      if (!first && wall_cell(c - 1)) em = ln.eta[c], hm = ln.h[c], um = -ln.u[c], vm = ln.v[c];
      if (!last && wall_cell(c + 1)) ep = ln.eta[c], hp = ln.h[c], up = -ln.u[c], vp = ln.v[c];
    }
    if (limiter_ == swe::Limiter::first_order || ln.h[c] <= tol || hm <= tol || hp <= tol || wall_cell(c)) {
      ln.seta[c] = ln.sh[c] = ln.su[c] = ln.sv[c] = T(0);
      continue;
    }
    ln.seta[c] = swe::limited_slope(limiter_, ln.eta[c] - em, ep - ln.eta[c]);
    ln.sh[c] = swe::limited_slope(limiter_, ln.h[c] - hm, hp - ln.h[c]);
    ln.su[c] = swe::limited_slope(limiter_, ln.u[c] - um, up - ln.u[c]);
    ln.sv[c] = swe::limited_slope(limiter_, ln.v[c] - vm, vp - ln.v[c]);
  }
  // face values of cell c on its low (s = -1) or high (s = +1) side
  auto face = [&](int c, T s, T& eta) {
    eta = ln.eta[c] + s * half * ln.seta[c];
    return swe::FaceState<T>{ln.h[c] + s * half * ln.sh[c], ln.u[c] + s * half * ln.su[c],
                             ln.v[c] + s * half * ln.sv[c]};
  };
  for (int c = 0; c < L; ++c) ln.dm[c] = ln.dq[c] = ln.dr[c] = T(0);
  auto add = [&](int c, const T* F, T sign) {
    ln.dm[c] += sign * F[0];
    ln.dq[c] += sign * F[1];
    ln.dr[c] += sign * F[2];
  };
  T out[3], in[3];
  for (int f = 0; f <= L; ++f) {  // face f between cells f - 1 and f
    T ea, eb;
    swe::FaceState<T> a, b;
    const int ca = f == 0 ? (lo == End::periodic ? L - 1 : -1) : f - 1;
    const int cb = f == L ? -1 : f;
    const bool wa = ca >= 0 && wall_cell(ca), wb = cb >= 0 && wall_cell(cb);
    // a face of a wall cell with nothing but wall or the outside beyond it carries nothing
    if ((wa || ca < 0) && (wb || cb < 0) && (wa || wb)) continue;
    if (wa != wb) {  // a wall face: the fluid side's mirror state beyond it
      if (wb) { a = face(ca, T(1), ea); b = {a.h, -a.u, a.v}; eb = ea; }
      else { b = face(cb, T(-1), eb); a = {b.h, -b.u, b.v}; ea = eb; }
    } else if (f == 0 || f == L) {
      const End kind = f == 0 ? lo : hi;
      if (kind == End::periodic && f == L) continue;  // the same face as f = 0
      if (f == 0) {
        b = face(0, T(-1), eb);
        if (kind == End::periodic) a = face(L - 1, T(1), ea);
        else if (kind == End::wall) { a = {b.h, -b.u, b.v}; ea = eb; }
        else { a = {gh[0], gu[0], gv[0]}; ea = ge[0]; }
      } else {
        a = face(L - 1, T(1), ea);
        if (kind == End::wall) { b = {a.h, -a.u, a.v}; eb = ea; }
        else { b = {gh[1], gu[1], gv[1]}; eb = ge[1]; }
      }
    } else {
      a = face(f - 1, T(1), ea);
      b = face(f, T(-1), eb);
    }
    swe::hydrostatic_face(flux_, g, a, ea, b, eb, out, in);
    if (ca >= 0 && !wa) add(ca, out, T(-1));
    if (cb >= 0 && !wb) add(cb, in, T(1));
  }
  // the cells' own bottom-slope source -g h dB over the reconstructed faces
  for (int c = 0; c < L; ++c) {
    T ew, ee;
    const auto w = face(c, T(-1), ew), e = face(c, T(1), ee);
    ln.dq[c] -= g * half * (w.h + e.h) * ((ee - e.h) - (ew - w.h));
  }
  // a half-cell edge's cell is half as wide along the line (its wall face
  // through the node): the same face fluxes change it twice as fast
  const T inv = static_cast<T>(1.0 / p.h);
  T* dn = ydot + (along_x ? n : 2 * n);
  T* dt = ydot + (along_x ? 2 * n : n);
  for (int c = 0; c < L; ++c) {
    if (wall_cell(c)) continue;  // outside the fluid: never changes
    const std::size_t k = start + c * stride;
    const bool half = (c == 0 && p.edges[static_cast<std::size_t>(lo_side)] == EdgeKind::half_cell) ||
                      (c == L - 1 && p.edges[static_cast<std::size_t>(hi_side)] == EdgeKind::half_cell);
    const T s = half ? T(2) * inv : inv;
    ydot[k] += ln.dm[c] * s;
    dn[k] += ln.dq[c] * s;
    dt[k] += ln.dr[c] * s;
  }
}

template void ShallowWaterModel<float>::sweep(double, const float*, float*, bool, int) const;
template void ShallowWaterModel<double>::sweep(double, const double*, double*, bool, int) const;
template void ShallowWaterModel<float>::ghost(double, int, int, float&, float&, float&, float&) const;
template void ShallowWaterModel<double>::ghost(double, int, int, double&, double&, double&, double&) const;

}  // namespace wavetank
