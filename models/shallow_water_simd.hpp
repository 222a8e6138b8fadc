// The shallow-water scheme's face and cell formulas (models/shallow_water_flux.hpp)
// rewritten branch-free over arrays, for the fast right-hand side
// (models/shallow_water_fast.cpp): every branch of the clear code (dry
// cells, the limiter's sign test, the HLL wave-speed cases, the all-dry
// face) is evaluated on every lane and chosen by a select, so a loop of
// faces or cells is one `#pragma omp simd` loop without gathers. Each lane
// performs the clear formula's own operations in the clear formula's
// order (the build has -ffp-contract=off), so the values are the clear
// pass's bit for bit; a lane whose branch is not taken may compute an
// infinity or a NaN (1 / (sb - sa) at a dry face) that the select drops.
#pragma once
#include <algorithm>
#include <cmath>

#include "models/shallow_water_flux.hpp"

namespace wavetank::swe::simd {

// A row of face or cell states, structure of arrays: surface eta, depth h,
// normal velocity n, tangential velocity t (normal: along the sweep's axis).
template <class T>
struct States {
  T *e, *h, *n, *t;
};
template <class T>
struct CStates {
  const T *e, *h, *n, *t;
  CStates(const T* e_, const T* h_, const T* n_, const T* t_) : e(e_), h(h_), n(n_), t(t_) {}
  CStates(const States<T>& s) : e(s.e), h(s.h), n(s.n), t(s.t) {}  // NOLINT: a view of a writable row
  CStates offset(std::ptrdiff_t d) const { return {e + d, h + d, n + d, t + d}; }
};

// swe::minmod and swe::limited_slope as selects
template <class T>
inline T minmod_select(T a, T b) {
  const T m = std::abs(a) < std::abs(b) ? a : b;
  return a * b <= T(0) ? T(0) : m;
}
template <Limiter L, class T>
inline T slope_select(T a, T b) {
  if constexpr (L == Limiter::minmod) return minmod_select(a, b);
  else if constexpr (L == Limiter::mc) return minmod_select(minmod_select(T(2) * a, T(2) * b), T(0.5) * (a + b));
  else return T(0);
}

// The cells' low (lo) and high (hi) face states from the cells m behind, c
// and p ahead along the axis: the clear sweep's limited slopes (none next to
// a dry cell) and its face values c +- slope / 2.
template <Limiter L, class T>
void reconstruct(int count, CStates<T> m, CStates<T> c, CStates<T> p, T tol, States<T> lo, States<T> hi) {
  // the pointers in registers, not re-read from the structs every lane (GCC
  // does not vectorise the loop otherwise)
  const T* __restrict me = m.e;
  const T* __restrict mh = m.h;
  const T* __restrict mn = m.n;
  const T* __restrict mt = m.t;
  const T* __restrict ce = c.e;
  const T* __restrict ch = c.h;
  const T* __restrict cn = c.n;
  const T* __restrict ct = c.t;
  const T* __restrict pe = p.e;
  const T* __restrict ph = p.h;
  const T* __restrict pn = p.n;
  const T* __restrict pt = p.t;
  T* __restrict le = lo.e;
  T* __restrict lh = lo.h;
  T* __restrict ln = lo.n;
  T* __restrict lt = lo.t;
  T* __restrict he = hi.e;
  T* __restrict hh = hi.h;
  T* __restrict hn = hi.n;
  T* __restrict ht = hi.t;
#pragma omp simd
  for (int i = 0; i < count; ++i) {
    // no slope next to a dry cell: the three depths' minimum against tol (one
    // comparison; an || of masks as bools defeats GCC's vectoriser)
    const bool flat = L == Limiter::first_order || std::min(std::min(ch[i], mh[i]), ph[i]) <= tol;
    const T se = slope_select<L>(ce[i] - me[i], pe[i] - ce[i]);
    const T sh = slope_select<L>(ch[i] - mh[i], ph[i] - ch[i]);
    const T sn = slope_select<L>(cn[i] - mn[i], pn[i] - cn[i]);
    const T st = slope_select<L>(ct[i] - mt[i], pt[i] - ct[i]);
    const T e = flat ? T(0) : se, h = flat ? T(0) : sh, n = flat ? T(0) : sn, t = flat ? T(0) : st;
    le[i] = ce[i] + T(-0.5) * e;
    lh[i] = ch[i] + T(-0.5) * h;
    ln[i] = cn[i] + T(-0.5) * n;
    lt[i] = ct[i] + T(-0.5) * t;
    he[i] = ce[i] + T(0.5) * e;
    hh[i] = ch[i] + T(0.5) * h;
    hn[i] = cn[i] + T(0.5) * n;
    ht[i] = ct[i] + T(0.5) * t;
  }
}

// The fluxes of a row of faces, a the states behind and b ahead:
// swe::hydrostatic_face with swe::numerical_flux inlined as selects.
// f0, f2: mass and tangential momentum (out of a = into b); f1a: normal
// momentum out of a, f1b: into b.
template <Flux F, class T>
void faces(int count, T g, CStates<T> a, CStates<T> b, T* __restrict f0, T* __restrict f1a, T* __restrict f1b,
           T* __restrict f2) {
  // the pointers in registers, not re-read from the structs every lane
  const T* __restrict ae = a.e;
  const T* __restrict ah = a.h;
  const T* __restrict an = a.n;
  const T* __restrict at = a.t;
  const T* __restrict be = b.e;
  const T* __restrict bh = b.h;
  const T* __restrict bn = b.n;
  const T* __restrict bt = b.t;
#pragma omp simd
  for (int i = 0; i < count; ++i) {
    const T bstar = std::max(ae[i] - ah[i], be[i] - bh[i]);
    const T ha = std::max(T(0), ae[i] - bstar), hb = std::max(T(0), be[i] - bstar);
    const T ua = an[i], va = at[i], ub = bn[i], vb = bt[i];
    const T ca = std::sqrt(g * ha), cb = std::sqrt(g * hb);
    const T qa = ha * ua, qb = hb * ub;
    const T Fa0 = qa, Fa1 = qa * ua + T(0.5) * g * ha * ha, Fa2 = qa * va;
    const T Fb0 = qb, Fb1 = qb * ub + T(0.5) * g * hb * hb, Fb2 = qb * vb;
    const T Ua0 = ha, Ua1 = qa, Ua2 = ha * va, Ub0 = hb, Ub1 = qb, Ub2 = hb * vb;
    const bool adry = ha <= T(0), bdry = hb <= T(0);
    T F0, F1, F2;
    if constexpr (F == Flux::rusanov) {
      const T s = std::max(std::abs(ua) + ca, std::abs(ub) + cb);
      F0 = T(0.5) * (Fa0 + Fb0) - T(0.5) * s * (Ub0 - Ua0);
      F1 = T(0.5) * (Fa1 + Fb1) - T(0.5) * s * (Ub1 - Ua1);
      F2 = T(0.5) * (Fa2 + Fb2) - T(0.5) * s * (Ub2 - Ua2);
    } else {  // HLL with the dry-bed speeds, the clear code's case order
      // every case's speeds formed first: a select between formed values if-converts
      // (an operation inside a select's arm would be a branch: it may trap)
      const T sa_bdry = ua - ca, sb_bdry = ua + T(2) * ca;
      const T sa_adry = ub - T(2) * cb, sb_adry = ub + cb;
      const T sa_wet = std::min(ua - ca, ub - cb), sb_wet = std::max(ua + ca, ub + cb);
      const T sa = bdry ? sa_bdry : adry ? sa_adry : sa_wet;
      const T sb = bdry ? sb_bdry : adry ? sb_adry : sb_wet;
      const T w = T(1) / (sb - sa);
      const T H0 = (sb * Fa0 - sa * Fb0 + sa * sb * (Ub0 - Ua0)) * w;
      const T H1 = (sb * Fa1 - sa * Fb1 + sa * sb * (Ub1 - Ua1)) * w;
      const T H2 = (sb * Fa2 - sa * Fb2 + sa * sb * (Ub2 - Ua2)) * w;
      const bool left = sa >= T(0), right = sb <= T(0);
      F0 = left ? Fa0 : right ? Fb0 : H0;
      F1 = left ? Fa1 : right ? Fb1 : H1;
      F2 = left ? Fa2 : right ? Fb2 : H2;
    }
    // both dry: ha, hb are max(+0, .) >= 0, so their sum is 0 exactly then (one
    // comparison: a combination of two masks as bools defeats the vectoriser)
    const bool dry = ha + hb <= T(0);
    F0 = dry ? T(0) : F0;
    F1 = dry ? T(0) : F1;
    F2 = dry ? T(0) : F2;
    f0[i] = F0;
    f2[i] = F2;
    f1a[i] = F1 + T(0.5) * g * (ah[i] * ah[i] - ha * ha);
    f1b[i] = F1 + T(0.5) * g * (bh[i] * bh[i] - hb * hb);
  }
}

// A face row's fluxes (the output of faces()).
template <class T>
struct Fluxes {
  T *f0, *f1a, *f1b, *f2;
};

// The cells between the face rows lo (their low faces) and hi: what flows
// in minus what flows out, the bottom-slope source over the cells' own
// reconstructed faces (low-side states w, high-side e), scaled by s (1/h,
// 2/h on a half-cell edge: s_first / s_last for the first / last cell of a
// line when `ends`), written (Add = false) or added to the mass, normal and
// tangential momentum rates. The clear sweep's accumulation order:
// (in - out), then minus the source, then times s.
template <bool Add, class T>
void cells(int count, const Fluxes<T>& lo, const Fluxes<T>& hi, CStates<T> w, CStates<T> e, T g, T s, T s_first,
           T s_last, T* __restrict dm, T* __restrict dn, T* __restrict dt) {
  const T half = T(0.5);
  const T* __restrict lf0 = lo.f0;
  const T* __restrict lf1 = lo.f1b;
  const T* __restrict lf2 = lo.f2;
  const T* __restrict hf0 = hi.f0;
  const T* __restrict hf1 = hi.f1a;
  const T* __restrict hf2 = hi.f2;
  const T* __restrict we = w.e;
  const T* __restrict wh = w.h;
  const T* __restrict ee = e.e;
  const T* __restrict eh = e.h;
#pragma omp simd
  for (int c = 0; c < count; ++c) {
    const T m = lf0[c] - hf0[c];
    T q = lf1[c] - hf1[c];
    const T r = lf2[c] - hf2[c];
    q -= g * half * (wh[c] + eh[c]) * ((ee[c] - eh[c]) - (we[c] - wh[c]));
    const T sc = c == 0 ? s_first : c == count - 1 ? s_last : s;
    if constexpr (Add) {
      dm[c] += m * sc;
      dn[c] += q * sc;
      dt[c] += r * sc;
    } else {
      dm[c] = m * sc;
      dn[c] = q * sc;
      dt[c] = r * sc;
    }
  }
}

}  // namespace wavetank::swe::simd
