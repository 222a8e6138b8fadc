// The shallow-water model (models/shallow_water.hpp): exact well-balancing
// over bottoms with dry land, conservation of mass and momentum, its linear
// wave speed against its own dispersion relation, the seiche of each wall kind, the finite-difference
// Jacobians, float against double, and its refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "run/check.hpp"
#include "tests/models/height_field_util.hpp"
#include "tests/models/shallow_water_util.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::swe_model;
using test::swe_run;
using test::swe_toml;

// The largest |eta - still| and |h u|, |h v| over a run from rest.
struct RestDrift {
  double eta = 0, q = 0;
};
RestDrift drift_from_rest(const Scene& sc) {
  auto m = swe_model<double>(sc);
  const std::size_t n = m->nodes();
  RestDrift d;
  swe_run<double>(sc, *m, [&](double, const double* y) {
    for (std::size_t k = 0; k < n; ++k) {
      d.eta = std::max(d.eta, std::abs(y[k] - std::max(0.0, m->bottom(k))));
      d.q = std::max({d.q, std::abs(y[n + k]), std::abs(y[2 * n + k])});
    }
  });
  return d;
}

TEST(ShallowWater, LakeAtRestStaysAtRestOverBottomsWithDryLand) {
  // At rest the faces' fluxes and the cells' bottom source cancel in exact
  // arithmetic (the hydrostatic reconstruction); what is left is the
  // round-off of forming them: momentum rates of ~eps g d^2 / dx
  // (~1e-14 here) over t = 1, so |hu| ~1e-14, and eta moves only through
  // those velocities. 1e-12 is a hundred times that, far below any wave.
  const std::vector<std::string> run = {"time.t_end=1.0", "time.dt=0.01"};
  const std::vector<std::string> bottoms = {
      // a bar whose crest is dry land across the tank
      "[bathymetry]\nkind = \"bar\"\ndepth = 0.5\nshallow = -0.1\ncenter = 2.0\nwidth = 1.0\n",
      // a beach: a slope up to dry land
      "[bathymetry]\nkind = \"slope\"\ndepth = 0.5\nshallow = -0.2\nx_start = 1.0\nx_end = 3.5\n"};
  for (const std::string lim : {"minmod", "mc", "first_order"})
    for (const std::string flux : {"hll", "rusanov"})
      for (const auto& bot : bottoms) {
        auto ov = run;
        ov.push_back("model.limiter=\"" + lim + "\"");
        ov.push_back("model.flux=\"" + flux + "\"");
        const Scene sc = test::scene_from(swe_toml(40, 12, 0.1, bot), ov);
        const RestDrift d = drift_from_rest(sc);
        std::printf("[swe rest] %-11s %-7s %s  max|eta - eta0| %.2e  max|q| %.2e\n", lim.c_str(), flux.c_str(),
                    bot.substr(20, 5).c_str(), d.eta, d.q);
        EXPECT_LT(d.eta, 1e-12) << lim << " " << flux << " " << bot;
        EXPECT_LT(d.q, 1e-12) << lim << " " << flux << " " << bot;
      }
  // a map: a 2-D mound that is a dry island in the middle, periodic in y
  const Scene sc = test::mound_island_scene(run);
  const auto d = drift_from_rest(sc);
  std::printf("[swe rest] map with a dry island  max|eta - eta0| %.2e  max|q| %.2e\n", d.eta, d.q);
  EXPECT_LT(d.eta, 1e-12);
  EXPECT_LT(d.q, 1e-12);
  auto m = swe_model<double>(sc);
  EXPECT_GT(m->bottom(12 * 30 + 15), 0.0) << "the island must be dry land";
  // half-cell walls (edge cells of half the width) over both bottoms and
  // both limiters: the doubled rate of an edge cell doubles a zero
  for (const std::string lim : {"minmod", "mc"})
    for (const auto& bot : bottoms) {
      auto ov = run;
      ov.push_back("model.limiter=\"" + lim + "\"");
      const auto dh = drift_from_rest(test::scene_from(swe_toml(40, 12, 0.1, bot, "kind = \"half_cell\""), ov));
      std::printf("[swe rest] half_cell %-7s %s  max|eta - eta0| %.2e  max|q| %.2e\n", lim.c_str(),
                  bot.substr(20, 5).c_str(), dh.eta, dh.q);
      EXPECT_LT(dh.eta, 1e-12) << lim << " " << bot;
      EXPECT_LT(dh.q, 1e-12) << lim << " " << bot;
    }
}

TEST(ShallowWater, MassIsConservedWithWallsAndPeriodicEdges) {
  // Every face flux enters one cell and leaves the next, walls pass no mass:
  // sum eta changes only by the round-off of adding the fluxes, ~eps x mass
  // x (cells touched) per step, below 1e-12 of the mass over these 300 steps.
  const std::string bump =
      "[bathymetry]\nkind = \"bar\"\ndepth = 0.5\nshallow = 0.1\ncenter = 2.0\nwidth = 1.0\n"
      "[[disturbance]]\nkind = \"position\"\namplitude = 0.1\nradius = 0.3\ncenter = [1.0, 1.0]\n";
  // half_cell: the mass counts an edge cell's half area, which its doubled
  // rate fills at the same flux
  for (const std::string edges : {"kind = \"vertical\"", "kind = \"periodic\"", "kind = \"half_cell\"",
                                  "kind = \"half_cell\"\nsouth = \"vertical\"\nnorth = \"vertical\""}) {
    const Scene sc = test::scene_from(swe_toml(40, 24, 0.1, bump, edges), {"time.t_end=0.6", "time.dt=0.002"});
    auto m = swe_model<double>(sc);
    double m0 = -1, worst = 0, moved = 0;
    swe_run<double>(sc, *m, [&](double, const double* y) {
      const double M = m->mass(y);
      if (m0 < 0) m0 = M;
      worst = std::max(worst, std::abs(M - m0));
      moved = std::max(moved, std::abs(y[m->nodes() + 20 * 40 + 20]));
    });
    std::string label = edges;
    std::replace(label.begin(), label.end(), '\n', ' ');
    std::printf("[swe mass] %s: max |M - M0| / M0 = %.2e\n", label.c_str(), worst / m0);
    EXPECT_LT(worst, 1e-12 * m0) << edges;
    EXPECT_GT(moved, 1e-3) << "the bump must have moved water: " << edges;
  }
}

TEST(ShallowWater, MomentumIsConservedOverAFlatBottomWithPeriodicEdges) {
  // Flat bottom: the source vanishes up to the round-off of forming
  // b = eta - h at the faces (~eps d), and the pressure corrections with it;
  // fluxes telescope. The momentum changes by ~eps g d^2 / 2 per face and
  // step: 1e-12 of the initial momentum bounds it with a wide margin.
  const std::string kick =
      "[bathymetry]\nkind = \"flat\"\ndepth = 0.4\n"
      "[[disturbance]]\nkind = \"velocity\"\namplitude = 0.3\nradius = 0.4\ndirection = [1.0, 0.5, 0.0]\n"
      "[[disturbance]]\nkind = \"position\"\namplitude = 0.05\nradius = 0.3\ncenter = [0.8, 1.5]\n";
  const Scene sc = test::scene_from(swe_toml(32, 32, 0.1, kick, "kind = \"periodic\""), {"time.t_end=0.5", "time.dt=0.002"});
  auto m = swe_model<double>(sc);
  std::array<double, 2> p0{0, 0};
  double worst = 0;
  bool first = true;
  swe_run<double>(sc, *m, [&](double, const double* y) {
    const auto p = m->momentum(y).linear;
    if (first) p0 = {p[0], p[1]}, first = false;
    worst = std::max({worst, std::abs(p[0] - p0[0]), std::abs(p[1] - p0[1])});
  });
  std::printf("[swe momentum] max |P - P0| / |P0| = %.2e\n", worst / std::hypot(p0[0], p0[1]));
  ASSERT_GT(std::abs(p0[0]), 1e-3);
  EXPECT_LT(worst, 1e-12 * std::hypot(p0[0], p0[1]));
}

// The phase speed of a small right-running long wave eta = A cos(k x),
// h u = c A cos(k x), measured from its Fourier phase after 0.4 periods.
double measured_speed(int cells_per_wavelength) {
  const int nx = cells_per_wavelength;
  const double L = 4.0, h = L / nx, d = 0.5, A = 1e-4 * d;
  const Scene sc0 = test::scene_from(swe_toml(nx, 3, h, "[bathymetry]\ndepth = 0.5\n", "kind = \"periodic\""),
                                     {"model.limiter=\"mc\""});
  const double k = 2 * std::numbers::pi / L, c = require_model(sc0).omega(sc0, k, 0) / k;
  Scene sc = sc0;
  sc.time.t_end = 0.4 * L / c;
  sc.time.dt = 0.1 * h / c;
  auto m = swe_model<double>(sc);
  const std::size_t n = m->nodes();
  const auto y = swe_run<double>(sc, *m, {}, [&](double* s) {
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < nx; ++i) {
        const double e = A * std::cos(k * i * h);
        s[j * nx + i] = e;
        s[n + j * nx + i] = c * e;
      }
  });
  double C = 0, S = 0;
  for (int i = 0; i < nx; ++i) {
    C += y[i] * std::cos(k * i * h);
    S += y[i] * std::sin(k * i * h);
  }
  return std::atan2(S, C) / (k * sc.time.t_end) / c;  // speed / sqrt(g d)
}

TEST(ShallowWater, LinearWaveSpeedIsItsOwnDispersionRelation) {
  // omega = sqrt(g d) k: the semi-discrete MUSCL scheme's phase error falls
  // at second order in k dx, the amplitude's nonlinear speed-up is
  // O(A / d) = 1e-4 and the time error O((c dt k)^3) far below that.
  const double e16 = std::abs(measured_speed(16) - 1), e32 = std::abs(measured_speed(32) - 1);
  const double e64 = std::abs(measured_speed(64) - 1);
  std::printf("[swe speed] relative speed error 16/32/64 cells a wavelength: %.3e %.3e %.3e\n", e16, e32, e64);
  EXPECT_LT(e64, 2e-3);
  EXPECT_LT(e32, 0.5 * e16);  // converging, at least first order
}

// The fundamental seiche of a channel nx cells long: eta = A cos(pi x / L)
// at rest, measured angular frequency over omega = sqrt(g d) pi / L, with L
// and the cells' centres as the edge kind puts them.
double seiche_ratio(const std::string& edge, int nx) {
  const double h = 0.1, d = 0.5, A = 1e-4 * d;
  const bool half = edge == "half_cell";
  const double L = half ? (nx - 1) * h : nx * h, x0 = half ? 0.0 : 0.5 * h;  // walls at x = 0, L
  Scene sc = test::scene_from(swe_toml(nx, 3, h, "[bathymetry]\ndepth = 0.5\n",
                                       "kind = \"" + edge + "\"\nsouth = \"periodic\"\nnorth = \"periodic\""),
                              {"model.limiter=\"mc\""});
  const double c = std::sqrt(9.81 * d), w = c * std::numbers::pi / L;
  sc.time.dt = 0.1 * h / c;
  sc.time.t_end = 3 * 2 * std::numbers::pi / w;
  auto m = swe_model<double>(sc);
  std::vector<double> z;
  swe_run<double>(sc, *m, [&](double, const double* y) { z.push_back(y[nx / 4]); }, [&](double* s) {
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < nx; ++i) s[j * nx + i] = A * std::cos(std::numbers::pi * (x0 + i * h) / L);
  });
  return test::crossing_omega(z, sc.time.dt) / w;
}

TEST(ShallowWater, TheSeicheOfEachWallKindHasItsTanksLength) {
  // vertical walls are the cell faces (L = nx h), half_cell walls pass
  // through the edge nodes (L = (nx - 1) h, as on the lattice and in the
  // other models): the two fundamentals differ by 1 / (nx - 1) = 2.5 %.
  // Each is within a fifth of that of its own: the scheme's O((k h)^2)
  // phase error ((pi / 40)^2 ~ 6e-3 at most) and the crossings'
  // interpolation (60 steps a half period: 1e-4).
  const int nx = 41;
  for (const std::string e : {"half_cell", "vertical"}) {
    const double r = seiche_ratio(e, nx);
    std::printf("[swe seiche] %s: omega / (sqrt(g d) pi / L) = %.5f\n", e.c_str(), r);
    EXPECT_NEAR(r, 1.0, 0.2 / (nx - 1)) << e;
  }
}

TEST(ShallowWater, JacobiansAreFiniteDifferencesOfTheRightHandSide) {
  // Wet, smooth, subsonic state with the first-order scheme: rhs is smooth
  // there, so the coloured triplets, the directional derivative and a
  // one-sided difference agree to the differences' truncation (~1e-6 here).
  Scene sc = test::scene_from(swe_toml(12, 9, 0.1, "[bathymetry]\nkind = \"bar\"\ndepth = 0.5\nshallow = 0.2\n"
                                                   "center = 0.6\nwidth = 0.4\n",
                                       "kind = \"vertical\"\nsouth = \"periodic\"\nnorth = \"periodic\""),
                              {"model.limiter=\"first_order\""});
  auto m = swe_model<double>(sc);
  const std::size_t N = m->state_size(), n = m->nodes();
  auto y = test::random_vector<double>(N, 0.02, 1);
  for (std::size_t k = n; k < N; ++k) y[k] *= 5;  // velocities ~0.2 m/s
  const auto w = test::random_vector<double>(N, 1.0, 2);
  std::vector<double> jw(N), f0(N), f1(N), yp(N);
  m->rhs_jac_vec(0, y.data(), w.data(), jw.data());
  std::vector<Eigen::Triplet<double>> trip;
  m->rhs_jacobian_triplets(0, y.data(), trip);
  std::vector<double> tw(N, 0.0);
  for (const auto& e : trip) tw[e.row()] += e.value() * w[e.col()];
  const double dl = 1e-7;
  for (std::size_t k = 0; k < N; ++k) yp[k] = y[k] + dl * w[k];
  m->rhs(0, y.data(), f0.data());
  m->rhs(0, yp.data(), f1.data());
  double scale = 0, e_trip = 0, e_fd = 0;
  for (std::size_t k = 0; k < N; ++k) {
    scale = std::max(scale, std::abs(jw[k]));
    e_trip = std::max(e_trip, std::abs(tw[k] - jw[k]));
    e_fd = std::max(e_fd, std::abs((f1[k] - f0[k]) / dl - jw[k]));
  }
  EXPECT_LT(e_trip, 1e-6 * scale);
  EXPECT_LT(e_fd, 1e-5 * scale);
}

TEST(ShallowWater, FloatFollowsDoubleToItsPrecision) {
  // A bump over a bar for 100 steps: float's round-off (~1e-7 of d) grows
  // with the steps but stays within 1e-5 of the depth.
  const Scene sc = test::scene_from(swe_toml(30, 20, 0.1,
                                             "[bathymetry]\nkind = \"bar\"\ndepth = 0.5\nshallow = 0.2\ncenter = 1.5\n"
                                             "width = 0.5\n[[disturbance]]\nkind = \"position\"\namplitude = 0.05\n"
                                             "radius = 0.3\n"),
                                    {"time.t_end=0.2", "time.dt=0.002"});
  auto md = swe_model<double>(sc);
  auto mf = swe_model<float>(sc);
  const auto yd = swe_run<double>(sc, *md);
  const auto yf = swe_run<float>(sc, *mf);
  double e = 0;
  for (std::size_t k = 0; k < md->nodes(); ++k) e = std::max(e, std::abs(yd[k] - double(yf[k])));
  EXPECT_LT(e, 1e-5 * 0.5);
  EXPECT_GT(std::abs(yd[10 * 30 + 15]), 1e-4) << "the bump must have spread";
}

TEST(ShallowWater, AWaveMakerSendsWavesIn) {
  const Scene sc = test::scene_from(swe_toml(60, 5, 0.1,
                                             "[bathymetry]\ndepth = 0.5\n"
                                             "[[wavemaker]]\nedge = \"west\"\namplitude = 0.01\nperiod = 1.0\n",
                                             "kind = \"vertical\"\nsouth = \"periodic\"\nnorth = \"periodic\""),
                                    {"time.t_end=2.0", "time.dt=0.005"});
  auto m = swe_model<double>(sc);
  const auto y = swe_run<double>(sc, *m);
  // sqrt(g d) t = 4.4 m > the 2 m to x = 2: the train has passed there
  double amp = 0;
  for (int i = 15; i < 25; ++i) amp = std::max(amp, std::abs(y[2 * 60 + i]));
  EXPECT_GT(amp, 0.003);
  EXPECT_LT(amp, 0.03);
}

TEST(ShallowWater, TheSpongeAbsorbsWhatTheWallsReflect) {
  // A pulse of length ~0.2 m (omega ~ sqrt(g d) / 0.2 ~ 11 / s) runs into
  // sponges of 1 m at a rate of 10 / s (docs/theory.md s.9: comparable with
  // omega, wide against the pulse) and back: little energy comes back,
  // while between walls the pulse keeps most of its energy.
  auto energy_after = [](const std::string& edge) {
    const int nx = 120, ny = 44;  // 44 rows: the reader wants the sponge narrower than half the grid
    const Scene sc = test::scene_from(
        swe_toml(nx, ny, 0.05, "[bathymetry]\ndepth = 0.5\n",
                 "kind = \"" + edge + "\"\nsouth = \"periodic\"\nnorth = \"periodic\"\nsponge_width = 1.0\nsponge_rate = 10.0"),
        {"time.t_end=4.0", "time.dt=0.004"});
    auto m = swe_model<double>(sc);
    double e0 = -1;
    const auto y = swe_run<double>(
        sc, *m,
        [&](double, const double* s) {
          if (e0 < 0) e0 = m->energy(s).total();
        },
        [&](double* s) {  // a plane pulse: the same in every row
          for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) s[j * nx + i] = 0.01 * std::exp(-std::pow((i - 60) * 0.05 / 0.2, 2) / 2);
        });
    return m->energy(y.data()).total() / e0;
  };
  const double walls = energy_after("vertical"), sponge = energy_after("absorbing");
  std::printf("[swe sponge] energy left after 4 s: walls %.3f, sponges %.2e\n", walls, sponge);
  EXPECT_GT(walls, 0.5);
  EXPECT_LT(sponge, 0.02 * walls);
}

TEST(ShallowWater, ThreadedRhsEqualsTheClearOneExactly) {
  // rhs is the fast pass (models/shallow_water_fast.cpp), on threads at this
  // size: the clear operations in the clear order, each block of rows
  // writing only its own cells, so the values are equal bit for bit (bound
  // 0; tests/models/shallow_water_fast_test.cpp covers every edge kind).
  const int N = 260;
  const Scene sc = test::scene_from(swe_toml(N, N, 0.05,
                                             "[bathymetry]\nkind = \"bar\"\ndepth = 0.5\nshallow = -0.05\n"
                                             "center = 4.0\nwidth = 1.0\n",
                                             "kind = \"vertical\"\nsouth = \"periodic\"\nnorth = \"periodic\""));
  ASSERT_GE(sc.params.nodes(), static_cast<int>(ShallowWaterModel<double>::kThreadedNodes));
  auto m = swe_model<double>(sc);
  const std::size_t n = m->nodes();
  auto y = test::random_vector<double>(3 * n, 0.05, 3);
  m->project(0, y.data());
  std::vector<double> a(3 * n), b(3 * n);
  m->rhs(0, y.data(), a.data());
  m->reference_rhs(0, y.data(), b.data());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < 3 * n; ++k) differ += a[k] != b[k];
  EXPECT_EQ(differ, 0u);
}

std::string refusal(const std::string& toml, const std::vector<std::string>& ov = {}, std::string* what = nullptr) {
  try {
    check_runnable(test::scene_from(toml, ov));
  } catch (const SceneError& e) {
    if (what) *what = e.what();
    return e.key();
  }
  return "<accepted>";
}

TEST(ShallowWater, SplitIntegratorsAreRefusedNamingTimeIntegrator) {
  for (const auto& info : integrator_registry()) {
    std::string what;
    const std::string key = refusal(swe_toml(8, 8, 0.1), {"time.integrator=\"" + info.name + "\""}, &what);
    if (info.second_order) {
      EXPECT_EQ(key, "time.integrator") << info.name;
      EXPECT_NE(what.find("first-order"), std::string::npos) << what;
    } else {
      EXPECT_EQ(key, "<accepted>") << info.name << ": " << what;
    }
  }
}

TEST(ShallowWater, UnsupportedFeaturesAreRefusedNamingTheKey) {
  EXPECT_EQ(refusal(swe_toml(8, 8, 0.1, "", "kind = \"fixed\"")), "boundary.west");
  EXPECT_EQ(refusal(swe_toml(8, 8, 0.1, "[[constraint]]\nradius = 0.2\n")), "constraint[0].kind");
  EXPECT_EQ(refusal(swe_toml(8, 8, 0.1, "[[object]]\npath = [[0.0, 0.4, 0.4, 0.0]]\n")), "object[0]");
  EXPECT_EQ(refusal(swe_toml(8, 8, 0.1, "[[disturbance]]\nkind = \"force\"\n")), "disturbance[0].kind");
  EXPECT_EQ(refusal(swe_toml(8, 8, 0.1, "[[disturbance]]\nkind = \"velocity\"\n")), "disturbance[0].direction");
  EXPECT_EQ(refusal(swe_toml(8, 8, 0.1, "[[disturbance]]\nkind = \"position\"\ndirection = [1.0, 0.0, 1.0]\n")),
            "disturbance[0].direction");
  EXPECT_EQ(refusal(swe_toml(8, 8, 0.1), {"model.limiter=\"superbee\""}), "model.limiter");
  EXPECT_EQ(refusal(swe_toml(8, 8, 0.1), {"model.dry_tolerance=0.0"}), "model.dry_tolerance");
  // the spring-mass models refuse the step disturbance
  EXPECT_EQ(refusal("[[disturbance]]\nkind = \"step\"\n"), "disturbance[0].kind");
}

}  // namespace
}  // namespace wavetank
