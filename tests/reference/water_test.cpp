// Water and ocean references: the 2-D FFT synthesis of a Gaussian hump
// against the direct Hankel quadrature (GSL), standing-wave periods in a
// reflecting basin, the gravity-capillary minimum phase speed, and the
// Tessendorf ocean's sampled spectrum and seeding.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "reference/cauchy_poisson.hpp"
#include "reference/fftw_plan.hpp"
#include "reference/linear_reference.hpp"
#include "reference/ocean.hpp"
#include "tests/reference/ref_util.hpp"

namespace wavetank {
namespace {

TEST(Water, FftSynthesisOfGaussianHumpMatchesHankelQuadrature) {
  // 128^2 periodic, 1 cm per h, R = 3 cm, depth 5 cm; hump at rest. The
  // periodic synthesis is the sum of the free-space solution's images 1.28 m
  // apart; the finite-depth kernel of omega^2 ~ k tanh(k d) decays like
  // e^{-pi r / (2 d)}, so a shallow basin (d = 5 cm: e^-40 at the images)
  // makes the image sum negligible (at d = 0.5 m it is ~1e-3).
  const Scene sc = test::scene_from(
      "[grid]\nnx = 128\nny = 128\n[model]\nkind = \"height\"\ngamma = 0.0\n[boundary]\nkind = \"periodic\"\n"
      "[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n[time]\nt_end = 1.0\n"
      "[[disturbance]]\nkind = \"position\"\ncenter = [64.0, 64.0]\nradius = 3.0\namplitude = 1.0\ncutoff = 30.0\n");
  WaterMapping wm;
  wm.metres_per_h = 0.01;
  wm.seconds_per_unit = 1.0;
  wm.depth_m = 0.05;
  LinearReference ref(sc, ReferenceKind::water, wm);
  std::vector<double> z(sc.params.nodes()), vz(z);
  for (double t : {0.0, 0.1, 0.25}) {
    ref.state_at(t, z.data(), vz.data());
    double err = 0;
    for (int i = 64; i < 104; i += 2) {  // r <= 0.4 m: >= 0.88 m from every image
      const double r = (i - 64) * 0.01;
      const double hq = cauchy_poisson_gaussian(r, t, 1.0, 0.03, 0.05);
      err = std::max(err, std::abs(z[64 * 128 + i] - hq));
    }
    std::printf("[cauchy-poisson] t = %.2f s: max |fft - hankel| / A = %.2e\n", t, err);
    // The sampled Gaussian's DFT equals its Fourier transform to
    // e^{-(pi R/h)^2/2} ~ 1e-19; images negligible (above); quadrature epsrel 1e-11.
    EXPECT_LT(err, 1e-8) << "t " << t;
  }
}

// A reflecting basin of 33 x 17 nodes, 2 cm per h: the standing wave of
// mode (p, q) must have the linear-water period of its wavenumber. The walls
// sit through the edge nodes for half_cell (modes cos(pi p i / (n - 1)),
// basin (n - 1) h long) and half a cell beyond them for vertical (modes
// cos(pi p (i + 1/2) / n), basin n h long), where the height-field models
// put them.
void standing_waves(const char* edge, bool through_nodes) {
  const Scene sc = test::scene_from(
      std::string("[grid]\nnx = 33\nny = 17\n[model]\nkind = \"height\"\ngamma = 0.0\n[boundary]\nkind = \"") + edge +
      "\"\n[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n[time]\nt_end = 100.0\n");
  WaterMapping wm;
  wm.metres_per_h = 0.02;
  wm.seconds_per_unit = 1.0;
  wm.depth_m = 0.1;
  LinearReference ref(sc, ReferenceKind::water, wm);
  const int nx = 33, ny = 17;
  const double Lx = 0.02 * (through_nodes ? nx - 1 : nx), Ly = 0.02 * (through_nodes ? ny - 1 : ny);
  auto mode = [&](int p, int i, int n) {
    return through_nodes ? std::cos(M_PI * p * i / (n - 1)) : std::cos(M_PI * p * (i + 0.5) / n);
  };
  for (auto [p, q] : {std::pair{1, 0}, std::pair{2, 1}, std::pair{7, 3}}) {
    std::vector<double> x(nx * ny), v(nx * ny, 0.0), z(x), vz(x);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) x[j * nx + i] = mode(p, i, nx) * mode(q, j, ny);
    ref.set_initial_state(x.data(), v.data());
    const double k = M_PI * std::hypot(p / Lx, q / Ly);
    const double T = 2 * M_PI / water_omega(k, 0.1);
    const double z0 = x[0];
    auto corner = [&](double t) {
      ref.state_at(t, z.data(), vz.data());
      return z[0] / z0;
    };
    // first zero of cos(w t) at T/4: bisection on the synthesized corner height
    double a = 0.1 * T, b = 0.4 * T;
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (a + b);
      (corner(mid) > 0 ? a : b) = mid;
    }
    // one mode, one frequency: the synthesis is exact to round-off
    EXPECT_NEAR(4 * a / T, 1.0, 1e-10) << edge << " " << p << "," << q;
    EXPECT_NEAR(corner(T), 1.0, 1e-12) << edge << " " << p << "," << q;  // back to the start after one period
  }
}

TEST(Water, StandingWavesHaveAnalyticPeriods) {
  standing_waves("half_cell", true);
  standing_waves("vertical", false);
}

TEST(Water, GravityCapillaryMinimumPhaseSpeed) {
  const WaterConstants w;
  const auto mn = water_min_phase_speed(INFINITY, w);
  // deep water: c^2 = g/k + (sigma/rho) k, minimum at k* = sqrt(rho g / sigma),
  // c* = (4 g sigma / rho)^(1/4)
  const double ks = std::sqrt(w.rho * w.g / w.sigma), cs = std::pow(4 * w.g * w.sigma / w.rho, 0.25);
  EXPECT_NEAR(mn.k / ks, 1.0, 1e-6);
  EXPECT_NEAR(mn.c / cs, 1.0, 1e-10);
  EXPECT_NEAR(mn.k, 367, 1.0);
  EXPECT_NEAR(mn.c, 0.231, 0.001);
  // group speed equals phase speed at the minimum (d(omega/k)/dk = 0)
  EXPECT_NEAR(water_group_speed(mn.k, INFINITY) / mn.c, 1.0, 1e-6);
}

// A periodic 64 x 64 tank in metres and seconds (h = 1 cm, one length unit
// per metre, seconds_per_unit 1) whose water comes from its own keys.
Scene metre_tank(double g, double sigma_over_rho, double depth) {
  auto num = [](double v) {  // every digit (std::to_string keeps 6 decimals)
    std::ostringstream o;
    o.precision(17);
    o << std::scientific << v;
    return o.str();
  };
  return test::scene_from("[grid]\nnx = 64\nny = 64\nh = 0.01\n[model]\nkind = \"height\"\ngamma = 0.0\n"
                          "[boundary]\nkind = \"periodic\"\n[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n"
                          "[time]\nt_end = 1.0\n[water]\ng = " + num(g) + "\nsigma_over_rho = " + num(sigma_over_rho) +
                          "\n[bathymetry]\ndepth = " + num(depth) + "\n");
}

// Each mode's phase speed sqrt(lambda_j) / k_j (k in rad/m, one length unit
// per metre) against closed(k); tol(k) the relative error allowed.
template <class Closed, class Tol>
void expect_phase_speeds(const Scene& sc, Closed closed, Tol tol) {
  WaterMapping wm = water_mapping(sc);
  wm.metres_per_h = sc.params.h;
  wm.seconds_per_unit = 1.0;
  LinearReference ref(sc, ReferenceKind::water, wm);
  EXPECT_EQ(ref.describe()["mapping"]["g"].get<double>(), sc.water.g);
  int checked = 0;
  for (std::size_t j = 0; j < ref.basis().modes(); ++j) {
    const double k = ref.basis().wavenumber()[j];
    if (k == 0) continue;
    const double c = std::sqrt(ref.mode_lambda(j)) / k;
    EXPECT_NEAR(c / closed(k), 1.0, tol(k)) << "k " << k;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(Water, GravityOnlyConstantsFromTheScene) {
  // water.sigma_over_rho = 0, bathymetry.depth 1000 m: k d >= 2 pi 1000 /
  // 0.64 > 20 on every mode, where the relation is tanh-free (deep):
  // c = sqrt(g / k) exactly, to round-off
  const double g = 3.7;
  expect_phase_speeds(metre_tank(g, 0.0, 1000.0), [&](double k) { return std::sqrt(g / k); },
                      [](double) { return 1e-12; });
  // finite depth from the scene (5 cm): c = sqrt(g tanh(k d) / k)
  expect_phase_speeds(metre_tank(g, 0.0, 0.05), [&](double k) { return std::sqrt(g * std::tanh(k * 0.05) / k); },
                      [](double) { return 1e-12; });
}

TEST(Water, CapillaryDominatedConstantsFromTheScene) {
  // gravity all but off (water.g 1e-6; the key must be > 0): c^2 = g / k +
  // (sigma/rho) k, so c / sqrt((sigma/rho) k) = sqrt(1 + g / ((sigma/rho)
  // k^2)), within g / (2 (sigma/rho) k^2) of the capillary closed form
  const double g = 1e-6, sr = 7.28e-5;
  expect_phase_speeds(metre_tank(g, sr, 1000.0), [&](double k) { return std::sqrt(sr * k); },
                      [&](double k) { return g / (2 * sr * k * k) + 1e-12; });
}

TEST(Water, TakesTheLatticeDampingAndKeepsTheMean) {
  // the pre-tensioned lattice, gamma 0.05, a velocity kick of non-zero mean
  const Scene sc = test::scene_from(test::lattice_toml("periodic", 0.05));
  LinearReference lat(sc, ReferenceKind::lattice), wat(sc, ReferenceKind::water);
  EXPECT_EQ(wat.damping_rate(), sc.params.gamma / sc.params.m);
  EXPECT_EQ(wat.damping_rate(), lat.damping_rate());
  const std::size_t n = static_cast<std::size_t>(sc.params.nodes());
  std::vector<double> zl(n), zw(n), v(n);
  double last_mean = 0;
  for (double t : {0.0, 2.0, 4.0, 8.0}) {
    lat.state_at(t, zl.data(), v.data());
    wat.state_at(t, zw.data(), v.data());
    double ml = 0, mw = 0, zmax = 0;
    for (std::size_t k = 0; k < n; ++k) ml += zl[k] / n, mw += zw[k] / n, zmax = std::max(zmax, std::abs(zl[k]));
    // the same k = 0 mode (lambda = 0 in both) under the same damping, in
    // closed form: equal to round-off
    EXPECT_NEAR(mw, ml, 1e-12 * zmax) << "t " << t;
    last_mean = ml;
  }
  // and the kick does move the mean (else the comparison says nothing)
  EXPECT_GT(std::abs(last_mean), 1e-4 * 0.01);
  // a k != 0 mode decays at the same rate: after one damped period
  // 2 pi / sqrt(lambda - g^2/4) a cosine at rest is back at e^{-g t/2} of its start
  const Scene tank = test::scene_from(test::lattice_toml("periodic", 0.05, 0.01, 16, 16));
  LinearReference w2(tank, ReferenceKind::water);
  const std::size_t n2 = 256;
  std::vector<double> x0(n2), v0(n2, 0.0), z(n2), vz(n2);
  for (std::size_t k = 0; k < n2; ++k) x0[k] = std::cos(2 * M_PI * double(k % 16) / 16);
  w2.set_initial_state(x0.data(), v0.data());
  std::size_t j1 = 0;  // the mode (1, 0): the smallest wavenumber above 0 along x
  for (std::size_t j = 0; j < w2.basis().modes(); ++j)
    if (w2.basis().wavenumber()[j] > 0 && (j1 == 0 || w2.basis().wavenumber()[j] < w2.basis().wavenumber()[j1])) j1 = j;
  const double gr = w2.damping_rate(), T = 2 * M_PI / std::sqrt(w2.mode_lambda(j1) - gr * gr / 4);
  w2.state_at(T, z.data(), vz.data());
  EXPECT_NEAR(z[0], std::exp(-gr * T / 2), 1e-12);
}

Scene ocean_scene() {
  return test::scene_from("[grid]\nnx = 128\nny = 128\n[model]\nkind = \"height\"\n[boundary]\nkind = \"periodic\"\n"
                          "[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n[time]\nt_end = 10.0\n");
}

TEST(Ocean, SampledSpectrumMatchesRequested) {
  for (auto spec : {OceanSpectrum::phillips, OceanSpectrum::jonswap}) {
    OceanParams op;
    op.spectrum = spec;
    op.metres_per_h = 0.5;
    op.wind_dir_deg = 30;
    op.seed = 7;
    const Scene sc = ocean_scene();
    OceanSurface oc(sc, op);
    std::vector<double> z(sc.params.nodes()), vz(z);
    oc.state_at(0.0, z.data(), vz.data());
    SpectralGrid<double> g(128, 128, AxisTransform::dft, AxisTransform::dft);
    for (std::size_t m = 0; m < z.size(); ++m) g.data()[m] = z[m] * op.metres_per_h;  // metres (h = 1)
    g.forward();
    double sum = 0, pmax = 0;
    long count = 0;
    auto kof = [](int p) { return (p <= 64 ? p : p - 128) * 2 * M_PI / 64.0; };
    for (int q = 0; q < 128; ++q)
      for (int p = 0; p < 128; ++p) pmax = std::max(pmax, oc.spectrum(kof(p), kof(q)));
    for (int q = 1; q < 64; ++q)  // half-plane: hhat(-k) = conj(hhat(k)); skip Nyquist and k = 0 rows
      for (int p = 0; p < 128; ++p) {
        if (p == 64) continue;
        const double kx = kof(p), ky = kof(q);
        const double P = 0.5 * (oc.spectrum(kx, ky) + oc.spectrum(-kx, -ky)) * oc.dkx() * oc.dky();
        if (P < 1e-6 * pmax * oc.dkx() * oc.dky()) continue;
        const double a2 = std::norm(g.data()[q * 128 + p] / 16384.0);
        sum += a2 / P;
        ++count;
      }
    // |hhat|^2 / E|hhat|^2 is Exp(1) for each independent mode: the mean of
    // `count` of them has standard deviation 1/sqrt(count); allow 5 sigma.
    const double mean = sum / count;
    std::printf("[ocean %s] %ld modes: mean |hhat|^2 / expected = %.4f (5 sigma = %.4f)\n",
                spec == OceanSpectrum::phillips ? "phillips" : "jonswap", count, mean, 5 / std::sqrt(double(count)));
    EXPECT_GT(count, 500);
    EXPECT_NEAR(mean, 1.0, 5 / std::sqrt(double(count)));
  }
}

TEST(Ocean, SameSeedSameSurface) {
  OceanParams op;
  const Scene sc = ocean_scene();
  OceanSurface a(sc, op), b(sc, op);
  op.seed = 2;
  OceanSurface c(sc, op);
  std::vector<double> za(sc.params.nodes()), zb(za), zc(za), v(za);
  a.state_at(3.0, za.data(), v.data());
  b.state_at(3.0, zb.data(), v.data());
  c.state_at(3.0, zc.data(), v.data());
  EXPECT_EQ(za, zb);
  EXPECT_GT(test::max_diff(za, zc), 0.1 * test::max_abs(za));
}

TEST(Ocean, RefusesWalls) {
  const Scene sc = test::scene_from(test::lattice_toml("half_cell", 0.0));
  EXPECT_THROW(OceanSurface(sc, OceanParams{}), SceneError);
}

}  // namespace
}  // namespace wavetank
