// iWave (models/iwave.hpp): Tessendorf's kernel and its error against the
// exact operator's symbol, the fast convolution against the clear one, the
// spectral operator's dispersion (deep, finite depth, gravity-capillary),
// energy conservation, the Jacobian, refusals, masks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "integrators/registry.hpp"
#include "models/iwave.hpp"
#include "run/driver.hpp"
#include "tests/models/height_field_util.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::scene_from;

std::string scene_text(int n, const std::string& model, const std::string& extra = "", double h = 1.0) {
  return "[grid]\nnx = " + std::to_string(n) + "\nny = " + std::to_string(n) + "\nh = " + std::to_string(h) +
         "\n[model]\nkind = \"iwave\"\n" + model + "\n[water]\ng = 9.81\n[bathymetry]\ndepth = 2.0\n" + extra;
}

TEST(Iwave, KernelIsTessendorfsNormalisedBesselIntegral) {
  IwaveOperatorSpec s;
  s.P = 6;
  const IwaveKernel& K = iwave_kernel(s);
  EXPECT_DOUBLE_EQ(K.at(0, 0), 1.0);  // his normalisation G(0, 0) = 1
  EXPECT_DOUBLE_EQ(K.at(2, 5), K.at(-5, 2));
  EXPECT_DOUBLE_EQ(K.at(3, 1), K.at(-3, -1));
  // deep water: K(0, 0) = (1/2 pi) int q^2 exp(-sigma q^2) dq = sqrt(pi) / (8 pi sigma^1.5) / h
  EXPECT_NEAR(K.scale, std::sqrt(std::numbers::pi) / (8 * std::numbers::pi), 1e-12);
}

// The largest error of the truncated kernel's symbol against a target over
// the Brillouin zone (a 64 x 64 sampling of [0, pi]^2, h = 1).
template <class Target>
double zone_error(const IwaveKernel& K, Target target, double& symbol_min) {
  double err = 0;
  symbol_min = std::numeric_limits<double>::infinity();
  for (int a = 0; a <= 64; ++a)
    for (int b = 0; b <= 64; ++b) {
      const double kx = std::numbers::pi * a / 64, ky = std::numbers::pi * b / 64;
      const double S = kernel_symbol(K, 1.0, kx, ky);
      symbol_min = std::min(symbol_min, S);
      err = std::max(err, std::abs(S - target(std::hypot(kx, ky))));
    }
  return err;
}

TEST(Iwave, KernelErrorAgainstTheExactSymbolFallsWithP) {
  // Against its own target, the smoothed symbol k exp(-k^2) (h = 1), the
  // truncation error of the deep kernel falls as 1/P: the symbol k has a
  // cone at k = 0, so K(r) ~ -1/(2 pi r^3) and the taps past P carry
  // int_P^inf r^-3 2 pi r dr / (2 pi) = 1/P (largest at k = 0). Against the
  // exact operator's symbol k itself, the smoothing's error exp(-k^2)
  // remains at any P (printed over k h <= 1/2, 12+ points a wavelength).
  double prev = std::numeric_limits<double>::infinity();
  for (int P : {2, 4, 8, 16, 32}) {
    IwaveOperatorSpec s;
    s.P = P;
    const IwaveKernel& K = iwave_kernel(s);
    double smin;
    const double err = zone_error(K, [](double k) { return k * std::exp(-k * k); }, smin);
    double exact_err = 0;
    for (int q = 1; q <= 50; ++q) {
      const double k = 0.5 * q / 50;
      exact_err = std::max(exact_err, std::abs(kernel_symbol(K, 1.0, k, 0) - k) / k);
    }
    std::printf("[kernel] P = %2d: max |S_P - k e^-k^2| = %.4f (P x it %.3f), min S_P = %.2e, "
                "max rel. error vs k on k h <= 0.5: %.3f\n",
                P, err, P * err, smin, exact_err);
    EXPECT_LT(err, prev);
    EXPECT_GT(P * err, 0.5);  // 1/P, with the constant of the r^-3 tail (about 0.9)
    EXPECT_LT(P * err, 1.5);
    prev = err;
  }
  // finite depth: the symbol k tanh(k d) is smooth at k = 0, so the kernel
  // decays fast and the error falls much faster than 1/P
  IwaveOperatorSpec s;
  s.dispersion = IwaveDispersion::finite_depth;
  s.depth = 2.0;
  double smin, e4, e8;
  s.P = 4;
  e4 = zone_error(iwave_kernel(s), [&](double k) { return iwave_symbol(s, k) * std::exp(-k * k); }, smin);
  s.P = 8;
  e8 = zone_error(iwave_kernel(s), [&](double k) { return iwave_symbol(s, k) * std::exp(-k * k); }, smin);
  EXPECT_LT(e8, e4 / 8);
}

template <class T>
void fast_equals_clear(const Scene& sc) {
  IwaveModel<T> m(sc);
  const std::size_t n = m.nodes();
  auto z = test::random_vector<T>(n, 1.0, 11);
  std::vector<T> f1(n), f2(n);
  m.fast_spring_forces(z.data(), f1.data());
  m.reference_spring_forces(z.data(), f2.data());
  // each path sums the (2P+1)^2 products t z (|z| <= 1) in its own order:
  // each within (2P+1)^2 eps/2 sum|t| of the exact sum, the two within
  // (2P+1)^2 eps sum|t| of each other
  double tsum = 0;
  for (double G : m.kernel().G) tsum += 9.81 * m.kernel().scale * std::abs(G);
  const int w = 2 * m.kernel().P + 1;
  const double bound = w * w * std::numeric_limits<T>::epsilon() * tsum;
  for (std::size_t k = 0; k < n; ++k) ASSERT_LE(std::abs(double(f1[k]) - double(f2[k])), bound) << "node " << k;
}

TEST(Iwave, FastConvolutionEqualsTheClearOneWithinRounding) {
  const std::string island = "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [9.0, 12.0]\nradius = 3.0\n";
  for (const std::string edges : {"periodic", "fixed", "absorbing"})
    for (int P : {3, 6}) {
      const Scene sc = scene_from(scene_text(29, "P = " + std::to_string(P),
                                             "[boundary]\nkind = \"" + edges + "\"\n" + island));
      fast_equals_clear<double>(sc);
      fast_equals_clear<float>(sc);
    }
  // a kernel wider than the periodic tank wraps more than once
  fast_equals_clear<double>(scene_from(scene_text(9, "P = 12", "[boundary]\nkind = \"periodic\"\n")));
}

TEST(Iwave, SpectralOperatorInFloatAgreesWithDouble) {
  // FFTW's transforms are normwise stable: relative L2 error O(eps log2 n)
  // each; forward, multiply, backward: within 5 (2 log2 n + 1) eps_float
  // (the walled tanks' cosine transforms as the periodic tank's DFT)
  for (const std::string edges : {"periodic", "half_cell", "vertical"}) {
    const Scene sc = scene_from(scene_text(48, "operator = \"spectral\"\ndispersion = \"capillary\"",
                                           "[boundary]\nkind = \"" + edges + "\"\n"));
    IwaveModel<double> md(sc);
    IwaveModel<float> mf(sc);
    const std::size_t n = md.nodes();
    auto zf = test::random_vector<float>(n, 1.0, 5);
    std::vector<double> zd(zf.begin(), zf.end()), fd(n);
    std::vector<float> ff(n);
    md.spring_forces(zd.data(), fd.data());
    mf.spring_forces(zf.data(), ff.data());
    double num = 0, den = 0;
    for (std::size_t k = 0; k < n; ++k) {
      num += std::pow(double(ff[k]) - fd[k], 2);
      den += fd[k] * fd[k];
    }
    EXPECT_LE(std::sqrt(num / den), 5 * (2 * std::log2(double(n)) + 1) * std::numeric_limits<float>::epsilon())
        << edges;
  }
}

TEST(Iwave, MeasuredDispersionMatchesItsOwnRelation) {
  const int N = 32;
  const double h = 0.25, L = N * h;
  for (const std::string model :
       {"operator = \"kernel\"", "operator = \"spectral\"", "operator = \"spectral\"\ndispersion = \"finite_depth\"",
        "operator = \"spectral\"\ndispersion = \"capillary\"", "operator = \"kernel\"\ndispersion = \"capillary\""}) {
    const Scene sc = scene_from(scene_text(N, model, "[boundary]\nkind = \"periodic\"\n", h), {"water.sigma_over_rho=0.05", "bathymetry.depth=0.3"});
    IwaveModel<double> m(sc);
    const ModelInfo& info = require_model(sc);
    const IwaveOperatorSpec spec = iwave_operator_spec(sc);
    for (const auto& [mx, my] : {std::pair{1, 0}, std::pair{2, 3}, std::pair{6, 0}}) {
      const double kx = 2 * std::numbers::pi * mx / L, ky = 2 * std::numbers::pi * my / L;
      std::vector<double> x(m.nodes()), v(m.nodes(), 0.0), z;
      for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) x[static_cast<std::size_t>(j * N + i)] = std::cos(kx * i * h + ky * j * h);
      const double w = info.omega(sc, kx, ky), dt = 2 * std::numbers::pi / w / 60;
      test::verlet<double>(m, x, v, dt, 60 * 20, [&](long) { z.push_back(x[0]); });
      EXPECT_NEAR(test::crossing_omega(z, dt) / test::verlet_omega(w, dt), 1.0, 2e-4) << model << " " << mx << my;
      if (m.op() == IwaveOperator::spectral) {  // the exact water relation, to rounding
        EXPECT_NEAR(w * w, 9.81 * iwave_symbol(spec, std::hypot(kx, ky)), 1e-12 * w * w);
      }
    }
  }
}

template <class T>
double energy_deviation(const Scene& sc, long steps, double& bound) {
  auto m = make_second_order_model<T>(sc);
  const double wmax = test::omega_max_bound(*m), dt = 0.5 / wmax;
  std::vector<T> x(m->ndof(), T(0)), v(m->ndof(), T(0));
  m->apply_impulse(0, x.data(), v.data());
  m->project(0, x.data(), v.data());
  const double e0 = m->energy(x.data(), v.data()).total();
  double dev = 0;
  test::verlet<T>(*m, x, v, dt, steps, [&](long) {
    dev = std::max(dev, std::abs(m->energy(x.data(), v.data()).total() / e0 - 1));
  });
  bound = test::verlet_energy_bound(wmax, dt);
  return dev;
}

TEST(Iwave, UndampedEnergyIsConservedByVerletWithinItsModifiedEnergyBound) {
  // The truncated deep kernel's symbol dips below zero near the zone's
  // corners (min S_P printed by the kernel test; -6e-3 at Tessendorf's
  // P = 6): those modes grow at sqrt(g |min S_P| / h), and the plain energy
  // with them. The restriction of the convolution to the free nodes has its
  // eigenvalues within [min S_P, max S_P], so at P = 32 (min S_P ~ -2e-6,
  // growth e^0.3 over this run) the bound of a positive operator applies.
  const std::string bump = "[[disturbance]]\nkind = \"position\"\ncenter = [14.0, 14.0]\nradius = 2.0\n"
                           "amplitude = 0.01\n";
  const std::string island = "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [20.0, 12.0]\nradius = 3.0\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"operator = \"kernel\"\nP = 32", "[boundary]\nkind = \"fixed\"\n"},
      {"operator = \"spectral\"\ndispersion = \"finite_depth\"", "[boundary]\nkind = \"periodic\"\n"},
      {"operator = \"spectral\"\ndispersion = \"capillary\"", "[boundary]\nkind = \"periodic\"\n"}};
  for (const auto& [model, edges] : cases) {
    const Scene sc = scene_from(scene_text(32, model, edges + island + bump));
    double bound;
    const double dev = energy_deviation<double>(sc, 400, bound);
    std::string label = model;
    std::replace(label.begin(), label.end(), '\n', ' ');
    std::printf("[energy] iwave %s: max |E/E0 - 1| = %.3e (bound %.3e), 400 steps\n", label.c_str(), dev, bound);
    EXPECT_LE(dev, bound) << model;
    EXPECT_GT(dev, 0.0) << model;
  }
}

TEST(Iwave, JacobianIsTheOperatorAndMatchesFiniteDifferences) {
  for (const std::string c : {"operator = \"kernel\"\nP = 3\n[boundary]\nkind = \"fixed\"\n",
                              "operator = \"spectral\"\n[boundary]\nkind = \"periodic\"\n"}) {
    const Scene sc = scene_from(scene_text(12, c.substr(0, c.find("[boundary]")), c.substr(c.find("[boundary]")) +
                                "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [5.0, 5.0]\nradius = 1.5\n"));
    auto m = make_second_order_model<double>(sc);
    const std::size_t n = m->ndof();
    auto x = test::random_vector<double>(n, 1.0, 1), w = test::random_vector<double>(n, 1.0, 2);
    std::vector<double> jw(n), fp(n), fm(n), xp(n), xm(n);
    m->spring_jac_vec(x.data(), w.data(), jw.data());
    const double e = 1e-3;  // linear forces: no truncation error, rounding eps |f| / e
    for (std::size_t d = 0; d < n; ++d) xp[d] = x[d] + e * w[d], xm[d] = x[d] - e * w[d];
    m->spring_forces(xp.data(), fp.data());
    m->spring_forces(xm.data(), fm.data());
    std::vector<Eigen::Triplet<double>> trip;
    m->spring_jacobian(x.data(), trip);
    Eigen::SparseMatrix<double> J(static_cast<int>(n), static_cast<int>(n));
    J.setFromTriplets(trip.begin(), trip.end());
    const Eigen::VectorXd Jw = J * Eigen::Map<Eigen::VectorXd>(w.data(), static_cast<int>(n));
    for (std::size_t d = 0; d < n; ++d) {
      EXPECT_NEAR(jw[d], (fp[d] - fm[d]) / (2 * e), 1e-9 * (1 + std::abs(jw[d]))) << c;
      EXPECT_NEAR(jw[d], Jw[static_cast<int>(d)], 1e-12 * (1 + std::abs(jw[d]))) << c;
    }
  }
}

TEST(Iwave, RefusesWhatItCannotDoNamingTheKey) {
  auto refused = [](const std::string& toml, const std::vector<std::string>& ov = {}) {
    try {
      scene_from(toml, ov);
    } catch (const SceneError& e) {
      return e.key();
    }
    return std::string("<accepted>");
  };
  EXPECT_EQ(refused(scene_text(12, "operator = \"spectral\"", "[boundary]\nkind = \"fixed\"\n")), "boundary.west");
  EXPECT_EQ(refused(scene_text(12, "operator = \"spectral\"", "[boundary]\nkind = \"periodic\"\n"),
                    {"bathymetry.kind=\"slope\"", "bathymetry.x_end=3.0"}),
            "bathymetry.kind");
  // walls (tests/models/iwave_walls_test.cpp): every edge kind for the kernel
  EXPECT_EQ(refused(scene_text(12, "", "[boundary]\nkind = \"vertical\"\n")), "<accepted>");
  EXPECT_EQ(refused(scene_text(12, "", "[boundary]\nkind = \"fixed\"\nnorth = \"half_cell\"\n")), "<accepted>");
  EXPECT_EQ(refused(scene_text(12, "P = 0")), "model.P");
  EXPECT_EQ(refused(scene_text(12, "dispersion = \"shallow\"")), "model.dispersion");
  EXPECT_EQ(refused(scene_text(12, "", "[boundary]\nkind = \"periodic\"\n")), "<accepted>");
}

TEST(Iwave, MasksKeepIslandsAtZeroThroughTheDriver) {
  for (const std::string c : {"operator = \"kernel\"\n[boundary]\nkind = \"fixed\"\nwest = \"absorbing\"\n",
                              "operator = \"spectral\"\n[boundary]\nkind = \"periodic\"\n"})
    for (const std::string integ : {"symplectic_euler", "velocity_verlet", "rk4"}) {
      const Scene sc = scene_from(
          scene_text(24, c.substr(0, c.find('\n')),
                     c.substr(c.find('\n') + 1) +
                         "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [12.0, 12.0]\nradius = 3.0\n"
                         "[[disturbance]]\nkind = \"velocity\"\ncenter = [6.0, 12.0]\nradius = 1.5\namplitude = 0.05\n"),
          {"time.integrator=\"" + integ + "\"", "time.dt=0.1", "time.t_end=8.0"});
      auto m = make_model<double>(sc);
      auto in = make_integrator<double>(sc.time.integrator);
      AlignedVector<double> y;
      const RunReport rep = run_scene(sc, *m, *in, integrator_config(sc), nullptr, &y);
      ASSERT_EQ(rep.status, RunStatus::completed) << integ << ": " << rep.message;
      int held = 0;
      double zmax = 0;
      for (std::size_t k = 0; k < m->nodes(); ++k) {
        if (m->constraints().kind(static_cast<int>(k)) == NodeKind::fixed) {
          EXPECT_EQ(y[k], 0.0) << integ;
          ++held;
        } else {
          zmax = std::max(zmax, std::abs(y[k]));
        }
      }
      EXPECT_GT(held, 20);
      EXPECT_GT(zmax, 1e-4) << integ << " " << c;
    }
}

}  // namespace
}  // namespace wavetank
