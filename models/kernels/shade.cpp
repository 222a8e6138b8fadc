// Float vertex normals and diffuse colours (shade.hpp): SIMD over the
// interior nodes of grids without periodic edges, one scalar node function
// for the edges and for periodic grids.
#include "models/kernels/shade.hpp"

#include <algorithm>
#include <cmath>

#include "models/kernels/approx_simd.hpp"
#include "models/kernels/flush.hpp"

namespace wavetank::kernels {

FastShade::FastShade(const ModelParams& p, const ShadeLight& light)
    : nx_(p.nx), ny_(p.ny), h_(static_cast<float>(p.h)), px_(p.periodic_x()), py_(p.periodic_y()), L_(light) {
  const double d0 = L_.dir[0], d1 = L_.dir[1], d2 = L_.dir[2];
  const double len = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
  for (int c = 0; c < 3; ++c) L_.dir[c] = static_cast<float>(L_.dir[c] / len);
}

namespace {

struct Comp {  // the three displacement components (y and x null for the height model)
  const float *x, *y, *z;
  float at(const float* a, std::size_t k) const { return a ? a[k] : 0.0f; }
};

void colour(const ShadeLight& L, float n0, float n1, float n2, float* rgb, std::size_t k, std::size_t nodes) {
  const float nl = std::max(0.0f, n0 * L.dir[0] + n1 * L.dir[1] + n2 * L.dir[2]);
  const float f = L.ambient + L.diffuse * nl;
  for (int c = 0; c < 3; ++c) rgb[c * nodes + k] = std::min(1.0f, L.base[c] * f);
}

}  // namespace

void FastShade::run(const float* x, int components, float* n, float* rgb) const {
  const FlushSubnormals guard(true);
  const std::size_t nodes = static_cast<std::size_t>(nx_) * ny_;
  const Comp u = components == 3 ? Comp{x, x + nodes, x + 2 * nodes} : Comp{nullptr, nullptr, x};
  const float h = h_;
  float* n0 = n;
  float* n1 = n + nodes;
  float* n2 = n + 2 * nodes;
  // one node, Model::normals' rule in float
  auto node = [&](int i, int j) {
    int i0 = i - 1, i1 = i + 1, j0 = j - 1, j1 = j + 1;
    float sx = 0, sy = 0;  // rest-position difference of the two x (y) neighbours
    if (px_) {
      sx = 2 * h;
      if (i0 < 0) i0 += nx_;
      if (i1 >= nx_) i1 -= nx_;
    } else {
      i0 = std::max(i0, 0);
      i1 = std::min(i1, nx_ - 1);
      sx = static_cast<float>(i1 - i0) * h;
    }
    if (py_) {
      sy = 2 * h;
      if (j0 < 0) j0 += ny_;
      if (j1 >= ny_) j1 -= ny_;
    } else {
      j0 = std::max(j0, 0);
      j1 = std::min(j1, ny_ - 1);
      sy = static_cast<float>(j1 - j0) * h;
    }
    auto K = [&](int ii, int jj) { return static_cast<std::size_t>(jj) * nx_ + ii; };
    const std::size_t a = K(i0, j), b = K(i1, j), c = K(i, j0), d = K(i, j1), k = K(i, j);
    const float du[3] = {sx + (u.at(u.x, b) - u.at(u.x, a)), u.at(u.y, b) - u.at(u.y, a), u.z[b] - u.z[a]};
    const float dv[3] = {u.at(u.x, d) - u.at(u.x, c), sy + (u.at(u.y, d) - u.at(u.y, c)), u.z[d] - u.z[c]};
    const float nn[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
    const float l2 = nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2];
    float o[3] = {0.0f, 0.0f, 1.0f};
    if (l2 > 0) {
      const float il = 1.0f / std::sqrt(l2);
      for (int q = 0; q < 3; ++q) o[q] = nn[q] * il;
    }
    n0[k] = o[0], n1[k] = o[1], n2[k] = o[2];
    if (rgb) colour(L_, o[0], o[1], o[2], rgb, k, nodes);
  };
#if defined(__AVX512F__) || defined(__AVX2__)
  if (px_ || py_ || nx_ < 2 || ny_ < 2) {
#endif
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) node(i, j);
    return;
#if defined(__AVX512F__) || defined(__AVX2__)
  }
  // every node, SIMD along the rows: du = p(i+1) - p(i-1), one-sided in the
  // lanes of i = 0 and i = nx-1 (the centre node replaces the missing one and
  // the rest-position difference is h, not 2h); likewise dv in rows 0, ny-1
  const VF zero = vzero(), one = vset(1.0f), three = vset(3.0f), half = vset(0.5f);
  const VF lx = vset(L_.dir[0]), ly = vset(L_.dir[1]), lz = vset(L_.dir[2]);
  const VF amb = vset(L_.ambient), dif = vset(L_.diffuse);
  const VF base[3] = {vset(L_.base[0]), vset(L_.base[1]), vset(L_.base[2])};
  const std::size_t W = static_cast<std::size_t>(nx_);
#if defined(__AVX512F__)
  auto sel = [](VM k, VF a, VF b) { return _mm512_mask_mov_ps(a, k, b); };  // b in the lanes of k
  auto except = [](VM a, VM b) { return VM(a & ~b); };
  auto either = [](VM a, VM b) { return VM(a | b); };
#else
  auto sel = [](VM k, VF a, VF b) { return _mm256_blendv_ps(a, b, _mm256_castsi256_ps(k)); };
  auto except = [](VM a, VM b) { return _mm256_andnot_si256(b, a); };
  auto either = [](VM a, VM b) { return _mm256_or_si256(a, b); };
#endif
  // one vector of nodes k.. in the lanes m; eL / eR: the lanes of i = 0 /
  // i = nx-1; the rows below / above at k - dn, k + up; sy: their rest offset
  auto vec = [&](std::size_t k, VM m, VM eL, VM eR, std::size_t dn, std::size_t up, VF sy) __attribute__((always_inline)) {
    const VM mL = except(m, eL), mR = except(m, eR);
    const VF sx = sel(either(eL, eR), vset(2 * h), vset(h));
    // a[q + 1] - a[q - 1] along the row, one-sided at the ends
    auto drow = [&](const float* a) {
      if (!a) return zero;
      const VF c = vload_m(a + k, m);
      return vsub(sel(eR, vload_m(a + k + 1, mR), c), sel(eL, vload_m(a + k - 1, mL), c));
    };
    auto dcol = [&](const float* a) { return a ? vsub(vload_m(a + k + up, m), vload_m(a + k - dn, m)) : zero; };
    const VF dux = vadd(sx, drow(u.x)), duy = drow(u.y), duz = drow(u.z);
    const VF dvx = dcol(u.x), dvy = vadd(sy, dcol(u.y)), dvz = dcol(u.z);
    const VF c0 = vfnma(duz, dvy, vmul(duy, dvz));
    const VF c1 = vfnma(dux, dvz, vmul(duz, dvx));
    const VF c2 = vfnma(duy, dvx, vmul(dux, dvy));
    const VF l2 = vfma(c0, c0, vfma(c1, c1, vmul(c2, c2)));
    const VF y0 = vrsqrt(l2);
    const VF il = vmul(vmul(half, y0), vfnma(l2, vmul(y0, y0), three));
#if defined(__AVX512F__)
    const __mmask16 ok = _mm512_cmp_ps_mask(l2, zero, _CMP_GT_OQ);
    const VF o0 = _mm512_maskz_mul_ps(ok, c0, il), o1 = _mm512_maskz_mul_ps(ok, c1, il);
    const VF o2 = _mm512_mask_mul_ps(one, ok, c2, il);  // (0, 0, 1) where du x dv = 0
    const VF nl = _mm512_maskz_max_ps(__mmask16(0xFFFF), zero, vfma(o0, lx, vfma(o1, ly, vmul(o2, lz))));
#else
    const VF ok = _mm256_cmp_ps(l2, zero, _CMP_GT_OQ);
    const VF o0 = _mm256_and_ps(ok, vmul(c0, il)), o1 = _mm256_and_ps(ok, vmul(c1, il));
    const VF o2 = _mm256_blendv_ps(one, vmul(c2, il), ok);
    const VF nl = _mm256_max_ps(zero, vfma(o0, lx, vfma(o1, ly, vmul(o2, lz))));
#endif
    vstore_m(n0 + k, m, o0);
    vstore_m(n1 + k, m, o1);
    vstore_m(n2 + k, m, o2);
    if (rgb) {
      const VF f = vfma(dif, nl, amb);
      for (int c = 0; c < 3; ++c) {
#if defined(__AVX512F__)
        const VF col = _mm512_maskz_min_ps(__mmask16(0xFFFF), one, vmul(base[c], f));
#else
        const VF col = _mm256_min_ps(one, vmul(base[c], f));
#endif
        vstore_m(rgb + c * nodes + k, m, col);
      }
    }
  };
  // rows 0 and ny-1 (dv one-sided) and, for rows narrower than a vector,
  // every row: vectors along the row
  auto row = [&](int j) {
    const std::size_t r = static_cast<std::size_t>(j) * W;
    const std::size_t dn = j > 0 ? W : 0, up = j < ny_ - 1 ? W : 0;
    const VF sy = vset(static_cast<float>((j < ny_ - 1) + (j > 0)) * h);
    for (int i = 0; i < nx_; i += kVW)
      vec(r + i, vmask_first(nx_ - i), vmask_range(-i, 1 - i), vmask_range(nx_ - 1 - i, nx_ - i), dn, up, sy);
  };
  row(0);
  row(ny_ - 1);
  if (nx_ < kVW) {
    for (int j = 1; j < ny_ - 1; ++j) row(j);
  } else {
    // interior rows as one flat range (no part-empty vector at each row's
    // end); a vector spans at most two rows, so its i = 0 / nx-1 lanes are
    // those whose column c0 + lane is 0 or nx / nx-1
    const VF sy = vset(2 * h);
    const std::size_t end = static_cast<std::size_t>(ny_ - 1) * W;
    std::size_t c0 = 0;  // column of k
    for (std::size_t k = W; k < end; k += kVW) {
      const VM m = vmask_first(static_cast<int>(std::min<std::size_t>(kVW, end - k)));
      const int c = static_cast<int>(c0);
      const VM eL = either(vmask_range(-c, 1 - c), vmask_range(nx_ - c, nx_ + 1 - c));
      const VM eR = vmask_range(nx_ - 1 - c, nx_ - c);
      vec(k, m, eL, eR, W, W, sy);
      c0 += kVW;
      if (c0 >= W) c0 -= W;
    }
  }
#endif
}

}  // namespace wavetank::kernels
