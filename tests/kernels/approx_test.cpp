// The fused stepper's approximate arithmetic (models/kernels/approx_simd.hpp:
// rsqrt/rcp + one Newton step, FMAs) against the exact formulas. It is NOT
// bitwise: the bounds below follow from the method.
//  - per spring: |cf_approx - cf| <= (e_N + 24 u) M, with cf evaluated in
//    double from the same float inputs, u = 2^-24, e_N the Newton-refined
//    error of the hardware estimates (approx_coef_rel_err), 24 u a generous
//    first-order count of the ~16 float roundings in either formula, and M
//    the condition scale of the formula (sum of the magnitudes of its terms:
//    c il (|2 D.d| + |d|^2) / (l + |D|) + c |k2| il, paper form c (1 + |k2| il)),
//    since the numerator 2 D.d + |d|^2 may cancel.
//  - one fused step: each node sums 8 springs, so
//    |dv| <= dt/m (8 g_max (e_N + 24 u) + 8 u 8 g_max) + u |v| and
//    |dx| <= dt |dv| + u (|x| + dt |v|) (ulps of the unchanged update), with
//    g_max the largest M |r| over the grid's springs.
#include <gtest/gtest.h>

#include <cmath>

#include "models/grid.hpp"
#include "models/kernels/approx_simd.hpp"
#include "models/kernels/fused_euler.hpp"
#include "models/kernels/sweep.hpp"
#include "models/model.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

constexpr double kU = 1.0 / 16777216.0;  // 2^-24
const double kE = kernels::approx_coef_rel_err() + 24 * kU;

// exact formula in double from float inputs; also the condition scale M
double coef_true(const kernels::BondK<float>& K, bool paper, double dx, double dy, double dz, double& M) {
  const double rx = double(K.Dx) + dx, ry = double(K.Dy) + dy;
  const double l = std::sqrt(rx * rx + ry * ry + dz * dz), il = 1.0 / l;
  if (paper) {
    M = std::abs(double(K.c)) * (1.0 + std::abs(double(K.k2)) * il);
    return double(K.c) * (1.0 - double(K.k2) * il);
  }
  const double dd = dx * dx + dy * dy + dz * dz, dD = 2.0 * (double(K.Dx) * dx + double(K.Dy) * dy);
  const double den = l + double(K.Dn);
  M = std::abs(double(K.c)) * il * ((std::abs(dD) + dd) / den + std::abs(double(K.k2)));
  return double(K.c) * ((dD + dd) / den + double(K.k2)) * il;
}

TEST(ApproxArithmetic, SpringCoefficientsWithinTheNewtonBound) {
  for (const char* stretch : {"stable", "paper"}) {
    const Scene sc = test::scene_from("[grid]\nnx = 8\nny = 8\n", {std::string("model.stretch=\"") + stretch + "\"",
                                                                  "model.s=0.8"});
    const ModelParams& p = sc.params;
    const kernels::Bonds<float> bonds(p);
    const int n = 4099;  // odd: vector body and scalar tail
    const auto d = test::random_vector<float>(3 * n, 0.3 * p.h, 5);
    std::vector<float> zero(3 * n, 0.0f), out(3 * n);
    const float* ra[3] = {zero.data(), zero.data() + n, zero.data() + 2 * n};
    const float* rb[3] = {d.data(), d.data() + n, d.data() + 2 * n};
    float* o[3] = {out.data(), out.data() + n, out.data() + 2 * n};
    int differ = 0;
    for (const kernels::BondK<float>* K : {&bonds.E, &bonds.N, &bonds.NE, &bonds.NW}) {
      if (p.paper_stretch) kernels::approx_run<true>(*K, ra, rb, 0, 0, n, o);
      else kernels::approx_run<false>(*K, ra, rb, 0, 0, n, o);
      for (int i = 0; i < n; ++i) {
        const double dx = d[i], dy = d[n + i], dz = d[2 * n + i];
        double M;
        const double cf = coef_true(*K, p.paper_stretch, dx, dy, dz, M);
        const double r[3] = {double(K->Dx) + dx, double(K->Dy) + dy, dz};
        float rx, ry;
        const float cfe = p.paper_stretch ? kernels::coef3<float, 0, true>(*K, d[i], d[n + i], d[2 * n + i], rx, ry)
                                          : kernels::coef3<float, 0, false>(*K, d[i], d[n + i], d[2 * n + i], rx, ry);
        for (int c = 0; c < 3; ++c) {
          // force component = cf r_c: one more rounding (u) on top of cf's error
          const double bound = (kE + kU) * M * std::abs(r[c]) + 1e-30;
          ASSERT_LE(std::abs(double(o[c][i]) - cf * r[c]), bound) << stretch << " spring " << i << " comp " << c;
          differ += o[c][i] != float(cfe * (c == 0 ? rx : c == 1 ? ry : float(dz)));
        }
      }
    }
#if defined(__AVX512F__) || defined(__AVX2__)
    EXPECT_GT(differ, 0) << "the approximate path must really run here";
#endif
  }
}

TEST(ApproxArithmetic, OneFusedStepWithinTheSummedBound) {
  for (const char* stretch : {"stable", "paper"}) {
    const Scene sc = test::scene_from("[grid]\nnx = 50\nny = 50\n", {std::string("model.stretch=\"") + stretch + "\""});
    SpringMassModel<float> m(sc);
    const std::size_t nd = m.ndof();
    AlignedVector<float> y = test::random_vector<float>(2 * nd, 0.3, 11);
    m.project(0.0, y.data(), y.data() + nd);
    AlignedVector<float> ya = y;
    const double dt = sc.time.dt;
    kernels::FusedSymplecticEuler<float> ex, ap;
    ex.init(m, 1);
    ap.init(m, 1, kernels::Arithmetic::approximate);
    ex.step(y.data(), y.data() + nd, dt, 1);
    ap.step(ya.data(), ya.data() + nd, dt, 1);
    // g_max over the grid's springs at the start state (x of the approximate copy is the new x; use y0)
    AlignedVector<float> y0 = test::random_vector<float>(2 * nd, 0.3, 11);
    m.project(0.0, y0.data(), y0.data() + nd);
    const ModelParams& p = m.params();
    const std::size_t n = m.nodes();
    double gmax = 0;
    for_each_spring(p, [&](const Spring& s) {
      kernels::BondK<float> K = kernels::make_bond<float>(p, s.dx, s.dy, s.factor);
      const double dx = double(y0[s.b]) - y0[s.a], dy = double(y0[n + s.b]) - y0[n + s.a];
      const double dz = double(y0[2 * n + s.b]) - y0[2 * n + s.a];
      double M;
      coef_true(K, p.paper_stretch, dx, dy, dz, M);
      gmax = std::max(gmax, M * std::sqrt((K.Dx + dx) * (K.Dx + dx) + (K.Dy + dy) * (K.Dy + dy) + dz * dz));
    });
    const double dvb = dt / p.m * (8 * gmax * kE + 64 * kU * gmax);
    int differ = 0;
    for (std::size_t q = 0; q < nd; ++q) {
      const double v = std::abs(double(y[nd + q])), x = std::abs(double(y[q]));
      const double bv = dvb + kU * v, bx = dt * bv + kU * (x + dt * v);
      ASSERT_LE(std::abs(double(ya[nd + q]) - y[nd + q]), bv) << stretch << " v " << q;
      ASSERT_LE(std::abs(double(ya[q]) - y[q]), bx) << stretch << " x " << q;
      differ += ya[q] != y[q];
    }
    EXPECT_GT(gmax, 0.1);  // a strained grid, not a resting one
#if defined(__AVX512F__) || defined(__AVX2__)
    EXPECT_GT(differ, 0);
#endif
  }
}

}  // namespace
}  // namespace wavetank
