// Float vertex normals and diffuse colours (shade.hpp): SIMD over the
// interior nodes of grids without periodic edges, one scalar node function
// for the edges and for periodic grids.
#include "surface/kernels/fast_shade.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/kernels/approx_simd.hpp"
#include "models/kernels/flush.hpp"

namespace wavetank::kernels {

FastShade::FastShade(const ModelParams& p, const ShadeLight& light)
    : nx_(p.nx), ny_(p.ny), h_(static_cast<float>(p.h)), px_(p.periodic_x()), py_(p.periodic_y()), L_(light) {
  const double d0 = L_.dir[0], d1 = L_.dir[1], d2 = L_.dir[2];
  const double len = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
  if (!(len > 0) || !std::isfinite(len))
    throw std::invalid_argument("FastShade: the light direction must be a finite non-zero vector");
  if (p.nx < 1 || p.ny < 1) throw std::invalid_argument("FastShade: empty grid");
  for (int c = 0; c < 3; ++c) L_.dir[c] = static_cast<float>(L_.dir[c] / len);
}

namespace {

struct Comp {  // the three displacement components (y and x null for the height model)
  const float *x, *y, *z;
  float at(const float* a, std::size_t k) const { return a ? a[k] : 0.0f; }
};

// the two neighbours of index i along an axis of n nodes (wrapped when
// periodic, else clamped: one-sided at the edges); returns their rest
// distance (2h, or h one-sided)
float neighbours(int i, int n, bool periodic, float h, int& lo, int& hi) {
  lo = i - 1, hi = i + 1;
  if (periodic) {
    if (lo < 0) lo += n;
    if (hi >= n) hi -= n;
    return 2 * h;
  }
  lo = std::max(lo, 0);
  hi = std::min(hi, n - 1);
  return static_cast<float>(hi - lo) * h;
}

void colour(const ShadeLight& L, float n0, float n1, float n2, float* rgb, std::size_t k, std::size_t nodes) {
  const float nl = std::max(0.0f, n0 * L.dir[0] + n1 * L.dir[1] + n2 * L.dir[2]);
  const float f = L.ambient + L.diffuse * nl;
  for (int c = 0; c < 3; ++c) rgb[c * nodes + k] = std::min(1.0f, L.base[c] * f);
}

#if defined(__AVX512F__) || defined(__AVX2__)
#if defined(__AVX512F__)
inline VF vsel(VM k, VF a, VF b) { return _mm512_mask_mov_ps(a, k, b); }  // b in the lanes of k
inline VM vexcept(VM a, VM b) { return VM(a & ~b); }
inline VM veither(VM a, VM b) { return VM(a | b); }
#else
inline VF vsel(VM k, VF a, VF b) { return _mm256_blendv_ps(a, b, _mm256_castsi256_ps(k)); }
inline VM vexcept(VM a, VM b) { return _mm256_andnot_si256(b, a); }
inline VM veither(VM a, VM b) { return _mm256_or_si256(a, b); }
#endif

// One vector of nodes k.. in the lanes m: du = p(i+1) - p(i-1), one-sided in
// the lanes eL / eR of i = 0 / i = nx-1 (the centre node replaces the
// missing one and the rest offset is h, not 2h); dv from the rows at k - dn,
// k + up with rest offset sy. XY: the x, y displacements exist (else zero).
struct ShadeVec {
  VF zero, one, three, half, h1, h2, lx, ly, lz, amb, dif, base[3];
  std::size_t nodes;
  float *n0, *n1, *n2, *rgb;
  ShadeVec(const ShadeLight& L, float h, std::size_t nodes_, float* n, float* rgb_)
      : zero(vzero()), one(vset(1.0f)), three(vset(3.0f)), half(vset(0.5f)), h1(vset(h)), h2(vset(2 * h)),
        lx(vset(L.dir[0])), ly(vset(L.dir[1])), lz(vset(L.dir[2])), amb(vset(L.ambient)), dif(vset(L.diffuse)),
        base{vset(L.base[0]), vset(L.base[1]), vset(L.base[2])}, nodes(nodes_), n0(n), n1(n + nodes_),
        n2(n + 2 * nodes_), rgb(rgb_) {}
  template <bool XY>
  [[gnu::always_inline]] inline void operator()(const float* ux, const float* uy, const float* uz, std::size_t k, VM m,
                                                VM eL, VM eR, std::size_t dn, std::size_t up, VF sy) const {
    const VM mL = vexcept(m, eL), mR = vexcept(m, eR);
    auto drow = [&](const float* a) {
      const VF c = vload_m(a + k, m);
      return vsub(vsel(eR, vload_m(a + k + 1, mR), c), vsel(eL, vload_m(a + k - 1, mL), c));
    };
    auto dcol = [&](const float* a) { return vsub(vload_m(a + k + up, m), vload_m(a + k - dn, m)); };
    const VF sx = vsel(veither(eL, eR), h2, h1);
    const VF dux = XY ? vadd(sx, drow(ux)) : sx, duy = XY ? drow(uy) : zero, duz = drow(uz);
    const VF dvx = XY ? dcol(ux) : zero, dvy = XY ? vadd(sy, dcol(uy)) : sy, dvz = dcol(uz);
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
  }
};

// rows 0 and ny-1 (dv one-sided) vector by vector along the row; the
// interior rows as one flat range (no part-empty vector at each row's end)
// when rows are at least a vector wide: a vector then spans at most two rows,
// so its i = 0 / i = nx-1 lanes are those whose column c0 + lane is 0 or nx /
// nx-1
template <bool XY>
void sweep(const ShadeVec& sv, const float* ux, const float* uy, const float* uz, int nx, int ny, std::size_t W, float h) {
  auto row = [&](int j) {
    const std::size_t r = static_cast<std::size_t>(j) * W;
    const std::size_t dn = j > 0 ? W : 0, up = j < ny - 1 ? W : 0;
    const VF sy = vset(static_cast<float>((j < ny - 1) + (j > 0)) * h);
    for (int i = 0; i < nx; i += kVW)
      sv.template operator()<XY>(ux, uy, uz, r + i, vmask_first(nx - i), vmask_range(-i, 1 - i),
                                 vmask_range(nx - 1 - i, nx - i), dn, up, sy);
  };
  row(0);
  row(ny - 1);
  if (nx < kVW) {
    for (int j = 1; j < ny - 1; ++j) row(j);
    return;
  }
  const std::size_t end = static_cast<std::size_t>(ny - 1) * W;
  int c = 0;  // column of k
  const int inx = nx;
  for (std::size_t k = W; k < end; k += kVW) {
    const VM m = vmask_first(static_cast<int>(std::min<std::size_t>(kVW, end - k)));
    const VM eL = veither(vmask_range(-c, 1 - c), vmask_range(inx - c, inx + 1 - c));
    const VM eR = vmask_range(inx - 1 - c, inx - c);
    sv.template operator()<XY>(ux, uy, uz, k, m, eL, eR, W, W, sv.h2);
    c += kVW;
    if (c >= inx) c -= inx;
  }
}
#endif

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
    int i0, i1, j0, j1;
    // rest-position difference of the two x (y) neighbours
    const float sx = neighbours(i, nx_, px_, h, i0, i1), sy = neighbours(j, ny_, py_, h, j0, j1);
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
  // every node, SIMD along the rows (ShadeVec); the height model (no x, y
  // displacements) reads zeros
  const ShadeVec sv(L_, h, nodes, n, rgb);
  const std::size_t W = static_cast<std::size_t>(nx_);
  if (components == 3) sweep<true>(sv, u.x, u.y, u.z, nx_, ny_, W, h);
  else sweep<false>(sv, nullptr, nullptr, u.z, nx_, ny_, W, h);
#endif
}

}  // namespace wavetank::kernels
