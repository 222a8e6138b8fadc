// Forces of the paper's spring-mass grid: rest state, gradient of the
// potential, Newton's third law, the Jacobian, the height-only reduction,
// the fast inverse square root, float against double, and the clear model's
// values bit for bit against the formulas of commit db42304.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "io/scene_io.hpp"
#include "models/grid.hpp"
#include "models/spring_mass.hpp"
#include "tests/kernels/frozen_formulas.hpp"
#include "tests/kernels/options.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::random_vector;
using test::scene_from;

const char* kBase = R"(
[grid]
nx = 7
ny = 6
)";

double max_abs(const AlignedVector<double>& v) {
  double m = 0;
  for (double e : v) m = std::max(m, std::abs(e));
  return m;
}

TEST(SpringMass, ZeroForceAtRestPaperModel) {
  for (const char* b : {"fixed", "vertical", "periodic", "half_cell"}) {
    auto sc = scene_from(kBase, {std::string("boundary.kind=\"") + b + "\""});
    SpringMassModel<double> m(sc);
    AlignedVector<double> x(m.ndof(), 0.0), f(m.ndof());
    m.spring_forces(x.data(), f.data());
    EXPECT_EQ(max_abs(f), 0.0) << b;
  }
}

TEST(SpringMass, PretensionedLatticeAtRestIsInEquilibriumWithHeldEdges) {
  // s < 1: every spring is in tension c (1-s) |D|, but interior forces cancel
  // pairwise; only the held edge nodes feel a net (reaction) force.
  auto sc = scene_from(kBase, {"model.s=0.8"});
  SpringMassModel<double> m(sc);
  AlignedVector<double> x(m.ndof(), 0.0), a(m.ndof()), v(m.ndof(), 0.0);
  m.accel(0.0, x.data(), v.data(), a.data());
  EXPECT_LT(max_abs(a), 1e-14);
  // and the periodic pre-tensioned lattice has zero force everywhere
  auto sp = scene_from(kBase, {"model.s=0.8", "boundary.kind=\"periodic\""});
  SpringMassModel<double> mp(sp);
  AlignedVector<double> f(mp.ndof());
  mp.spring_forces(x.data(), f.data());
  EXPECT_LT(max_abs(f), 1e-14);
}

// f = -dV/dx by central differences; truncation O(eps^2 V''') with eps 1e-5
// and round-off O(1e-16 V / eps) both stay below 1e-7 for O(1) forces.
TEST(SpringMass, ForceIsMinusGradientOfPotential) {
  for (double s : {1.0, 0.7}) {
    auto sc = scene_from(kBase, {"model.s=" + std::to_string(s), "boundary.kind=\"periodic\""});
    SpringMassModel<double> m(sc);
    auto x = random_vector<double>(m.ndof(), 0.3, 7);
    AlignedVector<double> f(m.ndof());
    m.spring_forces(x.data(), f.data());
    const double eps = 1e-5;
    for (std::size_t d = 0; d < m.ndof(); d += 5) {
      auto xp = x, xm = x;
      xp[d] += eps;
      xm[d] -= eps;
      const double g = (m.potential_energy(xp.data()) - m.potential_energy(xm.data())) / (2 * eps);
      EXPECT_NEAR(f[d], -g, 1e-7) << "dof " << d << " s " << s;
    }
  }
}

TEST(SpringMass, NewtonsThirdLawNoNetForceOrTorque) {
  auto sc = scene_from(kBase);
  SpringMassModel<double> m(sc);
  auto x = random_vector<double>(m.ndof(), 0.4, 11);
  AlignedVector<double> f(m.ndof());
  m.spring_forces(x.data(), f.data());
  const std::size_t n = m.nodes();
  std::vector<double> p(3 * n);
  m.positions(x.data(), p.data());
  double F[3] = {0, 0, 0}, M[3] = {0, 0, 0};
  for (std::size_t k = 0; k < n; ++k) {
    const double fk[3] = {f[k], f[n + k], f[2 * n + k]};
    const double* r = &p[3 * k];
    for (int c = 0; c < 3; ++c) F[c] += fk[c];
    M[0] += r[1] * fk[2] - r[2] * fk[1];
    M[1] += r[2] * fk[0] - r[0] * fk[2];
    M[2] += r[0] * fk[1] - r[1] * fk[0];
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(F[c], 0.0, 1e-12);
    EXPECT_NEAR(M[c], 0.0, 1e-11);  // central forces: r x f cancels pairwise
  }
}

// Jacobian-vector product and sparse Jacobian against central differences of
// the forces. Truncation error eps^2/6 |f'''[w,w,w]|: a spring's third
// derivative is ~3c/l^2 ~ 21, eight springs a node, |w| <= 1 in each of 3
// components -> 1e-10/6 * 21 * 8 * 27 ~ 8e-8; round-off 1e-16 |f| / eps ~ 1e-10.
TEST(SpringMass, JacobianMatchesFiniteDifferences) {
  for (double s : {1.0, 0.8}) {
    auto sc = scene_from(kBase, {"model.s=" + std::to_string(s), "boundary.kind=\"periodic\""});
    SpringMassModel<double> m(sc);
    auto x = random_vector<double>(m.ndof(), 0.3, 3);
    auto w = random_vector<double>(m.ndof(), 1.0, 4);
    AlignedVector<double> jv(m.ndof()), fp(m.ndof()), fm(m.ndof());
    m.spring_jac_vec(x.data(), w.data(), jv.data());
    const double eps = 1e-5;
    auto xp = x, xm = x;
    for (std::size_t d = 0; d < m.ndof(); ++d) {
      xp[d] += eps * w[d];
      xm[d] -= eps * w[d];
    }
    m.spring_forces(xp.data(), fp.data());
    m.spring_forces(xm.data(), fm.data());
    for (std::size_t d = 0; d < m.ndof(); ++d) EXPECT_NEAR(jv[d], (fp[d] - fm[d]) / (2 * eps), 1e-7);
    // sparse accel Jacobian times w equals accel_jac_vec
    Eigen::SparseMatrix<double> J;
    m.accel_jacobian(x.data(), J);
    Eigen::Map<const Eigen::VectorXd> wv(w.data(), static_cast<Eigen::Index>(w.size()));
    Eigen::VectorXd Jw = J * wv;
    AlignedVector<double> ajv(m.ndof());
    m.accel_jac_vec(x.data(), w.data(), ajv.data());
    for (std::size_t d = 0; d < m.ndof(); ++d) EXPECT_NEAR(Jw[static_cast<Eigen::Index>(d)], ajv[d], 1e-12);
  }
}

TEST(SpringMass, HeightModelEqualsFullModelUnderAllVertical) {
  const std::string toml = std::string(kBase) + R"(
[boundary]
kind = "fixed"
[[constraint]]
kind = "vertical"
shape = "all"
)";
  for (double s : {1.0, 0.9}) {
    auto sc = scene_from(toml, {"model.s=" + std::to_string(s)});
    SpringMassModel<double> full(sc);
    HeightModel<double> hm(sc);
    auto z = random_vector<double>(hm.ndof(), 0.5, 5);
    auto vz = random_vector<double>(hm.ndof(), 0.5, 6);
    AlignedVector<double> x(full.ndof(), 0.0), v(full.ndof(), 0.0), a(full.ndof()), ah(hm.ndof());
    const std::size_t n = full.nodes();
    for (std::size_t k = 0; k < n; ++k) {
      x[2 * n + k] = z[k];
      v[2 * n + k] = vz[k];
    }
    full.project(0, x.data(), v.data());
    hm.project(0, z.data(), vz.data());
    full.accel(0.0, x.data(), v.data(), a.data());
    hm.accel(0.0, z.data(), vz.data(), ah.data());
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_EQ(a[2 * n + k], ah[k]) << k;  // bitwise: the same arithmetic
      EXPECT_EQ(a[k], 0.0);
      EXPECT_EQ(a[n + k], 0.0);
    }
    EXPECT_DOUBLE_EQ(full.potential_energy(x.data()), hm.potential_energy(z.data()));
  }
}

// Newton refinement of the bit-trick seed converges from below: after one
// step the relative error is at most 1.75e-3 (Lomont 2003), after two ~5e-6.
TEST(InvSqrt, FastInverseSquareRootErrsLowWithinKnownBounds) {
  double worst1 = 0, worst2 = 0;
  for (double x = 1e-3; x < 1e3; x *= 1.0137) {
    const double exact = 1.0 / std::sqrt(x);
    const double y1 = fast_inv_sqrt(x, 1), y2 = fast_inv_sqrt(x, 2);
    const float f1 = fast_inv_sqrt(static_cast<float>(x), 1);
    EXPECT_LE(y1, exact * (1 + 1e-15));
    EXPECT_LE(y2, exact * (1 + 1e-15));
    worst1 = std::max(worst1, (exact - y1) / exact);
    worst2 = std::max(worst2, (exact - y2) / exact);
    EXPECT_LT(std::abs(f1 - exact) / exact, 1.76e-3);
  }
  EXPECT_LT(worst1, 1.76e-3);
  EXPECT_GT(worst1, 1e-4);  // it is an approximation
  EXPECT_LT(worst2, 5e-6);
}

// docs/theory.md s.1 and s.5: the paper's springs have no linear vertical
// stiffness, so a small lift d of one node gives a force ~ d^3 (doubling d
// multiplies it by 8); the fast 1/l in the paper's (1 - L/l) form errs low,
// which is hidden pre-tension: a linear force (doubling d doubles it).
TEST(InvSqrt, FastInverseInPaperFormAddsLinearVerticalStiffness) {
  auto force_at = [](const std::vector<std::string>& ov, double d) {
    auto sc = scene_from(kBase, ov);
    SpringMassModel<double> m(sc);
    AlignedVector<double> x(m.ndof(), 0.0), f(m.ndof());
    const std::size_t n = m.nodes();
    const int k = node_index(m.params(), 3, 3);
    x[2 * n + k] = d;
    m.spring_forces(x.data(), f.data());
    return f[2 * n + k];
  };
  const double d = 1e-3;
  const double e1 = force_at({}, d), e2 = force_at({}, 2 * d);
  EXPECT_NEAR(e2 / e1, 8.0, 1e-3);
  const std::vector<std::string> fast{"model.inv_sqrt=\"fast\"", "model.stretch=\"paper\""};
  const double p1 = force_at(fast, d), p2 = force_at(fast, 2 * d);
  EXPECT_NEAR(p2 / p1, 2.0, 0.05);
  EXPECT_LT(p1, 0.0);  // restoring
  // the stable form with the fast 1/l keeps the rest state force-free
  const double s1 = force_at({"model.inv_sqrt=\"fast\""}, d);
  EXPECT_NEAR(s1 / e1, 1.0, 4e-3);  // two factors of (1 + O(1.75e-3))
}

// Float against double: one evaluation of the forces on an O(0.3) state.
// Each force is a sum of 8 spring terms, each with a handful of roundings at
// float epsilon 6e-8 relative to |c r| ~ 10, so 1e-5 absolute is a safe bound.
TEST(SpringMass, FloatMatchesDoubleWithinRounding) {
  auto sc = scene_from(kBase, {"model.s=0.9"});
  SpringMassModel<double> md(sc);
  SpringMassModel<float> mf(sc);
  auto xd = random_vector<double>(md.ndof(), 0.3, 9);
  AlignedVector<float> xf(xd.begin(), xd.end());
  AlignedVector<double> fd(md.ndof());
  AlignedVector<float> ff(md.ndof());
  md.spring_forces(xd.data(), fd.data());
  mf.spring_forces(xf.data(), ff.data());
  for (std::size_t d = 0; d < md.ndof(); ++d) EXPECT_NEAR(ff[d], fd[d], 1e-5);
}

TEST(SpringMass, NormalsOfFlatAndTiltedSurfaces) {
  auto sc = scene_from(kBase);
  SpringMassModel<double> m(sc);
  const std::size_t n = m.nodes();
  AlignedVector<double> x(m.ndof(), 0.0);
  std::vector<double> nrm(3 * n);
  m.normals(x.data(), nrm.data());
  for (std::size_t k = 0; k < n; ++k) EXPECT_DOUBLE_EQ(nrm[3 * k + 2], 1.0);
  // z = 0.5 x: normal (-0.5, 0, 1)/|.| everywhere (one-sided at edges is exact for a plane)
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 7; ++i) x[2 * n + node_index(m.params(), i, j)] = 0.5 * i;
  m.normals(x.data(), nrm.data());
  const double L = std::sqrt(1.25);
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(nrm[3 * k + 0], -0.5 / L, 1e-14);
    EXPECT_NEAR(nrm[3 * k + 1], 0.0, 1e-14);
    EXPECT_NEAR(nrm[3 * k + 2], 1.0 / L, 1e-14);
  }
}

TEST(Grid, SpringCountsMatchThePaper) {
  // 50 x 50 with diagonals: 2*49*50 sides + 2*49*49 diagonals
  ModelParams p = default_scene().params;  // the paper's 50 x 50
  long count = 0;
  for_each_spring(p, [&](const Spring&) { ++count; });
  EXPECT_EQ(count, 2L * 49 * 50 + 2L * 49 * 49);
  p.diagonals = false;
  count = 0;
  for_each_spring(p, [&](const Spring&) { ++count; });
  EXPECT_EQ(count, 2L * 49 * 50);
  p.edges = {EdgeKind::periodic, EdgeKind::periodic, EdgeKind::periodic, EdgeKind::periodic};
  p.diagonals = true;
  count = 0;
  for_each_spring(p, [&](const Spring&) { ++count; });
  EXPECT_EQ(count, 4L * 50 * 50);
}

// ---- the clear model, bit for bit, against the formulas of db42304 ---------
// The clear forces, Jacobian-vector product, sparse Jacobian and potential
// (models/spring_mass.cpp, now built on models/kernels/spring_formula.hpp)
// must give exactly the bits they gave before the formulas were shared with
// the kernels: the oracle is the frozen copy of the old per-spring functions
// (tests/kernels/frozen_formulas.hpp), assembled in the model's order. Every
// edge kind, s = 1 and 0.8, diagonals on and off, exact 1/l and the fast 1/l
// with 0 to 3 Newton steps, both stretch forms, float and double, full and
// height model, small and large random displacements.

template <class T>
bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

template <class T, class M>
void expect_clear_model_unchanged(const std::string& toml, const std::vector<std::string>& o, unsigned seed) {
  const Scene sc = scene_from(toml, o);
  const M m(sc);
  const test::db42304::ClearModel<T> old{m.params(), static_cast<std::size_t>(m.nodes()), m.components()};
  const std::size_t nd = m.ndof();
  const std::string what = test::describe(o);
  for (const double scale : {0.02, 0.45}) {  // nearly linear springs, and strongly stretched / compressed ones
    const auto x = random_vector<T>(nd, scale, seed), w = random_vector<T>(nd, 1.0, seed + 1);
    AlignedVector<T> a(nd), b(nd);
    int bad = 0;
    m.reference_spring_forces(x.data(), a.data());
    old.forces(x.data(), b.data());
    for (std::size_t q = 0; q < nd; ++q)
      if (!same_bits(a[q], b[q]) && bad++ < 3) ADD_FAILURE() << what << "force " << q << ": " << a[q] << " vs " << b[q];
    m.spring_jac_vec(x.data(), w.data(), a.data());
    old.jac_vec(x.data(), w.data(), b.data());
    for (std::size_t q = 0; q < nd; ++q)
      if (!same_bits(a[q], b[q]) && bad++ < 3) ADD_FAILURE() << what << "jac_vec " << q;
    std::vector<Eigen::Triplet<double>> tn, to;
    m.spring_jacobian(x.data(), tn);
    old.jacobian(x.data(), to);
    ASSERT_EQ(tn.size(), to.size()) << what;
    for (std::size_t q = 0; q < tn.size(); ++q)
      if ((tn[q].row() != to[q].row() || tn[q].col() != to[q].col() || !same_bits(tn[q].value(), to[q].value())) &&
          bad++ < 3)
        ADD_FAILURE() << what << "jacobian triplet " << q;
    const double en = m.potential_energy(x.data()), eo = old.energy(x.data());
    if (!same_bits(en, eo)) ADD_FAILURE() << what << "energy " << en << " vs " << eo, ++bad;
    EXPECT_EQ(bad, 0) << what << "scale " << scale;
  }
}

TEST(SpringFormula, ClearModelGivesTheBitsOfDb42304) {
  const std::string grid = "[grid]\nnx = 11\nny = 8\n";
  const std::string vertical = grid + "\n[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n";
  unsigned seed = 100;
  for (const auto& o : test::every_combination({test::edge_kinds(), test::inv_sqrt_kinds({0, 1, 2, 3}),
                                                {{"model.s=1.0"}, {"model.s=0.8"}},
                                                {{"grid.diagonals=true"}, {"grid.diagonals=false"}},
                                                test::stretch_forms()})) {
    expect_clear_model_unchanged<double, SpringMassModel<double>>(grid, o, seed++);
    expect_clear_model_unchanged<float, SpringMassModel<float>>(grid, o, seed++);
    expect_clear_model_unchanged<double, HeightModel<double>>(vertical, o, seed++);
    expect_clear_model_unchanged<float, HeightModel<float>>(vertical, o, seed++);
  }
}

}  // namespace
}  // namespace wavetank
