// Approximate-arithmetic spring loop (float, full model) for the fused
// stepper's "approximate" mode: the same formulas as bond_simd.hpp's coef3
// with exact 1/l, but
//   il   = rsqrt(l^2) refined by one Newton step  y (1.5 - 0.5 x y^2)
//   1/(l + |D|) = rcp(l + |D|) refined by one Newton step  r (2 - d r)
// and FMAs where they save an operation. AVX-512 (vrsqrt14ps/vrcp14ps,
// relative error < 2^-14, after Newton about 2^-23 plus rounding) or AVX2
// (vrsqrtps/vrcpps, < 1.5 * 2^-12, after Newton about 2^-21); chosen at build
// time from the -march flags, with the correctly rounded scalar formula as the
// portable fallback (then the mode is the exact arithmetic). So every spring
// coefficient differs from the exact one by a few float ulps (the test
// tests/kernels/approx_test.cpp bounds it), not bitwise.
#pragma once
#if defined(__AVX512F__) || defined(__AVX2__)
#include <immintrin.h>
#endif

#include "models/kernels/bond_simd.hpp"

namespace wavetank::kernels {

// Relative error bound of one approximate coefficient against the exact
// float formula (used by the test): Newton leaves ~1.5 e0^2 with e0 = 2^-14
// (AVX-512) or 1.5 * 2^-12 (AVX2), plus ~ 12 roundings of 2^-24.
inline constexpr double approx_coef_rel_err() {
#if defined(__AVX512F__)
  return 1.5 / (16384.0 * 16384.0) + 12.0 / 16777216.0;
#elif defined(__AVX2__)
  return 1.5 * 2.25 / (4096.0 * 4096.0) + 12.0 / 16777216.0;
#else
  return 0.0;
#endif
}

#if defined(__AVX512F__)
using VF = __m512;
constexpr int kVW = 16;
inline VF vset(float a) { return _mm512_set1_ps(a); }
inline VF vload(const float* p) { return _mm512_loadu_ps(p); }
inline void vstore(float* p, VF a) { _mm512_storeu_ps(p, a); }
inline VF vadd(VF a, VF b) { return _mm512_add_ps(a, b); }
inline VF vsub(VF a, VF b) { return _mm512_sub_ps(a, b); }
inline VF vmul(VF a, VF b) { return _mm512_mul_ps(a, b); }
inline VF vfma(VF a, VF b, VF c) { return _mm512_fmadd_ps(a, b, c); }     // a b + c
inline VF vfnma(VF a, VF b, VF c) { return _mm512_fnmadd_ps(a, b, c); }   // c - a b
inline VF vrsqrt(VF a) { return _mm512_maskz_rsqrt14_ps(__mmask16(0xFFFF), a); }  // maskz: GCC 12 warns on the unmasked form
inline VF vrcp(VF a) { return _mm512_maskz_rcp14_ps(__mmask16(0xFFFF), a); }
#elif defined(__AVX2__)
using VF = __m256;
constexpr int kVW = 8;
inline VF vset(float a) { return _mm256_set1_ps(a); }
inline VF vload(const float* p) { return _mm256_loadu_ps(p); }
inline void vstore(float* p, VF a) { _mm256_storeu_ps(p, a); }
inline VF vadd(VF a, VF b) { return _mm256_add_ps(a, b); }
inline VF vsub(VF a, VF b) { return _mm256_sub_ps(a, b); }
inline VF vmul(VF a, VF b) { return _mm256_mul_ps(a, b); }
#if defined(__FMA__)
inline VF vfma(VF a, VF b, VF c) { return _mm256_fmadd_ps(a, b, c); }
inline VF vfnma(VF a, VF b, VF c) { return _mm256_fnmadd_ps(a, b, c); }
#else
inline VF vfma(VF a, VF b, VF c) { return _mm256_add_ps(_mm256_mul_ps(a, b), c); }
inline VF vfnma(VF a, VF b, VF c) { return _mm256_sub_ps(c, _mm256_mul_ps(a, b)); }
#endif
inline VF vrsqrt(VF a) { return _mm256_rsqrt_ps(a); }
inline VF vrcp(VF a) { return _mm256_rcp_ps(a); }
#endif

#if defined(__AVX512F__) || defined(__AVX2__)
// force of springs a = ra[i] -> b = rb[i + boff] for i in [i0, i0 + kVW)
template <bool PAPER>
inline void approx_block(const BondK<float>& K, const float* const* ra, const float* const* rb, int boff, int i,
                         float* const* out) {
  const VF dx = vsub(vload(rb[0] + boff + i), vload(ra[0] + i));
  const VF dy = vsub(vload(rb[1] + boff + i), vload(ra[1] + i));
  const VF dz = vsub(vload(rb[2] + boff + i), vload(ra[2] + i));
  const VF rx = vadd(vset(K.Dx), dx), ry = vadd(vset(K.Dy), dy);
  const VF l2 = vfma(rx, rx, vfma(ry, ry, vmul(dz, dz)));
  const VF y0 = vrsqrt(l2);
  const VF hx = vmul(vset(0.5f), l2);
  const VF il = vmul(y0, vfnma(vmul(hx, y0), y0, vset(1.5f)));
  VF cf;
  if constexpr (PAPER) {
    cf = vmul(vset(K.c), vfnma(vset(K.k2), il, vset(1.0f)));
  } else {
    const VF l = vmul(l2, il);
    const VF dd = vfma(dx, dx, vfma(dy, dy, vmul(dz, dz)));
    const VF num = vfma(vset(2.0f), vfma(vset(K.Dx), dx, vmul(vset(K.Dy), dy)), dd);
    const VF den = vadd(l, vset(K.Dn));
    const VF r0 = vrcp(den);
    const VF r = vmul(r0, vfnma(den, r0, vset(2.0f)));
    cf = vmul(vmul(vset(K.c), vfma(num, r, vset(K.k2))), il);
  }
  vstore(out[0] + i, vmul(cf, rx));
  vstore(out[1] + i, vmul(cf, ry));
  vstore(out[2] + i, vmul(cf, dz));
}
#endif

// springs a = ra[i] -> b = rb[i + boff], i in [i0, i1), into out[c][i]
template <bool PAPER>
inline void approx_run(const BondK<float>& K, const float* const* ra, const float* const* rb, int boff, int i0,
                       int i1, float* const* out) {
  int i = i0;
#if defined(__AVX512F__) || defined(__AVX2__)
  for (; i + kVW <= i1; i += kVW) approx_block<PAPER>(K, ra, rb, boff, i, out);
#endif
  for (; i < i1; ++i) {  // tail (and the portable fallback): exact formula
    const float dx = rb[0][i + boff] - ra[0][i], dy = rb[1][i + boff] - ra[1][i], dz = rb[2][i + boff] - ra[2][i];
    float rx, ry;
    const float cf = coef3<float, 0, PAPER>(K, dx, dy, dz, rx, ry);
    out[0][i] = cf * rx;
    out[1][i] = cf * ry;
    out[2][i] = cf * dz;
  }
}

}  // namespace wavetank::kernels
