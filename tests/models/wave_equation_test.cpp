// The linear wave equation height field (models/wave_equation.hpp): the fast
// pass against the clear one, the Jacobian, energy conservation under a
// symplectic method, its measured dispersion against its own relation,
// convergence in h and dt to the exact standing wave, refusals, islands.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "integrators/registry.hpp"
#include "models/registry.hpp"
#include "models/wave_equation.hpp"
#include "reference/water_waves.hpp"
#include "run/driver.hpp"
#include "tests/models/height_field_util.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::scene_from;

std::string scene_text(int n, const std::string& model, const std::string& extra = "") {
  return "[grid]\nnx = " + std::to_string(n) + "\nny = " + std::to_string(n) +
         "\nh = 0.5\n[model]\nkind = \"wave_equation\"\n" + model + "\n[water]\ng = 9.81\n[bathymetry]\ndepth = 0.5\n" +
         extra;
}

template <class T>
void fast_equals_clear(const std::string& toml, const std::vector<std::string>& ov = {}) {
  const Scene sc = scene_from(toml, ov);
  WaveEquationModel<T> m(sc);
  const std::size_t n = m.nodes();
  auto z = test::random_vector<T>(n, 1.0, 7);
  std::vector<T> f1(n), f2(n);
  m.fast_spring_forces(z.data(), f1.data());
  m.reference_spring_forces(z.data(), f2.data());
  std::vector<Eigen::Triplet<double>> trip;
  m.spring_jacobian(z.data(), trip);
  std::vector<double> diag(n, 0.0);  // -sum_b w_ab
  for (const auto& e : trip)
    if (e.row() == e.col()) diag[static_cast<std::size_t>(e.row())] += e.value();
  // both paths sum at most 8 bond terms t = w (z_b - z_a), |t| <= 2 |w| M
  // (M = max|z| <= 1), u = eps / 2, with the same weights in T: the
  // difference and the product (2u a term, the uniform regrouping 3u) and at
  // most 7u of summation each; together within 20u 2 M sum|w| = 20 eps M
  // sum|w| < 32 eps sum|w|
  const double eps = std::numeric_limits<T>::epsilon();
  for (std::size_t k = 0; k < n; ++k)
    ASSERT_LE(std::abs(double(f1[k]) - double(f2[k])), 32 * eps * std::abs(diag[k]) + 1e-300) << "node " << k;
}

TEST(WaveEquation, FastPassEqualsTheClearOneWithinRounding) {
  for (const std::string lap : {"five_point", "nine_point"}) {
    const std::string m = "laplacian = \"" + lap + "\"";
    for (const std::string edges : {"periodic", "fixed", "half_cell", "vertical"}) {
      const std::string b = "[boundary]\nkind = \"" + edges + "\"\n";
      fast_equals_clear<double>(scene_text(37, m, b));
      fast_equals_clear<float>(scene_text(37, m, b));
    }
  }
}

TEST(WaveEquation, VaryingDepthFastPassEqualsTheClearOne) {
  const std::vector<std::string> bar = {"bathymetry.kind=\"bar\"", "bathymetry.center=9.0", "bathymetry.width=4.0",
                                        "bathymetry.shallow=0.1"};
  for (const std::string lap : {"five_point", "nine_point"}) {
    const Scene sc = scene_from(scene_text(37, "laplacian = \"" + lap + "\""), bar);
    ASSERT_FALSE(WaveEquationModel<double>(sc).uniform_interior());  // the weighted loop
    fast_equals_clear<double>(scene_text(37, "laplacian = \"" + lap + "\""), bar);
    fast_equals_clear<float>(scene_text(37, "laplacian = \"" + lap + "\""), bar);
  }
}

TEST(WaveEquation, JacobianIsTheOperatorAndMatchesFiniteDifferences) {
  const Scene sc = scene_from(scene_text(12, "laplacian = \"nine_point\""),
                              {"bathymetry.kind=\"slope\"", "bathymetry.x_start=1.0", "bathymetry.x_end=4.0"});
  auto m = make_second_order_model<double>(sc);
  const std::size_t n = m->ndof();
  auto x = test::random_vector<double>(n, 1.0, 1), w = test::random_vector<double>(n, 1.0, 2);
  std::vector<double> jw(n), fp(n), fm(n), xp(n), xm(n);
  m->spring_jac_vec(x.data(), w.data(), jw.data());
  const double e = 1e-3;  // linear forces: the central difference has no truncation error, only eps |f| / e
  for (std::size_t d = 0; d < n; ++d) xp[d] = x[d] + e * w[d], xm[d] = x[d] - e * w[d];
  m->spring_forces(xp.data(), fp.data());
  m->spring_forces(xm.data(), fm.data());
  Eigen::SparseMatrix<double> J(static_cast<int>(n), static_cast<int>(n));
  std::vector<Eigen::Triplet<double>> trip;
  m->spring_jacobian(x.data(), trip);
  J.setFromTriplets(trip.begin(), trip.end());
  const Eigen::VectorXd Jw = J * Eigen::Map<Eigen::VectorXd>(w.data(), static_cast<int>(n));
  for (std::size_t d = 0; d < n; ++d) {
    EXPECT_NEAR(jw[d], (fp[d] - fm[d]) / (2 * e), 1e-9 * (1 + std::abs(jw[d])));
    EXPECT_NEAR(jw[d], Jw[static_cast<int>(d)], 1e-12 * (1 + std::abs(jw[d])));
  }
}

TEST(WaveEquation, UndampedEnergyIsConservedByVerletWithinItsModifiedEnergyBound) {
  // a bar, fixed edges and an island: nothing is translation-invariant
  const Scene sc = scene_from(scene_text(40, "laplacian = \"nine_point\"",
                                         "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [12.0, 8.0]\n"
                                         "radius = 2.0\n[[disturbance]]\nkind = \"position\"\ncenter = [6.0, 10.0]\n"
                                         "radius = 1.5\namplitude = 0.01\n"),
                              {"bathymetry.kind=\"bar\"", "bathymetry.center=10.0", "bathymetry.width=3.0",
                               "bathymetry.shallow=0.2"});
  auto m = make_second_order_model<double>(sc);
  const double wmax = test::omega_max_bound(*m), dt = 0.5 / wmax;
  std::vector<double> x(m->ndof(), 0.0), v(m->ndof(), 0.0);
  m->apply_impulse(0, x.data(), v.data());
  m->project(0, x.data(), v.data());
  const double e0 = m->energy(x.data(), v.data()).total();
  ASSERT_GT(e0, 0.0);
  double dev = 0;
  test::verlet<double>(*m, x, v, dt, 4000, [&](long) {
    dev = std::max(dev, std::abs(m->energy(x.data(), v.data()).total() / e0 - 1));
  });
  const double bound = test::verlet_energy_bound(wmax, dt);
  std::printf("[energy] wave_equation 9-point, bar, island: max |E/E0 - 1| = %.3e (bound %.3e), 4000 steps\n", dev,
              bound);
  EXPECT_LE(dev, bound);
  EXPECT_GT(dev, 0.0);
}

TEST(WaveEquation, MeasuredDispersionMatchesItsOwnRelation) {
  // single Fourier modes of a periodic tank: the discrete relation, to the
  // precision of measuring a period from zero crossings (Verlet's own
  // frequency shift taken out exactly by verlet_omega)
  const int N = 32;
  const double h = 0.5, L = N * h;
  for (const std::string lap : {"five_point", "nine_point"}) {
    const Scene sc = scene_from(scene_text(N, "laplacian = \"" + lap + "\"", "[boundary]\nkind = \"periodic\"\n"));
    WaveEquationModel<double> m(sc);
    const ModelInfo& info = require_model(sc);
    for (const auto& [mx, my] : {std::pair{1, 0}, std::pair{3, 0}, std::pair{2, 2}, std::pair{5, 3}}) {
      const double kx = 2 * std::numbers::pi * mx / L, ky = 2 * std::numbers::pi * my / L;
      std::vector<double> x(m.nodes()), v(m.nodes(), 0.0), z;
      for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) x[static_cast<std::size_t>(j * N + i)] = std::cos(kx * i * h + ky * j * h);
      const double w = info.omega(sc, kx, ky), dt = 2 * std::numbers::pi / w / 60;
      test::verlet<double>(m, x, v, dt, 60 * 20, [&](long) { z.push_back(x[0]); });
      const double measured = test::crossing_omega(z, dt), expect = test::verlet_omega(w, dt);
      EXPECT_NEAR(measured / expect, 1.0, 2e-4) << lap << " mode " << mx << "," << my;
      // and the relation is the wave equation's c k to O((k h)^2)
      const double k = std::hypot(kx, ky), c = std::sqrt(9.81 * 0.5);
      EXPECT_NEAR(w / (c * k), 1.0, std::pow(k * h, 2) / 12) << lap;
    }
  }
}

TEST(WaveEquation, StandingWaveConvergesAtSecondOrderInHAndDt) {
  // the (1, 1) seiche of a closed square basin (half-cell walls at the edge
  // nodes, side Lb), exact omega = c k for the wave equation; dt = 0.2 h / c
  // so that space (O(h^2)) and Verlet (O(dt^2)) refine together
  const double Lb = 16.0, d = 0.5, g = 9.81, c = std::sqrt(g * d);
  const double k = std::numbers::pi * std::sqrt(2.0) / Lb;
  // the water-wave seiche at this depth differs from c k by the shallow-water
  // model's error (k d)^2 / 6 at leading order, not by the discretisation
  EXPECT_NEAR(seiche_omega(1, 1, Lb, Lb, d, {g, 0.0, 1000.0}) / (c * k), 1.0, std::pow(k * d, 2) / 6 * 1.1);
  for (const std::string lap : {"five_point", "nine_point"}) {
    std::vector<double> err;
    for (int N : {17, 33, 65}) {
      const double h = Lb / (N - 1);
      const Scene sc = scene_from(scene_text(N, "laplacian = \"" + lap + "\"", "[boundary]\nkind = \"half_cell\"\n"),
                                  {"grid.h=" + std::to_string(h)});
      WaveEquationModel<double> m(sc);
      std::vector<double> x(m.nodes()), v(m.nodes(), 0.0), z;
      for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i)
          x[static_cast<std::size_t>(j * N + i)] =
              std::cos(std::numbers::pi * i / (N - 1)) * std::cos(std::numbers::pi * j / (N - 1));
      const double dt = 0.2 * h / c, T = 4 * 2 * std::numbers::pi / (c * k);
      test::verlet<double>(m, x, v, dt, static_cast<long>(T / dt), [&](long) { z.push_back(x[0]); });
      err.push_back(std::abs(test::crossing_omega(z, dt) / (c * k) - 1));
    }
    for (std::size_t q = 0; q + 1 < err.size(); ++q) {
      const double order = std::log2(err[q] / err[q + 1]);
      std::printf("[convergence] %s seiche: rel. omega error %.3e -> %.3e, order %.2f\n", lap.c_str(), err[q],
                  err[q + 1], order);
      EXPECT_NEAR(order, 2.0, 0.3) << lap;
    }
  }
}

TEST(WaveEquation, RefusesWhatItCannotDoNamingTheKey) {
  auto refused = [](const std::string& toml, const std::vector<std::string>& ov) {
    try {
      scene_from(toml, ov);
    } catch (const SceneError& e) {
      return e.key();
    }
    return std::string("<accepted>");
  };
  EXPECT_EQ(refused(scene_text(10, "speed = \"given\"\nc = 2.0"), {"bathymetry.kind=\"slope\"", "bathymetry.x_end=3.0"}),
            "bathymetry.kind");
  EXPECT_EQ(refused(scene_text(10, "", "[[disturbance]]\ndirection = [1.0, 0.0, 1.0]\n"), {}), "disturbance[0].direction");
  EXPECT_EQ(refused(scene_text(10, "laplacian = \"seven_point\""), {}), "model.laplacian");
  // the fused spring-mass stepper would compute springs: refused, not run
  const Scene sc = scene_from(scene_text(10, "", "[[disturbance]]\nkind = \"position\"\n"),
                              {"time.integrator=\"symplectic_euler_fused\"", "time.dt=0.01", "time.t_end=0.1"});
  auto m = make_model<double>(sc);
  auto integ = make_integrator<double>(sc.time.integrator);
  const RunReport rep = run_scene(sc, *m, *integ, integrator_config(sc), nullptr);
  EXPECT_NE(rep.status, RunStatus::completed);
  EXPECT_NE(rep.message.find("spring-mass forces only"), std::string::npos) << rep.message;
}

TEST(WaveEquation, RunsThroughTheDriverWithIslandsHeldAtZero) {
  for (const std::string integ : {"symplectic_euler", "velocity_verlet", "rk4", "implicit_midpoint"}) {
    const Scene sc = scene_from(scene_text(24, "",
                                           "[boundary]\nkind = \"vertical\"\neast = \"absorbing\"\nsponge_width = 3.0\n"
                                           "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [6.0, 6.0]\n"
                                           "radius = 1.2\n[[wavemaker]]\nedge = \"west\"\namplitude = 0.01\n"
                                           "period = 2.0\n"),
                                {"time.integrator=\"" + integ + "\"", "time.dt=0.05", "time.t_end=6.0"});
    auto m = make_model<double>(sc);
    auto in = make_integrator<double>(sc.time.integrator);
    AlignedVector<double> y;
    const RunReport rep = run_scene(sc, *m, *in, integrator_config(sc), nullptr, &y);
    ASSERT_EQ(rep.status, RunStatus::completed) << integ << ": " << rep.message;
    double zmax = 0;
    for (std::size_t k = 0; k < m->nodes(); ++k) {
      // every method keeps the island at exactly 0 (a = 0, v = 0 there)
      // (the west edge's driven nodes are held too, at the wave maker's eta)
      if (m->constraints().kind(static_cast<int>(k)) == NodeKind::fixed && k % 24 != 0)
        EXPECT_EQ(y[k], 0.0) << integ << " node " << k;
      else zmax = std::max(zmax, std::abs(y[k]));
    }
    EXPECT_GT(zmax, 1e-3) << integ << ": the wave maker's train reached the tank";
    EXPECT_LT(zmax, 0.05) << integ;
  }
}

}  // namespace
}  // namespace wavetank
