// The trigonometric (Gautschi-type) method against the exact linear lattice
// (reference/linear_reference.hpp, kind lattice) at dt = 0.4, 2 and 10: the
// transform route for every edge kind a transform diagonalises, the full 3-D
// model (vertical by transform, in-plane by Lanczos), the Lanczos route
// forced, and an island (no transform: Lanczos against the eigen route). And
// what happens for s = 1, where the lattice has no linear vertical part.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/registry.hpp"
#include "integrators/trigonometric.hpp"
#include "reference/linear_reference.hpp"
#include "run/driver.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::scene_from;

// 14 x 12 pre-tensioned lattice (s = 0.8, Table 1 otherwise, damped), a
// velocity and a position kick of amplitude 1e-6: the cubic nonlinearity is
// ~1e-12 relative, far below the tolerances judged.
Scene lattice(const std::string& model, const std::string& boundary, const std::string& extra = "") {
  const bool height = model == "height";
  return scene_from("[grid]\nnx = 14\nny = 12\n[model]\nkind = \"" + model + "\"\ns = 0.8\n[boundary]\nkind = \"" +
                    boundary + "\"\n" +
                    (height ? "[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n" : std::string()) + extra +
                    "[time]\ndt = 0.4\nt_end = 40.0\n"
                    "[[disturbance]]\nkind = \"velocity\"\ncenter = [5.0, 4.0]\nradius = 1.5\namplitude = 1e-6\n"
                    "[[disturbance]]\nkind = \"position\"\ncenter = [8.0, 7.0]\nradius = 1.0\namplitude = 2e-6\n"
                    "[record]\nseries_dt = 40.0\nsnapshots = [10.0, 20.0, 40.0]\n");
}

struct Result {
  std::vector<std::vector<double>> z;
  std::string message, route;
};

Result run(Scene sc, const std::string& integrator, double dt, const Options& opt = {}) {
  sc.time.integrator = integrator;
  sc.time.dt = dt;
  for (const auto& [k, v] : opt) sc.integrator_options[k] = v;
  auto model = make_model<double>(sc);
  auto integ = make_integrator<double>(integrator);
  SnapshotHeights<double> snaps;
  const RunReport rep = run_observed<double>(sc, *model, *integ, integrator_config(sc), &snaps);
  Result r;
  if (rep.status != RunStatus::completed) r.message = rep.message;
  r.z = snaps.heights;
  return r;
}

// max over snapshots of max |z - z_exact| / max |z_exact|
double error_vs_lattice(const Scene& sc, const Result& r) {
  if (!r.message.empty() || r.z.size() != sc.record.snapshots.size()) return INFINITY;
  LinearReference ref(sc, ReferenceKind::lattice);
  const std::size_t n = static_cast<std::size_t>(sc.params.nodes());
  std::vector<double> z(n), vz(n);
  double e = 0;
  for (std::size_t s = 0; s < r.z.size(); ++s) {
    ref.state_at(sc.record.snapshots[s], z.data(), vz.data());
    double num = 0, den = 0;
    for (std::size_t k = 0; k < n; ++k) {
      num = std::max(num, std::abs(r.z[s][k] - z[k]));
      den = std::max(den, std::abs(z[k]));
    }
    e = std::max(e, num / den);
  }
  return e;
}

// The tolerance: per step the propagator is exact and the remainder g is
// the nonlinearity (~1e-12 relative) plus round-off (transforms: ~1e-15
// relative per application, three a step); over 100 steps (dt 0.4) that is
// ~1e-13. Lanczos stops at a relative change of 1e-12 between checks.
// 1e-9 leaves three decades; velocity Verlet at dt 0.4 is off by ~1e-2.
constexpr double kExact = 1e-9;

struct Case {
  const char* label;
  const char* model;
  const char* boundary;
  const char* extra;
  bool krylov;
};

class ExactLattice : public ::testing::TestWithParam<Case> {};

TEST_P(ExactLattice, GautschiIsExactInTimeAtAnyStep) {
  const Case& c = GetParam();
  const Scene sc = lattice(c.model, c.boundary, c.extra);
  Options opt;
  if (c.krylov) opt["route"] = std::string("krylov");
  for (double dt : {0.4, 2.0, 10.0}) {
    const Result r = run(sc, "gautschi", dt, opt);
    ASSERT_TRUE(r.message.empty()) << c.label << " dt " << dt << ": " << r.message;
    const double e = error_vs_lattice(sc, r);
    std::printf("[exact] gautschi %-26s dt %5.1f  max rel err %.3e\n", c.label, dt, e);
    EXPECT_LT(e, kExact) << c.label << " dt " << dt;
  }
  // the comparison can fail: a second-order method at the paper's dt
  EXPECT_GT(error_vs_lattice(sc, run(sc, "velocity_verlet", 0.4)), 1e-4) << c.label;
}

INSTANTIATE_TEST_SUITE_P(
    Routes, ExactLattice,
    ::testing::Values(Case{"height_periodic_dft", "height", "periodic", "", false},
                      Case{"height_fixed_dst", "height", "fixed", "", false},
                      Case{"height_half_cell_dct", "height", "half_cell", "", false},
                      Case{"spring_mass_periodic", "spring_mass", "periodic", "", false},
                      Case{"spring_mass_fixed", "spring_mass", "fixed", "", false},
                      Case{"height_periodic_krylov", "height", "periodic", "", true},
                      Case{"height_fixed_krylov", "height", "fixed", "", true},
                      Case{"height_island_krylov", "height", "fixed",
                           "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [9.0, 5.0]\nradius = 1.2\n",
                           false}),
    [](const auto& p) { return std::string(p.param.label); });

TEST(Gautschi, TheRouteFollowsTheEdges) {
  auto route_of = [](const Scene& sc) {
    auto model = make_model<double>(sc);
    auto integ = make_integrator<double>("gautschi");
    std::vector<double> y(model->state_size(), 0.0);
    integ->init(*model, y.data(), 0.0, integrator_config(sc));
    return dynamic_cast<const Trigonometric&>(*integ).route();
  };
  const std::string periodic = route_of(lattice("height", "periodic"));
  const std::string full = route_of(lattice("spring_mass", "fixed"));
  const std::string island = route_of(
      lattice("height", "fixed", "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [9.0, 5.0]\nradius = 1.2\n"));
  const std::string walls = route_of(lattice("height", "vertical"));
  EXPECT_NE(periodic.find("fftw dft"), std::string::npos) << periodic;
  EXPECT_NE(full.find("fftw dst1"), std::string::npos) << full;
  EXPECT_NE(full.find("in-plane: Lanczos"), std::string::npos) << full;
  EXPECT_NE(island.find("Lanczos (Krylov) on every component"), std::string::npos) << island;
  EXPECT_NE(walls.find("Lanczos (Krylov) on every component"), std::string::npos) << walls;
}

TEST(Gautschi, KrylovBeyondItsDimensionIsAFailureNamingTheKey) {
  // dt 10 needs ~30 Lanczos steps (h omega_max ~ 24 here); 8 cannot do it
  const Scene sc = lattice("height", "periodic");
  const Result r = run(sc, "gautschi", 10.0, {{"route", std::string("krylov")}, {"krylov_max", 8LL}});
  EXPECT_NE(r.message.find("krylov_max"), std::string::npos) << r.message;
}

TEST(Gautschi, WithoutLinearVerticalStiffnessItIsVelocityVerlet) {
  // s = 1 (the paper's springs): L has no vertical part, every vertical
  // function is its value at z = -h^2 beta^2/4, which for gamma = 0 is z = 0:
  // cos = sinc = psi = psi0 = psi1 = phi = 1, xi sin = 0, and the step is
  //   x1 = x0 + h v0 + h^2/2 g0,  v1 = v0 + h/2 (g0 + g1),  g = a(x):
  // velocity Verlet exactly (up to the transforms' round-off, ~1e-16 a step).
  Scene sc = scene_from(
      "[grid]\nnx = 12\nny = 12\n[model]\nkind = \"height\"\ngamma = 0.0\n[[constraint]]\nkind = \"vertical\"\n"
      "shape = \"all\"\n[time]\nt_end = 20.0\n[[disturbance]]\ncenter = [5.5, 5.5]\nradius = 2.0\namplitude = 1.0\n"
      "[record]\nseries_dt = 20.0\nsnapshots = [20.0]\n");
  const Result g = run(sc, "gautschi", 0.2), v = run(sc, "velocity_verlet", 0.2);
  ASSERT_TRUE(g.message.empty() && v.message.empty()) << g.message << v.message;
  double d = 0, s = 0;
  for (std::size_t k = 0; k < v.z[0].size(); ++k) {
    d = std::max(d, std::abs(g.z[0][k] - v.z[0][k]));
    s = std::max(s, std::abs(v.z[0][k]));
  }
  std::printf("[s = 1] gautschi vs velocity_verlet: max diff %.3e of %.3e\n", d, s);
  EXPECT_LT(d, 1e-11 * s);
  EXPECT_GT(s, 1e-3);
}

}  // namespace
}  // namespace wavetank
