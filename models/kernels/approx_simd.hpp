// Approximate-arithmetic springs (float, full model) for the fused stepper's
// "approximate" and "estimate" modes (approx_spring; the two-pass sweep's
// approx_run and the single pass of approx_step.hpp both use it): the same
// formulas as spring_formula.hpp's coef3 with exact 1/l, but
//   il   = rsqrt(l^2) refined by one Newton step  y (1.5 - 0.5 x y^2)
//   1/(l + |D|) = rcp(l + |D|) refined by one Newton step  r (2 - d r)
// (with the factors 0.5 / 2 folded into the constants), or for "estimate"
// the hardware estimates alone, and FMAs where they save an operation. AVX-512 (vrsqrt14ps/vrcp14ps,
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
#include <cstdint>
#include <cstring>

#include "models/kernels/spring_formula.hpp"

namespace wavetank::kernels {

// Relative error bound of one approximate coefficient against the exact
// float formula (used by the test): the Newton steps leave ~1.5 e0^2 (rsqrt)
// + e0^2 (rcp) with e0 = 2^-14 (AVX-512) or 1.5 * 2^-12 (AVX2), plus ~ 12
// roundings of 2^-24.
inline constexpr double approx_coef_rel_err() {
#if defined(__AVX512F__)
  return 2.5 / (16384.0 * 16384.0) + 12.0 / 16777216.0;
#elif defined(__AVX2__)
  return 2.5 * 2.25 / (4096.0 * 4096.0) + 12.0 / 16777216.0;
#else
  return 0.0;
#endif
}

// Relative error bound of the hardware estimates alone (Arithmetic::estimate):
// e0 = 2^-14 (AVX-512) or 1.5 * 2^-12 (AVX2).
inline constexpr double approx_estimate_rel_err() {
#if defined(__AVX512F__)
  return 1.0 / 16384.0;
#elif defined(__AVX2__)
  return 1.5 / 4096.0;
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
// masks of the first rem lanes, masked loads (fault-free) and stores
using VM = __mmask16;
inline VM vmask_first(int rem) { return rem >= 16 ? VM(0xFFFF) : rem <= 0 ? VM(0) : VM((1u << rem) - 1u); }
inline VF vload_m(const float* p, VM m) { return _mm512_maskz_loadu_ps(m, p); }
inline void vstore_m(float* p, VM m, VF a) { _mm512_mask_storeu_ps(p, m, a); }
inline VF vzero() { return _mm512_setzero_ps(); }
inline VF vand(VF a, VF bits) {
  return _mm512_castsi512_ps(_mm512_and_epi32(_mm512_castps_si512(a), _mm512_castps_si512(bits)));
}
// [prev[W-1], cur[0], ..., cur[W-2]]: the lane to the left of each of cur's (maskz: GCC 12 warns on the unmasked form)
inline VF vshift_in(VF prev, VF cur) {
  return _mm512_castsi512_ps(_mm512_maskz_alignr_epi32(__mmask16(0xFFFF), _mm512_castps_si512(cur), _mm512_castps_si512(prev), 15));
}
// [prev[W-2], prev[W-1], cur[0], ..., cur[W-3]]
inline VF vshift2_in(VF prev, VF cur) {
  return _mm512_castsi512_ps(_mm512_maskz_alignr_epi32(__mmask16(0xFFFF), _mm512_castps_si512(cur), _mm512_castps_si512(prev), 14));
}
// lanes [lo, hi)
inline VM vmask_range(int lo, int hi) { return VM(vmask_first(hi) & ~vmask_first(lo)); }
// a b + c in the lanes of k, 0 elsewhere (held components of constrained nodes)
inline constexpr bool kHoldInPass = true;
inline VF vfma_keep(VM k, VF a, VF b, VF c) { return _mm512_maskz_fmadd_ps(k, a, b, c); }
// the 16 bits of a bit array at bit k (the array padded by 4 bytes)
inline VM bits16(const unsigned char* b, std::size_t k) {
  std::uint32_t w;
  std::memcpy(&w, b + k / 8, 4);
  return VM((w >> (k % 8)) & 0xFFFFu);
}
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
using VM = __m256i;
inline VM vmask_first(int rem) {
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(rem), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
}
inline VF vload_m(const float* p, VM m) { return _mm256_maskload_ps(p, m); }
inline void vstore_m(float* p, VM m, VF a) { _mm256_maskstore_ps(p, m, a); }
inline VF vzero() { return _mm256_setzero_ps(); }
inline VF vand(VF a, VF bits) { return _mm256_and_ps(a, bits); }
inline VF vshift_in(VF prev, VF cur) {
  const __m256 t = _mm256_permute2f128_ps(prev, cur, 0x21);  // [prev hi | cur lo]
  return _mm256_castsi256_ps(_mm256_alignr_epi8(_mm256_castps_si256(cur), _mm256_castps_si256(t), 12));
}
inline VF vshift2_in(VF prev, VF cur) {
  const __m256 t = _mm256_permute2f128_ps(prev, cur, 0x21);
  return _mm256_castsi256_ps(_mm256_alignr_epi8(_mm256_castps_si256(cur), _mm256_castps_si256(t), 8));
}
inline VM vmask_range(int lo, int hi) { return _mm256_andnot_si256(vmask_first(lo), vmask_first(hi)); }
inline constexpr bool kHoldInPass = false;  // held nodes: re-imposed after each block
inline VF vfma_keep(VM, VF a, VF b, VF c) { return vfma(a, b, c); }
inline VM bits16(const unsigned char*, std::size_t) { return vmask_first(kVW); }
#endif

#if defined(__AVX512F__) || defined(__AVX2__)
// Constants of one spring family for approx_spring (halved / doubled so the
// Newton steps need no 0.5 factors: powers of two, exact).
struct ApproxFam {
  float Dx, Dy, Dn2, hk2;  // Dn2 = 2|D|, hk2 = k2 / 2 (k2 of BondK: s|D| paper, (1 - s)|D| stable)
  float Dn, k2;            // unscaled, for the estimate-only form (u = il)
};
inline ApproxFam approx_fam(const BondK<float>& K, Stretch s) {
  return {K.Dx, K.Dy, 2.0f * K.Dn, 0.5f * K.k2(s), K.Dn, K.k2(s)};
}

// One SIMD vector of springs with displacement difference d = u_b - u_a:
// g = coef / c * r (the stiffness c is left out: the fused stepper applies it
// once per node), r = D + d. AX / AY: the family's Dx / Dy is non-zero (adding
// a zero is skipped; the values are the same). Formulas, u = 2 il:
//   l^2 = rx^2 + ry^2 + dz^2,  y0 = rsqrt(l^2),  u = y0 (3 - l^2 y0^2)
//   paper:  coef/c = 1 - (k2/2) u = 1 - ((k2/2) y0) (3 - l^2 y0^2)
//   stable: num = dx (rx + Dx) + dy (ry + Dy) + dz^2   (= 2 D.d + |d|^2)
//           den2 = l^2 u + 2|D| (= 2 (l + |D|)),  q = rcp(den2) (2 - den2 rcp)
//           coef/c = (num q + k2/2) u
// A = InvSqrt::estimate: the hardware estimates alone, no Newton step (u = y0 = il,
// q = rcp(l + |D|)): the modern form of the paper's fast inverse square root,
// relative error < e0 (approx_estimate_rel_err). MASK: coef and-ed with keep
// (absent springs become exact zeros).
template <bool AX, bool AY, Stretch S, InvSqrt A = InvSqrt::approximate, bool MASK = false>
[[gnu::always_inline]] inline void approx_spring(const ApproxFam& K, VF dx, VF dy, VF dz, VF& gx, VF& gy, VF& gz,
                                                 VF keep = VF{}) {
  static_assert(uses_hardware_estimates(A), "approx_spring is the hardware-estimate arithmetic");
  constexpr bool PAPER = S == Stretch::paper, EST = A == InvSqrt::estimate;
  const VF rx = AX ? vadd(vset(K.Dx), dx) : dx;
  const VF ry = AY ? vadd(vset(K.Dy), dy) : dy;
  const VF dz2 = vmul(dz, dz);
  const VF l2 = vfma(rx, rx, vfma(ry, ry, dz2));
  const VF y0 = vrsqrt(l2);
  const float k2 = EST ? K.k2 : K.hk2, Dn = EST ? K.Dn : K.Dn2;
  VF cf;
  if constexpr (PAPER && !EST) {
    // 1 - (k2/2) y0 (3 - l^2 y0^2) with (k2/2) y0 formed beside y0^2: one
    // dependent operation fewer after the estimate than forming u first
    // (measured 7 % off the 50 x 50 single-pass step)
    cf = vfnma(vmul(vset(k2), y0), vfnma(l2, vmul(y0, y0), vset(3.0f)), vset(1.0f));
  } else if constexpr (PAPER) {
    cf = vfnma(vset(k2), y0, vset(1.0f));
  } else {
    // Newton: u = 2 il with the halved / doubled constants; estimate: u = il, unscaled
    const VF u = EST ? y0 : vmul(y0, vfnma(l2, vmul(y0, y0), vset(3.0f)));
    const VF ax = AX ? vadd(rx, vset(K.Dx)) : dx;
    const VF ay = AY ? vadd(ry, vset(K.Dy)) : dy;
    const VF num = vfma(dx, ax, vfma(dy, ay, dz2));
    const VF den = vfma(l2, u, vset(Dn));  // (l + |D|), doubled with Newton
    const VF q0 = vrcp(den);
    const VF q = EST ? q0 : vmul(q0, vfnma(den, q0, vset(2.0f)));
    cf = vmul(vfma(num, q, vset(k2)), u);
  }
  if constexpr (MASK) cf = vand(cf, keep);
  gx = vmul(cf, rx);
  gy = vmul(cf, ry);
  gz = vmul(cf, dz);
}

// force of springs a = ra[i] -> b = rb[i + boff] for the lanes m of [i, i + kVW)
template <Stretch S, bool MASKED>
[[gnu::always_inline]] inline void approx_block(const BondK<float>& K, const ApproxFam& F, const float* const* ra,
                                                const float* const* rb, int boff, int i, VM m, float* const* out) {
  auto ld = [&](const float* p) { return MASKED ? vload_m(p, m) : vload(p); };
  const VF dx = vsub(ld(rb[0] + boff + i), ld(ra[0] + i));
  const VF dy = vsub(ld(rb[1] + boff + i), ld(ra[1] + i));
  const VF dz = vsub(ld(rb[2] + boff + i), ld(ra[2] + i));
  VF gx, gy, gz;
  approx_spring<true, true, S>(F, dx, dy, dz, gx, gy, gz);
  const VF c = vset(K.c);
  if constexpr (MASKED) {
    vstore_m(out[0] + i, m, vmul(c, gx));
    vstore_m(out[1] + i, m, vmul(c, gy));
    vstore_m(out[2] + i, m, vmul(c, gz));
  } else {
    vstore(out[0] + i, vmul(c, gx));
    vstore(out[1] + i, vmul(c, gy));
    vstore(out[2] + i, vmul(c, gz));
  }
}
#endif

// springs a = ra[i] -> b = rb[i + boff], i in [i0, i1), into out[c][i]
template <Stretch S>
inline void approx_run(const BondK<float>& K, const float* const* ra, const float* const* rb, int boff, int i0,
                       int i1, float* const* out) {
  int i = i0;
#if defined(__AVX512F__) || defined(__AVX2__)
  const ApproxFam F = approx_fam(K, S);  // the scaled constants, once a run
  for (; i + kVW <= i1; i += kVW) approx_block<S, false>(K, F, ra, rb, boff, i, vmask_first(kVW), out);
  if (i < i1) approx_block<S, true>(K, F, ra, rb, boff, i, vmask_first(i1 - i), out);  // masked tail
  i = i1;
#endif
  for (; i < i1; ++i) {  // the portable fallback: exact formula
    const float dx = rb[0][i + boff] - ra[0][i], dy = rb[1][i + boff] - ra[1][i], dz = rb[2][i + boff] - ra[2][i];
    float rx, ry;
    const float cf = coef3<float, InvSqrt::exact, S>(K, dx, dy, dz, rx, ry);
    out[0][i] = cf * rx;
    out[1][i] = cf * ry;
    out[2][i] = cf * dz;
  }
}

}  // namespace wavetank::kernels
