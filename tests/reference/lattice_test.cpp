// The linear lattice references against independent solutions: closed-form
// single modes, the dispersion relation against the model's own Jacobian, a
// small-step RK4 of the model's linear operator, the eigen route, and the
// symplectic-Euler iteration of that operator.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "models/spring_mass.hpp"
#include "reference/dispersion.hpp"
#include "reference/linear_reference.hpp"
#include "tests/reference/ref_util.hpp"

namespace wavetank {
namespace {

using test::lattice_toml;
using test::max_abs;
using test::max_diff;

struct Case {
  const char* boundary;
  double gamma;
};
const Case kCases[] = {{"periodic", 0.0}, {"periodic", 0.3}, {"fixed", 0.0},
                       {"fixed", 0.3},    {"half_cell", 0.0}, {"half_cell", 0.3}};

// Mode shape of axis index p for an edge kind (the transform's basis function).
double axis_shape(const std::string& b, int p, int i, int n) {
  if (b == "periodic") return std::cos(2 * M_PI * p * i / n);
  if (b == "fixed") return std::sin(M_PI * p * i / (n - 1));
  return std::cos(M_PI * p * i / (n - 1));
}
double axis_angle(const std::string& b, int p, int n) {
  return b == "periodic" ? 2 * M_PI * p / n : M_PI * p / (n - 1);
}

// The model's Jacobian at rest maps each transform mode to -omega^2(k) times
// itself, with and without diagonals: the derivation of docs/theory.md s.2 and
// the exactness of DFT / DST-I / DCT-I for these edges.
TEST(LatticeReference, ModesAreEigenvectorsOfTheModelJacobian) {
  for (const char* b : {"periodic", "fixed", "half_cell"})
    for (bool diag : {true, false}) {
      const Scene sc = test::scene_from(lattice_toml(b, 0.0), {std::string("grid.diagonals=") + (diag ? "true" : "false")});
      HeightModel<double> model(sc);
      const auto J = test::linear_operator(model);
      const int nx = sc.params.nx, ny = sc.params.ny;
      for (auto [p, q] : {std::pair{1, 1}, std::pair{3, 2}, std::pair{5, 4}}) {
        Eigen::VectorXd phi(nx * ny);
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) phi[j * nx + i] = axis_shape(b, p, i, nx) * axis_shape(b, q, j, ny);
        const double lam = lattice_omega2(sc.params, axis_angle(b, p, nx), axis_angle(b, q, ny));
        const Eigen::VectorXd r = J * phi + lam * phi;
        // exact identity; only summation round-off of ~10 terms of size <= 2 kt / m
        EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-14 * 10) << b << " diag " << diag << " mode " << p << "," << q;
      }
    }
}

// One mode evolves as its closed form: under-, critically and over-damped
// and the omega = 0 mode, compared with the textbook solutions.
TEST(LatticeReference, SingleModeFollowsClosedForm) {
  const Scene base = test::scene_from(lattice_toml("periodic", 0.0));
  const int nx = base.params.nx, ny = base.params.ny, p = 3, q = 2;
  const double lam = lattice_omega2(base.params, 2 * M_PI * p / nx, 2 * M_PI * q / ny);
  const double w = std::sqrt(lam), m = base.params.m;
  const double q0 = 0.7, v0 = -0.4;
  for (double gam : {0.0, 0.5 * m * w, 2 * m * w, 5 * m * w}) {  // g = gamma/m: 0, w/2, 2w (critical), 5w
    Scene sc = base;
    sc.params.gamma = gam;
    LinearReference ref(sc, ReferenceKind::lattice);
    std::vector<double> x(nx * ny), v(nx * ny), z(nx * ny), vz(nx * ny);
    for (int pass = 0; pass < 2; ++pass) {  // the mode, then the mean (omega = 0) mode
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const double phi = pass == 0 ? std::cos(2 * M_PI * (double(p) * i / nx + double(q) * j / ny)) : 1.0;
          x[j * nx + i] = q0 * phi;
          v[j * nx + i] = v0 * phi;
        }
      ref.set_initial_state(x.data(), v.data());
      for (double t : {0.0, 1.3, 7.7, 25.0}) {
        ref.state_at(t, z.data(), vz.data());
        const double a = 0.5 * gam / m, L = pass == 0 ? lam : 0.0;
        double qt;
        if (pass == 1) qt = gam == 0 ? q0 + v0 * t : q0 + v0 * (1 - std::exp(-2 * a * t)) / (2 * a);
        else if (std::abs(a * a - L) < 1e-12 * L) qt = std::exp(-a * t) * (q0 + (v0 + a * q0) * t);
        else if (a * a < L) {
          const double wd = std::sqrt(L - a * a);
          qt = std::exp(-a * t) * (q0 * std::cos(wd * t) + (v0 + a * q0) / wd * std::sin(wd * t));
        } else {
          const double mu = std::sqrt(a * a - L);
          qt = std::exp(-a * t) * (q0 * std::cosh(mu * t) + (v0 + a * q0) / mu * std::sinh(mu * t));
        }
        double err = 0;
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) {
            const double phi = pass == 0 ? std::cos(2 * M_PI * (double(p) * i / nx + double(q) * j / ny)) : 1.0;
            err = std::max(err, std::abs(z[j * nx + i] - qt * phi));
          }
        // transform round-off only: ~ log2(N) eps relative to |q0| + |v0| t
        EXPECT_LT(err, 1e-13 * (1 + std::abs(v0) * t)) << "gamma " << gam << " pass " << pass << " t " << t;
      }
    }
  }
}

// RK4 of y' = [v; J x - g v] with the model's own J, dt = 5e-4 to t = 8.
// Truncation bound t w_max^5 dt^4 / 120 with w_max^2 <= 16 kt / m = 5.6:
// 8 * 75 * 6.3e-14 / 120 ~ 3e-13; round-off over 16000 steps <~ 2e-12.
TEST(LatticeReference, MatchesSmallStepRK4OfTheModelOperator) {
  std::vector<Case> cases(std::begin(kCases), std::end(kCases));
  cases.push_back({"vertical", 0.3});  // the paper's edge: eigen route
  for (const auto& cs : cases) {
    const Scene sc = test::scene_from(lattice_toml(cs.boundary, cs.gamma));
    HeightModel<double> model(sc);
    test::OperatorRK4 rk4(model);
    const int n = rk4.size();
    LinearReference ref(sc, ReferenceKind::lattice);
    std::vector<double> z(n), vz(n);
    const double dt = 5e-4;
    for (double t_out : {2.0, 8.0}) {
      rk4.advance_to(t_out, dt);
      ref.state_at(t_out, z.data(), vz.data());
      const std::vector<double> xr = rk4.x();
      const double scale = max_abs(xr) + 1e-30;
      const double err = max_diff(xr, z) / scale;
      EXPECT_LT(err, 1e-11) << cs.boundary << " gamma " << cs.gamma << " t " << t_out;
      RecordProperty(std::string("rk4_rel_err_") + cs.boundary + (cs.gamma > 0 ? "_damped" : ""), std::to_string(err));
      std::printf("[rk4] %-9s gamma %.1f t %.0f: max|z_rk4 - z_ref|/max|z| = %.2e\n", cs.boundary, cs.gamma, t_out, err);
    }
  }
}

// Eigen route == transform route where both apply (both exact; difference is
// the eigen-solver's accuracy, ~ n eps relative).
TEST(LatticeReference, EigenRouteMatchesTransforms) {
  for (const auto& cs : kCases) {
    const Scene sc = test::scene_from(lattice_toml(cs.boundary, cs.gamma));
    LinearReference tr(sc, ReferenceKind::lattice), ei(sc, ReferenceKind::lattice, {}, true);
    EXPECT_NE(tr.basis().route().find("fftw"), std::string::npos);
    EXPECT_NE(ei.basis().route().find("eigen"), std::string::npos);
    const std::size_t n = sc.params.nodes();
    std::vector<double> z1(n), v1(n), z2(n), v2(n);
    for (double t : {0.0, 3.0, 8.0}) {
      tr.state_at(t, z1.data(), v1.data());
      ei.state_at(t, z2.data(), v2.data());
      const double err = max_diff(z1, z2) / max_abs(z1);
      EXPECT_LT(err, 1e-12) << cs.boundary << " t " << t;
    }
  }
}

// Scheme-exact == symplectic Euler iterated on the model's linear operator
// (v += (J x - g v) dt; x += v dt), to round-off: 20 steps of a linear map.
TEST(LatticeReference, SchemeExactEqualsSymplecticEulerOnLinearOperator) {
  for (const auto& cs : kCases) {
    const Scene sc = test::scene_from(lattice_toml(cs.boundary, cs.gamma));
    HeightModel<double> model(sc);
    const auto J = test::linear_operator(model);
    std::vector<double> x, v;
    test::initial_state(model, x, v);
    const int n = static_cast<int>(model.ndof());
    Eigen::VectorXd g(n);
    for (int k = 0; k < n; ++k) g[k] = model.is_free(k) ? cs.gamma / sc.params.m : 0.0;
    Eigen::VectorXd X = Eigen::Map<Eigen::VectorXd>(x.data(), n), V = Eigen::Map<Eigen::VectorXd>(v.data(), n);
    LinearReference ref(sc, ReferenceKind::scheme);
    std::vector<double> z(n), vz(n);
    const double dt = sc.time.dt;
    for (int step = 1; step <= 20; ++step) {
      V += dt * (J * X - g.cwiseProduct(V));
      X += dt * V;
      ref.state_at(step * dt, z.data(), vz.data());
      std::vector<double> xr(X.data(), X.data() + n);
      // each step is a product with entries <= 1 + w^2 dt^2; ~ step * 10 eps
      EXPECT_LT(max_diff(xr, z) / max_abs(xr), 1e-13 * step) << cs.boundary << " step " << step;
    }
  }
}

// Float transforms (fftwf) agree with double ones to single precision.
TEST(LatticeReference, FloatTransformsAgreeToSinglePrecision) {
  for (const char* b : {"periodic", "fixed", "half_cell"}) {
    const Scene sd = test::scene_from(lattice_toml(b, 0.1));
    const Scene sf = test::scene_from(lattice_toml(b, 0.1), {"model.precision=\"float\""});
    LinearReference rd(sd, ReferenceKind::lattice), rf(sf, ReferenceKind::lattice);
    EXPECT_EQ(rf.basis().precision(), "float");
    std::vector<double> z1(sd.params.nodes()), v1(z1), z2(z1), v2(z1);
    rd.state_at(5.0, z1.data(), v1.data());
    rf.state_at(5.0, z2.data(), v2.data());
    // two float transforms of ~120 points: a few ulp of 6e-8 times log2 N
    EXPECT_LT(max_diff(z1, z2) / max_abs(z1), 2e-6) << b;
  }
}

TEST(LatticeReference, RefusesThePapersUnstressedModel) {
  const Scene sc = test::scene_from(lattice_toml("periodic", 0.0), {"model.s=1.0"});
  try {
    LinearReference ref(sc, ReferenceKind::lattice);
    FAIL() << "accepted s = 1";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "model.s");
    EXPECT_NE(std::string(e.what()).find("no linear vertical stiffness"), std::string::npos);
  }
}

// The paper's edge takes the eigen route, at the paper's 50 x 50 too (once
// refused past ~40 x 40; the agreement there and the size limit are in
// eigen_basis_test.cpp).
TEST(LatticeReference, EigenRouteForPaperEdgesAtThePapersGrid) {
  Scene sc = test::scene_from(lattice_toml("vertical", 0.1));
  LinearReference ref(sc, ReferenceKind::lattice);
  EXPECT_NE(ref.basis().route().find("eigen"), std::string::npos);
  const Scene big = test::scene_from(lattice_toml("vertical", 0.1, 0.01, 50, 50));
  LinearReference r2(big, ReferenceKind::lattice);
  EXPECT_NE(r2.basis().route().find("eigen"), std::string::npos);
  EXPECT_EQ(r2.basis().modes(), 2500u);
}

}  // namespace
}  // namespace wavetank
