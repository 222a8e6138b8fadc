// The shallow-water model's fast right-hand side (ShallowWaterModel::fast_rhs):
// the clear sweep's formulas (models/shallow_water_sweep.cpp) reorganised
// into rows, structure of arrays, with the branch-free face and cell loops of
// models/shallow_water_simd.hpp:
//   - the primitive variables (eta, h, u, v) of a row once, into a small
//     cache of rows (a row is read by its own x faces and by three rows' y
//     reconstruction);
//   - the x faces of row j: the row's reconstruction, its nx + 1 faces
//     (the two end faces from the edge kinds) and its cells, each one vector
//     loop along the row;
//   - the y faces between rows j - 1 and j for all columns at once (one
//     vector loop across the row: no gather), rolling one row behind so a
//     row's y reconstruction and face fluxes are computed once.
// A cell's sum follows the clear order (its x terms, then its y terms, then
// the sponge) and every lane the clear formula's operations, so the values
// are the clear pass's bit for bit. Threads take contiguous blocks of rows
// (each writes only its own rows; the face row at a block's start is
// computed by both neighbours, the same values).
#include <omp.h>

#include <algorithm>
#include <climits>
#include <cstdint>

#include "models/grid.hpp"
#include "models/shallow_water.hpp"
#include "models/shallow_water_simd.hpp"

namespace wavetank {

namespace {
using swe::simd::CStates;
using swe::simd::Fluxes;
using swe::simd::States;

// four rows of width w in one buffer: the components of a state or a flux
template <class T>
States<T> rows4(T* p, int w) {
  return {p, p + w, p + 2 * w, p + 3 * w};
}
template <class T>
States<T> shift(States<T> s, int d) {
  return {s.e + d, s.h + d, s.n + d, s.t + d};
}
template <class T>
Fluxes<T> fluxes(T* p, int w) {
  return {p, p + w, p + 2 * w, p + 3 * w};
}
template <class T>
Fluxes<T> shift(Fluxes<T> f, int d) {
  return {f.f0 + d, f.f1a + d, f.f1b + d, f.f2 + d};
}
// the face state of a reflecting wall: the other side's, normal velocity reversed
template <class T>
void mirror(int count, CStates<T> a, States<T> out) {
  for (int i = 0; i < count; ++i) {
    out.e[i] = a.e[i];
    out.h[i] = a.h[i];
    out.n[i] = -a.n[i];
    out.t[i] = a.t[i];
  }
}
template <class T>
void copy(int count, CStates<T> a, States<T> out) {
  std::copy(a.e, a.e + count, out.e);
  std::copy(a.h, a.h + count, out.h);
  std::copy(a.n, a.n + count, out.n);
  std::copy(a.t, a.t + count, out.t);
}

// The scratch rows' loops (reconstruction, faces) run over whole vectors:
// counts rounded up to kLanes (16 floats: the widest vector), the rows
// padded to hold them, so no row ends in a scalar remainder loop (at 50^2
// that remainder cost as much as the vector part). The extra lanes compute
// on whatever the padding holds (zeros at first: dry cells) and are never
// read back; the cell loop, which writes y', runs the exact count.
constexpr int kLanes = 16;
constexpr int lanes(int w) { return (w + kLanes - 1) / kLanes * kLanes; }
constexpr int stride(int w) { return lanes(w) + kLanes; }

// One thread's scratch, kept between calls (sized on first use per grid).
template <class T>
struct Scratch {
  static constexpr int kSlots = 4;  // a y reconstruction holds three rows at once
  std::vector<T> prim, xa, xb, xf, ylo[2], yhi[2], yf[2];
  int tag[kSlots];
  unsigned long used[kSlots];
  void size(int nx) {
    prim.resize(std::size_t(kSlots) * 4 * stride(nx));
    for (auto* v : {&xa, &xb, &xf}) v->resize(4 * std::size_t(stride(nx + 1)));
    for (int c = 0; c < 2; ++c)
      for (auto* v : {&ylo[c], &yhi[c], &yf[c]}) v->resize(4 * std::size_t(stride(nx)));
    std::fill(tag, tag + kSlots, INT_MIN);  // a new state: nothing cached
    std::fill(used, used + kSlots, 0ul);
  }
};
}  // namespace

template <class T>
typename ShallowWaterModel<T>::End ShallowWaterModel<T>::end_of(int side) const {
  if (this->params_.edges[static_cast<std::size_t>(side)] == EdgeKind::periodic) return End::periodic;
  return wavemaker_of_[static_cast<std::size_t>(side)] >= 0 ? End::ghost : End::wall;
}

template <class T>
struct ShallowWaterModel<T>::FastRows {
  const ShallowWaterModel& m;
  double t;
  const T* y;
  T* ydot;
  Scratch<T>& s;
  int nx, ny, W, SX, SY;  // row strides: primitives (cells at 1 .. nx, x ghosts at 0, nx + 1), x faces, y faces
  std::size_t n;
  End west, east, south, north;
  T g, tol, inv;
  unsigned long clock = 0;

  FastRows(const ShallowWaterModel& model, double t_, const T* y_, T* ydot_, Scratch<T>& sc)
      : m(model), t(t_), y(y_), ydot(ydot_), s(sc), nx(model.params_.nx), ny(model.params_.ny), W(stride(nx)), SX(stride(nx + 1)), SY(stride(nx)),
        n(model.nodes()), west(model.end_of(int(Side::west))), east(model.end_of(int(Side::east))),
        south(model.end_of(int(Side::south))), north(model.end_of(int(Side::north))), g(T(model.g_)),
        tol(T(model.tol_)), inv(static_cast<T>(1.0 / model.params_.h)) {
    s.size(nx);
  }
  bool half_cell(Side side) const { return m.params_.edges[static_cast<std::size_t>(side)] == EdgeKind::half_cell; }

  // (eta, h, u, v) of grid row rr into a slot (cells at 1 .. nx)
  void real_row(int rr, T* P) const {
    const std::size_t k0 = std::size_t(rr) * nx;
    const T* __restrict b = m.bt_.data() + k0;
    const T* __restrict z = y + k0;
    const T* __restrict qx = y + n + k0;
    const T* __restrict qy = y + 2 * n + k0;
    T* __restrict e = P + 1;
    T* __restrict h = P + W + 1;
    T* __restrict u = P + 2 * W + 1;
    T* __restrict v = P + 3 * W + 1;
#pragma omp simd
    for (int i = 0; i < nx; ++i) {  // swe::velocity as a select
      const T hh = std::max(z[i] - b[i], T(0));
      const bool wet = hh > tol;
      const T d = wet ? hh : T(1);
      h[i] = hh;
      e[i] = b[i] + hh;
      u[i] = wet ? qx[i] / d : T(0);
      v[i] = wet ? qy[i] / d : T(0);
    }
  }
  // row r of the primitives, r = -1 and ny the y ghost rows; cached
  const T* prim(int r) {
    int slot = 0;
    for (int q = 0; q < Scratch<T>::kSlots; ++q) {
      if (s.tag[q] == r) {
        s.used[q] = ++clock;
        return s.prim.data() + std::size_t(q) * 4 * W;
      }
      if (s.used[q] < s.used[slot]) slot = q;
    }
    T* P = s.prim.data() + std::size_t(slot) * 4 * W;
    s.tag[slot] = r;
    s.used[slot] = ++clock;
    if (r >= 0 && r < ny) {
      real_row(r, P);
      return P;
    }
    const End kind = r < 0 ? south : north;
    if (kind == End::ghost) {  // the wave maker's ghost cells, normal = v
      const int side = int(r < 0 ? Side::south : Side::north);
      for (int i = 0; i < nx; ++i) m.ghost(t, side, i, P[1 + i], P[W + 1 + i], P[3 * W + 1 + i], P[2 * W + 1 + i]);
      return P;
    }
    real_row(kind == End::periodic ? (r < 0 ? ny - 1 : 0) : (r < 0 ? 0 : ny - 1), P);
    if (kind == End::wall)
      for (int i = 0; i < nx; ++i) P[3 * W + 1 + i] = -P[3 * W + 1 + i];
    return P;
  }
  // the y view of a primitive row: normal velocity v, tangential u
  CStates<T> yview(const T* P) const { return {P + 1, P + W + 1, P + 3 * W + 1, P + 2 * W + 1}; }

  // the x faces and cells of grid row r: writes the row's rates
  template <swe::Limiter L, swe::Flux F>
  void x_row(int r) {
    T* P = const_cast<T*>(prim(r));
    const int side_w = int(Side::west), side_e = int(Side::east);
    for (int c = 0; c < 4; ++c) {  // the ghost cells at 0 and nx + 1 (normal = u: component 2)
      T* q = P + c * W;
      if (west == End::periodic) q[0] = q[nx];
      else if (west == End::wall) q[0] = c == 2 ? -q[1] : q[1];
      if (east == End::periodic) q[nx + 1] = q[1];
      else if (east == End::wall) q[nx + 1] = c == 2 ? -q[nx] : q[nx];
    }
    if (west == End::ghost) m.ghost(t, side_w, r, P[0], P[W], P[2 * W], P[3 * W]);
    if (east == End::ghost) m.ghost(t, side_e, r, P[nx + 1], P[W + nx + 1], P[2 * W + nx + 1], P[3 * W + nx + 1]);
    const CStates<T> row(P, P + W, P + 2 * W, P + 3 * W);
    const States<T> A = rows4(s.xa.data(), SX), B = rows4(s.xb.data(), SX);
    // cell c's low face is B[c], its high face A[c + 1]
    swe::simd::reconstruct<L>(lanes(nx), row, row.offset(1), row.offset(2), tol, B, shift(A, 1));  // then the ends
    if (west == End::periodic) copy(1, CStates<T>(shift(A, nx)), A);
    else if (west == End::wall) mirror(1, CStates<T>(B), A);
    else copy(1, row, A);
    if (east == End::periodic) copy(1, CStates<T>(B), shift(B, nx));
    else if (east == End::wall) mirror(1, CStates<T>(shift(A, nx)), shift(B, nx));
    else copy(1, row.offset(nx + 1), shift(B, nx));
    const Fluxes<T> fx = fluxes(s.xf.data(), SX);
    swe::simd::faces<F>(lanes(nx + 1), g, CStates<T>(A), CStates<T>(B), fx.f0, fx.f1a, fx.f1b, fx.f2);
    const T one = inv, two = T(2) * inv;
    const T s_first = half_cell(Side::west) ? two : one;  // (a grid is 3 cells wide at least)
    const T s_last = half_cell(Side::east) ? two : one;
    const std::size_t k0 = std::size_t(r) * nx;
    swe::simd::cells<false>(nx, fx, shift(fx, 1), CStates<T>(B), CStates<T>(shift(A, 1)), g, one, s_first, s_last,
                            ydot + k0, ydot + n + k0, ydot + 2 * n + k0);
  }

  template <swe::Limiter L>
  void y_reconstruct(int r, States<T> lo, States<T> hi) {
    const T* Pm = prim(r - 1);
    const T* Pc = prim(r);
    const T* Pp = prim(r + 1);
    swe::simd::reconstruct<L>(lanes(nx), yview(Pm), yview(Pc), yview(Pp), tol, lo, hi);
  }

  // rows j0 .. j1 - 1: their x faces, the y faces j0 .. j1 (face f between
  // rows f - 1 and f), the cells, the sponge
  template <swe::Limiter L, swe::Flux F>
  void block(int j0, int j1) {
    int cur = 0;
    for (int f = j0; f <= j1; ++f) {
      if (f < j1) x_row<L, F>(f);
      const States<T> Lc = rows4(s.ylo[cur].data(), SY), Hc = rows4(s.yhi[cur].data(), SY);
      const States<T> Lp = rows4(s.ylo[1 - cur].data(), SY), Hp = rows4(s.yhi[1 - cur].data(), SY);
      if (f < ny) y_reconstruct<L>(f, Lc, Hc);
      if (f == 0) {  // the state behind face 0 (into Hp)
        if (south == End::periodic) y_reconstruct<L>(ny - 1, Lp, Hp);
        else if (south == End::wall) mirror(nx, CStates<T>(Lc), Hp);
        else copy(nx, yview(prim(-1)), Hp);
      } else if (f == j0) {
        y_reconstruct<L>(f - 1, Lp, Hp);
      }
      if (f == ny) {  // the state ahead of face ny (into Lc)
        if (north == End::periodic) y_reconstruct<L>(0, Lc, Hc);
        else if (north == End::wall) mirror(nx, CStates<T>(Hp), Lc);
        else copy(nx, yview(prim(ny)), Lc);
      }
      const Fluxes<T> fc = fluxes(s.yf[cur].data(), SY);
      swe::simd::faces<F>(lanes(nx), g, CStates<T>(Hp), CStates<T>(Lc), fc.f0, fc.f1a, fc.f1b, fc.f2);
      if (f > j0) finish_row(f - 1, fluxes(s.yf[1 - cur].data(), SY), fc, Lp, Hp);
      cur = 1 - cur;
    }
  }

  // row r's y terms (faces r and r + 1, its low / high face states) and sponge
  void finish_row(int r, const Fluxes<T>& lo, const Fluxes<T>& hi, States<T> w, States<T> e) {
    const bool half = (r == 0 && half_cell(Side::south)) || (r == ny - 1 && half_cell(Side::north));
    const T sc = half ? T(2) * inv : inv;
    const std::size_t k0 = std::size_t(r) * nx;
    swe::simd::cells<true>(nx, lo, hi, CStates<T>(w), CStates<T>(e), g, sc, sc, sc, ydot + k0, ydot + 2 * n + k0,
                           ydot + n + k0);
    if (m.sponget_.empty()) return;
    const T* __restrict rate = m.sponget_.data() + k0;
    const T* __restrict b = m.bt_.data() + k0;
    const T* __restrict still = m.stillt_.data() + k0;
    const T* __restrict z = y + k0;
    T* __restrict d0 = ydot + k0;
    T* __restrict d1 = ydot + n + k0;
    T* __restrict d2 = ydot + 2 * n + k0;
#pragma omp simd
    for (int i = 0; i < nx; ++i) {  // relaxation to the still state
      d0[i] -= rate[i] * (std::max(z[i], b[i]) - still[i]);
      d1[i] -= rate[i] * y[n + k0 + i];
      d2[i] -= rate[i] * y[2 * n + k0 + i];
    }
  }

  void run(int j0, int j1, swe::Limiter lim, swe::Flux flux) {
    using swe::Flux;
    using swe::Limiter;
    const bool hll = flux == Flux::hll;
    switch (lim) {
      case Limiter::first_order: return hll ? block<Limiter::first_order, Flux::hll>(j0, j1)
                                            : block<Limiter::first_order, Flux::rusanov>(j0, j1);
      case Limiter::minmod: return hll ? block<Limiter::minmod, Flux::hll>(j0, j1)
                                       : block<Limiter::minmod, Flux::rusanov>(j0, j1);
      case Limiter::mc: return hll ? block<Limiter::mc, Flux::hll>(j0, j1) : block<Limiter::mc, Flux::rusanov>(j0, j1);
    }
  }
};

template <class T>
void ShallowWaterModel<T>::fast_rhs(double t, const T* y, T* ydot, int threads) const {
  // the fast rows have no wall cells ([[constraint]] kind = "wall"): a scene
  // with them runs the clear sweeps, which reflect at every wall face
  if (!wall_.empty()) {
    sweeps(t, y, ydot);
    return;
  }
  const int ny = this->params_.ny;
  if (threads <= 1) {  // no parallel region at all: it costs at small grids
    thread_local Scratch<T> sc;
    FastRows(*this, t, y, ydot, sc).run(0, ny, limiter_, flux_);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    thread_local Scratch<T> sc;
    const int nt = omp_get_num_threads(), id = omp_get_thread_num();
    const int j0 = int(std::int64_t(ny) * id / nt), j1 = int(std::int64_t(ny) * (id + 1) / nt);
    if (j0 < j1) FastRows(*this, t, y, ydot, sc).run(j0, j1, limiter_, flux_);
  }
}

template void ShallowWaterModel<float>::fast_rhs(double, const float*, float*, int) const;
template void ShallowWaterModel<double>::fast_rhs(double, const double*, double*, int) const;

}  // namespace wavetank
