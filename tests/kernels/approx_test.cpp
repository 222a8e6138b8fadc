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
#include <limits>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "models/grid.hpp"
#include "models/kernels/approx_simd.hpp"
#include "integrators/fused/fused_euler.hpp"
#include "models/kernels/sweep.hpp"
#include "models/spring_mass.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

constexpr double kU = 1.0 / 16777216.0;  // 2^-24
const double kE = kernels::approx_coef_rel_err() + 24 * kU;
// estimate arithmetic (no Newton step): il carries the estimate's relative
// error e0; the stable form's l = l^2 il and rcp(l + |D|) add e0 each, so the
// coefficient is within 3 e0 of the exact one (first order), plus the roundings
const double kEst = 3 * kernels::approx_estimate_rel_err() + 24 * kU;

// exact formula in double from float inputs; also the condition scale M
double coef_true(const kernels::BondK<float>& K, bool paper, double dx, double dy, double dz, double& M) {
  const double rx = double(K.Dx) + dx, ry = double(K.Dy) + dy;
  const double l = std::sqrt(rx * rx + ry * ry + dz * dz), il = 1.0 / l;
  const double k2 = paper ? K.L : K.slack;
  if (paper) {
    M = std::abs(double(K.c)) * (1.0 + std::abs(k2) * il);
    return double(K.c) * (1.0 - k2 * il);
  }
  const double dd = dx * dx + dy * dy + dz * dz, dD = 2.0 * (double(K.Dx) * dx + double(K.Dy) * dy);
  const double den = l + double(K.Dn);
  M = std::abs(double(K.c)) * il * ((std::abs(dD) + dd) / den + std::abs(k2));
  return double(K.c) * ((dD + dd) / den + k2) * il;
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
      if (p.paper_stretch) kernels::approx_run<kernels::Stretch::paper>(*K, ra, rb, 0, 0, n, o);
      else kernels::approx_run<kernels::Stretch::stable>(*K, ra, rb, 0, 0, n, o);
      for (int i = 0; i < n; ++i) {
        const double dx = d[i], dy = d[n + i], dz = d[2 * n + i];
        double M;
        const double cf = coef_true(*K, p.paper_stretch, dx, dy, dz, M);
        const double r[3] = {double(K->Dx) + dx, double(K->Dy) + dy, dz};
        float rx, ry;
        using kernels::InvSqrt, kernels::Stretch;
        const float cfe = p.paper_stretch
                              ? kernels::coef3<float, InvSqrt::exact, Stretch::paper>(*K, d[i], d[n + i], d[2 * n + i], rx, ry)
                              : kernels::coef3<float, InvSqrt::exact, Stretch::stable>(*K, d[i], d[n + i], d[2 * n + i], rx, ry);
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

// One fused step, exact against approximate arithmetic, from the same random
// strained state; returns how many values differ (the approximate path must
// really run). The single-pass kernel (approx_step.hpp) also leaves the
// stiffness c out of the springs and applies dt c / m once per node, and
// sums the eight springs in another order: the 8 u 8 g_max term covers the
// sum's roundings in either order, and (1 - dt gamma/m) v + (dt c/m) s
// rounds the two constants and the product once more than the reference's
// update: 3 u |v| + u dt/m 8 g_max.
int one_step_within_bound(const std::string& toml, const std::vector<std::string>& ov, int threads,
                          kernels::Arithmetic arith = kernels::Arithmetic::approximate) {
  const Scene sc = test::scene_from(toml, ov);
  SpringMassModel<float> m(sc);
  const std::size_t nd = m.ndof();
  AlignedVector<float> y0 = test::random_vector<float>(2 * nd, 0.3, 11);
  m.project(0.0, y0.data(), y0.data() + nd);
  AlignedVector<float> y = y0, ya = y0;
  const double dt = sc.time.dt;
  kernels::FusedSymplecticEuler<float> ex, ap;
  ex.init(m, 1);
  ap.init(m, threads, arith);
  // narrow grids run the Newton-refined two-pass sweep for estimate too
  const bool est = arith == kernels::Arithmetic::estimate && sc.params.nx >= 2 * kernels::kVW;
  const double ke = est ? kEst : kE;
  ex.step(y.data(), y.data() + nd, dt, 1);
  ap.step(ya.data(), ya.data() + nd, dt, 1);
  // g_max over the grid's springs at the start state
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
  EXPECT_GT(gmax, 0.1);  // a strained grid, not a resting one
  const double dvb = dt / p.m * (8 * gmax * ke + 64 * kU * gmax + 8 * kU * gmax);
  int differ = 0;
  for (std::size_t q = 0; q < nd; ++q) {
    const double v = std::abs(double(y[nd + q])), x = std::abs(double(y[q]));
    const double bv = dvb + 3 * kU * v, bx = dt * bv + kU * (x + dt * v);
    EXPECT_LE(std::abs(double(ya[nd + q]) - y[nd + q]), bv) << toml << " v " << q;
    EXPECT_LE(std::abs(double(ya[q]) - y[q]), bx) << toml << " x " << q;
    if (std::abs(double(ya[nd + q]) - y[nd + q]) > bv) return -1;
    differ += ya[q] != y[q];
  }
  return differ;
}

TEST(ApproxArithmetic, OneFusedStepWithinTheSummedBound) {
  const std::string g50 = "[grid]\nnx = 50\nny = 50\n";
  const std::string island = "\n[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [20.0, 30.0]\nradius = 4.0\n";
  struct C {
    std::string toml;
    std::vector<std::string> ov;
    int threads;
  } cases[] = {
      {g50, {"model.stretch=\"stable\""}, 1},
      {g50, {"model.stretch=\"paper\""}, 1},
      {g50, {"model.s=0.8", "boundary.kind=\"vertical\""}, 2},  // two chunks: front and last rows
      {g50 + island, {"grid.diagonals=false"}, 1},
      {"[grid]\nnx = 64\nny = 9\n", {"boundary.kind=\"vertical\""}, 2},  // rows a multiple of W: the Q flush
      {g50, {"boundary.kind=\"free\""}, 2},  // nothing held: the top row moves (no all-fixed shortcut)
      {"[grid]\nnx = 33\nny = 40\n", {}, 1},      // just over 2 W (AVX-512)
      {"[grid]\nnx = 17\nny = 12\n", {}, 1},      // narrow: the two-pass approximate sweep
      {"[grid]\nnx = 1030\nny = 7\n", {}, 2},     // one-row blocks (ping-pong rows)
      {"[grid]\nnx = 1030\nny = 7\n", {"model.stretch=\"paper\""}, 1},
  };
  for (const C& c : cases)
    for (const auto arith : {kernels::Arithmetic::approximate, kernels::Arithmetic::estimate}) {
      const int d = one_step_within_bound(c.toml, c.ov, c.threads, arith);
      EXPECT_GE(d, 0) << c.toml;
#if defined(__AVX512F__) || defined(__AVX2__)
      EXPECT_GT(d, 0) << c.toml;
#endif
    }
}

#if defined(__AVX512F__) || defined(__AVX2__)
// The estimate-only spring formula against the exact one: within 3 e0 of the
// condition scale, and really coarser than the Newton-refined one (else the
// mode would be mislabelled); at rest the paper's stretch keeps a pre-tension
// of at most c e0 |D| / |D| = c e0 (docs/theory.md, section 5).
TEST(ApproxArithmetic, EstimateSpringsWithinTheEstimateBound) {
  for (const bool paper : {false, true}) {
    const Scene sc = test::scene_from("[grid]\nnx = 8\nny = 8\n", {paper ? "model.stretch=\"paper\"" : "model.stretch=\"stable\"",
                                                                  "model.s=0.9"});
    const kernels::Bonds<float> bonds(sc.params);
    const int n = 4096;
    const auto d = test::random_vector<float>(3 * n, 0.3 * sc.params.h, 9);
    double worst = 0;
    for (const kernels::BondK<float>* K : {&bonds.E, &bonds.N, &bonds.NE, &bonds.NW}) {
      const kernels::ApproxFam F = kernels::approx_fam(*K, paper ? kernels::Stretch::paper : kernels::Stretch::stable);
      for (int i = 0; i + kernels::kVW <= n; i += kernels::kVW) {
        kernels::VF g[3];
        const kernels::VF dx = kernels::vload(d.data() + i), dy = kernels::vload(d.data() + n + i),
                          dz = kernels::vload(d.data() + 2 * n + i);
        using kernels::InvSqrt, kernels::Stretch;
        if (paper) kernels::approx_spring<true, true, Stretch::paper, InvSqrt::estimate>(F, dx, dy, dz, g[0], g[1], g[2]);
        else kernels::approx_spring<true, true, Stretch::stable, InvSqrt::estimate>(F, dx, dy, dz, g[0], g[1], g[2]);
        alignas(64) float out[3][kernels::kVW];
        for (int c = 0; c < 3; ++c) kernels::vstore(out[c], g[c]);
        for (int l = 0; l < kernels::kVW; ++l) {
          double M;
          const double ddx = d[i + l], ddy = d[n + i + l], ddz = d[2 * n + i + l];
          const double cf = coef_true(*K, paper, ddx, ddy, ddz, M) / K->c;  // g leaves c out
          const double r[3] = {double(K->Dx) + ddx, double(K->Dy) + ddy, ddz};
          for (int c = 0; c < 3; ++c) {
            const double err = std::abs(double(out[c][l]) - cf * r[c]);
            ASSERT_LE(err, (kEst + kU) * M / K->c * std::abs(r[c]) + 1e-30) << paper << " " << i + l;
            worst = std::max(worst, err / (M / K->c * std::abs(r[c]) + 1e-30));
          }
        }
      }
    }
    EXPECT_GT(worst, 2 * kE) << "the estimate must be coarser than the Newton-refined form";
  }
  // rest pre-tension of the paper's stretch with the estimate: c (1 - |D| il)
  for (const float L : {1.0f, std::sqrt(2.0f)}) {
    alignas(64) float y[kernels::kVW];
    kernels::vstore(y, kernels::vrsqrt(kernels::vset(L * L)));
    EXPECT_LE(std::abs(1.0 - double(L) * y[0]), kernels::approx_estimate_rel_err());
  }
}
#endif

// Chunking must not change the approximate kernel's values: every spring is
// formed by the same function from the same inputs whether inside a block, in
// a chunk's front row or in its last row (made before the barrier), so one
// and two threads agree bitwise, step after step.
TEST(ApproxArithmetic, ThreadsAndBlocksDoNotChangeTheValues) {
  for (const char* toml : {"[grid]\nnx = 50\nny = 50\n", "[grid]\nnx = 1030\nny = 9\n",
                           "[grid]\nnx = 40\nny = 61\n"}) {
    const Scene sc = test::scene_from(toml, {"boundary.kind=\"vertical\""});
    SpringMassModel<float> m(sc);
    const std::size_t nd = m.ndof();
    AlignedVector<float> y1 = test::random_vector<float>(2 * nd, 0.2, 3);
    m.project(0.0, y1.data(), y1.data() + nd);
    AlignedVector<float> y2 = y1;
    kernels::FusedSymplecticEuler<float> a, b;
    a.init(m, 1, kernels::Arithmetic::approximate);
    b.init(m, 2, kernels::Arithmetic::approximate);
    a.step(y1.data(), y1.data() + nd, sc.time.dt, 25);
    b.step(y2.data(), y2.data() + nd, sc.time.dt, 25);
    for (std::size_t q = 0; q < 2 * nd; ++q) ASSERT_EQ(y1[q], y2[q]) << toml << " value " << q;
  }
}

// The approximate and estimate arithmetic flush float subnormals to zero
// (FTZ and DAZ, fused_euler.cpp's FlushSubnormals): a resting grid whose only
// non-zero values are subnormal (|u| < 2^-126) steps to exactly zero, where
// the exact arithmetic keeps them as the reference does. The caller's MXCSR
// is restored, and so is every OpenMP worker's: an exact two-thread step
// after an approximate one still keeps the subnormals in the worker's rows.
TEST(ApproxArithmetic, SubnormalsAreFlushedOnlyInsideTheFastArithmetic) {
#if defined(__SSE__)
  const Scene sc = test::scene_from("[grid]\nnx = 50\nny = 50\n", {"boundary.kind=\"vertical\""});
  SpringMassModel<float> m(sc);
  const std::size_t nd = m.ndof(), n = m.nodes();
  AlignedVector<float> y0(2 * nd, 0.0f);
  const float tiny = 3e-39f;  // subnormal
  ASSERT_LT(tiny, std::numeric_limits<float>::min());
  for (const std::size_t k : {std::size_t(7 * 50 + 20), std::size_t(40 * 50 + 30)}) {  // one node in each thread's rows
    y0[2 * n + k] = tiny;       // z
    y0[nd + 2 * n + k] = tiny;  // v_z
  }
  const unsigned mode = 0xFFC0u;  // MXCSR without the sticky exception flags
  const unsigned csr = _mm_getcsr() & mode;
  for (const int threads : {1, 2}) {
    for (const auto arith : {kernels::Arithmetic::approximate, kernels::Arithmetic::estimate}) {
      AlignedVector<float> y = y0;
      kernels::FusedSymplecticEuler<float> ap;
      ap.init(m, threads, arith);
      ap.step(y.data(), y.data() + nd, sc.time.dt, 1);
      EXPECT_EQ(_mm_getcsr() & mode, csr) << "the caller's floating-point mode must come back";
      for (std::size_t q = 0; q < 2 * nd; ++q) ASSERT_EQ(y[q], 0.0f) << threads << " threads, value " << q;
    }
    AlignedVector<float> ye = y0, yr = y0;
    kernels::FusedSymplecticEuler<float> ex, ex1;
    ex.init(m, threads);
    ex1.init(m, 1);
    ex.step(ye.data(), ye.data() + nd, sc.time.dt, 1);
    ex1.step(yr.data(), yr.data() + nd, sc.time.dt, 1);
    int kept = 0;
    for (std::size_t q = 0; q < 2 * nd; ++q) {
      ASSERT_EQ(ye[q], yr[q]) << threads << " threads, value " << q;
      kept += ye[q] != 0.0f;
    }
    EXPECT_GE(kept, 4) << "the exact arithmetic keeps the subnormal z and v_z of both nodes";
  }
#else
  GTEST_SKIP() << "no SSE control register on this target";
#endif
}

// Where the state lies (ApproxWork::place picks the ring's layout from the
// state's addresses) must not change the values: the same state stepped at
// five places in memory comes out bitwise the same.
TEST(ApproxArithmetic, StatePlacementDoesNotChangeTheValues) {
  const Scene sc = test::scene_from("[grid]\nnx = 50\nny = 50\n", {"model.stretch=\"paper\""});
  SpringMassModel<float> m(sc);
  const std::size_t nd = m.ndof();
  AlignedVector<float> y0 = test::random_vector<float>(2 * nd, 0.2, 5);
  m.project(0.0, y0.data(), y0.data() + nd);
  kernels::FusedSymplecticEuler<float> ap;
  ap.init(m, 1, kernels::Arithmetic::approximate);
  AlignedVector<float> first;
  for (const std::size_t off : {0, 16, 101, 512, 999}) {
    AlignedVector<float> buf(2 * nd + 1024, 0.0f);
    float* y = buf.data() + off;
    std::copy(y0.begin(), y0.end(), y);
    ap.step(y, y + nd, sc.time.dt, 10);
    if (first.empty()) first.assign(y, y + 2 * nd);
    for (std::size_t q = 0; q < 2 * nd; ++q) ASSERT_EQ(y[q], first[q]) << "offset " << off << " value " << q;
  }
}

// Many steps: the approximate trajectory stays within a bound that grows
// linearly with the step count (the per-step bound of the test above times
// the steps, times 4 for the growth of a perturbation of a stable scheme over
// 200 steps at dt well inside the stability limit), and conserves the
// up-down symmetry of a centred kick to the same order.
TEST(ApproxArithmetic, TrajectoryStaysCloseOverManySteps) {
  const Scene sc = test::scene_from(
      "[grid]\nnx = 50\nny = 50\n[[disturbance]]\nkind = \"velocity\"\nt = 0.0\ncenter = [24.5, 24.5]\n"
      "radius = 3.0\namplitude = 0.5\n");
  SpringMassModel<float> m(sc);
  const std::size_t nd = m.ndof();
  AlignedVector<float> ye(2 * nd, 0.0f);
  m.apply_impulse(0, ye.data(), ye.data() + nd);
  AlignedVector<float> ya = ye;
  kernels::FusedSymplecticEuler<float> ex, ap;
  ex.init(m, 1);
  ap.init(m, 1, kernels::Arithmetic::approximate);
  const int steps = 200;
  ex.step(ye.data(), ye.data() + nd, sc.time.dt, steps);
  ap.step(ya.data(), ya.data() + nd, sc.time.dt, steps);
  double err = 0, zmax = 0;
  const std::size_t n = m.nodes();
  for (std::size_t k = 0; k < n; ++k) {
    err = std::max(err, std::abs(double(ya[2 * n + k]) - ye[2 * n + k]));
    zmax = std::max(zmax, std::abs(double(ye[2 * n + k])));
  }
  // per step: |dx| <~ dt^2/m 8 g_max e with g_max ~ c z_max (one spring's pull)
  const double per_step = sc.time.dt * sc.time.dt / sc.params.m * 8 * sc.params.c * zmax * (kE + 80 * kU);
  EXPECT_GT(zmax, 0.05);
  EXPECT_LE(err, 4.0 * steps * per_step) << "zmax " << zmax;
  EXPECT_GT(err, 0.0);
}

}  // namespace
}  // namespace wavetank
