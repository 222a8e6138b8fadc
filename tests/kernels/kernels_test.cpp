// The fast kernels against the clear reference (models/spring_mass.cpp).
// The fast kernels perform the reference's floating-point operations per
// spring and sum each node's springs in the reference's order, so forces and
// whole trajectories must be EQUAL as values (==; only the sign of an exact
// zero may differ) -- no tolerance is needed or allowed. Covered: every edge
// kind and mixes, s = 1 and s < 1, diagonals on/off, both stretch forms,
// exact and fast 1/l (1 and 2 Newton steps), float and double, full and
// height model, 1 and 2 threads, odd grid sizes (SIMD remainders).
// SpringFormula.*: one spring at a time, bit for bit, the vectorised loop
// against the formulas of commit db42304 (tests/kernels/frozen_formulas.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "io/scene_io.hpp"
#include "integrators/registry.hpp"
#include "models/grid.hpp"
#include "models/kernels/fast_forces.hpp"
#include "models/kernels/spring_formula.hpp"
#include "integrators/fused/fused_euler.hpp"
#include "models/spring_mass.hpp"
#include "tests/kernels/frozen_formulas.hpp"
#include "tests/kernels/options.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::describe;
using test::random_vector;
using test::scene_from;

const char* kGrid = "[grid]\nnx = 13\nny = 9\n";
const char* kGridOdd = "[grid]\nnx = 37\nny = 11\n";
const char* kAllVertical = "\n[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n";

// every edge kind and mix, s = 1 and 0.8, diagonals on and off, exact and
// fast 1/l (1 and 2 Newton steps), both stretch forms; the last two entries
// of each are the diagonals and the stretch form
std::vector<test::Options> option_sets() {
  return test::every_combination({test::edge_kinds(), test::inv_sqrt_kinds({1, 2}),
                                  {{"model.s=1.0"}, {"model.s=0.8"}},
                                  {{"grid.diagonals=true"}, {"grid.diagonals=false"}}, test::stretch_forms()});
}

template <class T, class M>
void expect_forces_equal(const std::string& toml, const std::vector<std::string>& o, unsigned seed) {
  const Scene sc = scene_from(toml, o);
  M m(sc);
  ASSERT_TRUE(kernels::fast_supported(m.params()));
  // displacements up to 0.3 h: strongly nonlinear springs, no degenerate bond
  const auto x = random_vector<T>(m.ndof(), 0.3, seed);
  AlignedVector<T> fr(m.ndof()), ff(m.ndof(), T(7)), f2(m.ndof(), T(7));
  m.reference_spring_forces(x.data(), fr.data());
  m.spring_forces(x.data(), ff.data());
  if (m.components() == 3) kernels::fast_spring_forces(m.params(), x.data(), f2.data(), 2);
  else kernels::fast_height_forces(m.params(), x.data(), f2.data(), 2);
  int bad = 0;
  for (std::size_t d = 0; d < m.ndof(); ++d) {
    if (ff[d] != fr[d] && bad++ < 3) ADD_FAILURE() << describe(o) << " dof " << d << ": " << ff[d] << " vs " << fr[d];
    if (f2[d] != fr[d] && bad++ < 3) ADD_FAILURE() << describe(o) << " 2 threads dof " << d;
  }
  if constexpr (std::is_same_v<M, SpringMassModel<T>>) {
    if (!m.params().periodic_x() && !m.params().periodic_y()) {
      AlignedVector<T> fn(m.ndof(), T(7));
      ASSERT_TRUE(kernels::node_centric_spring_forces(m.params(), x.data(), fn.data()));
      for (std::size_t d = 0; d < m.ndof(); ++d)
        if (fn[d] != fr[d] && bad++ < 3) ADD_FAILURE() << describe(o) << " node-centric dof " << d;
    }
  }
  EXPECT_EQ(bad, 0) << describe(o);
}

TEST(FastForces, FullModelEqualsReferenceDouble) {
  for (const auto& o : option_sets()) expect_forces_equal<double, SpringMassModel<double>>(kGrid, o, 3);
}
TEST(FastForces, FullModelEqualsReferenceFloat) {
  for (const auto& o : option_sets()) expect_forces_equal<float, SpringMassModel<float>>(kGridOdd, o, 4);
}
// One thread on fixed/vertical edges takes the flat-block pass: several
// blocks (50 x 50: 10 rows a block) and a short last block (40 x 33: 12, 12, 9)
// must sum every node exactly as the reference does.
TEST(FastForces, FlatBlocksEqualReferenceAcrossBlockSeams) {
  for (const char* grid : {"[grid]\nnx = 50\nny = 50\n", "[grid]\nnx = 40\nny = 33\n"})
    for (const char* b : {"boundary.kind=\"fixed\"", "boundary.kind=\"vertical\""})
      for (const char* d : {"grid.diagonals=true", "grid.diagonals=false"}) {
        expect_forces_equal<float, SpringMassModel<float>>(grid, {b, d}, 8);
        expect_forces_equal<double, SpringMassModel<double>>(grid, {b, d, "model.s=0.8"}, 9);
        expect_forces_equal<float, HeightModel<float>>(std::string(grid) + kAllVertical, {b, d}, 10);
      }
}
TEST(FastForces, HeightModelEqualsReference) {
  for (const auto& o : option_sets()) {
    expect_forces_equal<double, HeightModel<double>>(std::string(kGridOdd) + kAllVertical, o, 5);
    expect_forces_equal<float, HeightModel<float>>(std::string(kGrid) + kAllVertical, o, 6);
  }
}

TEST(FastForces, SmallGridsAndUncoveredOptionsUseTheReference) {
  ModelParams tiny = default_scene().params;
  tiny.nx = 2;  // below the sweep's 3 x 3 (scenes reject it anyway)
  EXPECT_FALSE(kernels::fast_supported(tiny));
  const Scene n3 = scene_from(kGrid, {"model.inv_sqrt=\"fast\"", "model.newton_iterations=3"});
  EXPECT_FALSE(kernels::fast_supported(n3.params));
  SpringMassModel<double> m(n3);  // still correct: spring_forces falls back
  const auto x = random_vector<double>(m.ndof(), 0.3, 8);
  AlignedVector<double> a(m.ndof()), b(m.ndof());
  m.spring_forces(x.data(), a.data());
  m.reference_spring_forces(x.data(), b.data());
  for (std::size_t d = 0; d < m.ndof(); ++d) EXPECT_EQ(a[d], b[d]);
}

// ---- one spring at a time, bit for bit ---------------------------------------
// The clear model and the kernels share spring_formula.hpp, so comparing them
// with each other cannot notice a change there: these tests compare with the
// frozen formulas of db42304 instead. The kernels' loop (Sweep::run as the
// force passes compile it, vectorised) over many random springs of each
// family -- side and diagonal, the half-cell factor -- for both stretch forms,
// exact and fast 1/l (1 and 2 Newton steps), float and double, full model and
// the height model's form (coef1, d = (0, 0, dz) with its exact zeros
// dropped), must give each lane's bits as the frozen scalar formula does.

template <class T>
bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// displacement differences of mixed size: strongly nonlinear (up to 0.9 h),
// typical (0.3 h), small (1e-3 h) and nearly linear (1e-9 h) springs
template <class T>
std::vector<T> mixed_offsets(int n, double h, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double scale[] = {0.9, 0.3, 1e-3, 1e-9};
  std::vector<T> d(n);
  for (int i = 0; i < n; ++i) d[i] = static_cast<T>(scale[i % 4] * h * u(rng));
  return d;
}

template <class T>
void expect_springs_equal_frozen(const std::vector<std::string>& o, unsigned seed) {
  const Scene sc = scene_from(kGrid, o);
  const ModelParams& p = sc.params;
  ASSERT_TRUE(kernels::fast_supported(p));
  const int n = 1031;  // odd: vector body and remainder
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-2.0, 2.0);
  std::vector<T> a[3], b[3], g[3];
  for (int c = 0; c < 3; ++c) {
    const std::vector<T> d = mixed_offsets<T>(n, p.h, rng);
    a[c].resize(n), b[c].resize(n), g[c].resize(n);
    for (int i = 0; i < n; ++i) a[c][i] = static_cast<T>(pos(rng)), b[c][i] = a[c][i] + d[i];
  }
  const double h = p.h;
  using F = kernels::Family;
  const struct {
    F fam;
    Spring sp;
  } families[] = {{F::E, {0, 1, h, 0.0, 1.0}}, {F::Eh, {0, 1, h, 0.0, 0.5}}, {F::N, {0, 1, 0.0, h, 1.0}},
                  {F::Nh, {0, 1, 0.0, h, 0.5}}, {F::NE, {0, 1, h, h, 1.0}},  {F::NW, {0, 1, -h, h, 1.0}}};
  int bad = 0;
  for (const auto& f : families)
    for (const int nc : {3, 1}) {
      const T* pa[3] = {a[0].data(), a[1].data(), a[2].data()};
      const T* pb[3] = {b[0].data(), b[1].data(), b[2].data()};
      T* pg[3] = {g[0].data(), g[1].data(), g[2].data()};
      if (nc == 1) pa[0] = a[2].data(), pb[0] = b[2].data();  // the height model: z only
      kernels::family_springs(p, f.fam, nc, n, pa, pb, pg);
      for (int i = 0; i < n; ++i) {
        const T dz = b[2][i] - a[2][i];
        const auto bo = nc == 3 ? test::db42304::bond_force<T>(p, f.sp, b[0][i] - a[0][i], b[1][i] - a[1][i], dz)
                                : test::db42304::bond_force<T>(p, f.sp, T(0), T(0), dz);
        const T want[3] = {bo.coef * bo.rx, bo.coef * bo.ry, bo.coef * bo.rz};
        for (int c = 0; c < nc; ++c)
          if (!same_bits(pg[c][i], want[3 - nc + c]) && bad++ < 5)
            ADD_FAILURE() << describe(o) << "family " << int(f.fam) << " nc " << nc << " spring " << i << " comp "
                          << c << ": " << pg[c][i] << " vs " << want[3 - nc + c];
      }
    }
  EXPECT_EQ(bad, 0) << describe(o);
}

TEST(SpringFormula, VectorisedSpringsGiveTheBitsOfDb42304) {
  unsigned seed = 1;
  for (const auto& o : test::every_combination({test::inv_sqrt_kinds({1, 2}), test::stretch_forms(),
                                                {{"model.s=1.0"}, {"model.s=0.8"}, {"model.s=1.3"}},
                                                {{"grid.h=1.0", "model.c=7.0"}, {"grid.h=0.37", "model.c=2.9"}}})) {
    expect_springs_equal_frozen<float>(o, seed++);
    expect_springs_equal_frozen<double>(o, seed++);
  }
}

// The fast 1/l of models/inv_sqrt.hpp, with the step count known at run time
// (the clear model) or at compile time (the kernels), is the frozen one, over
// arguments from 1e-30 to 1e30.
TEST(SpringFormula, FastInvSqrtGivesTheBitsOfDb42304) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> e(-30.0, 30.0);
  int bad = 0;
  for (int q = 0; q < 200000; ++q) {
    const double x = std::pow(10.0, e(rng));
    const float xf = static_cast<float>(x);
    for (int k = 0; k <= 4; ++k) {
      bad += !same_bits(fast_inv_sqrt(x, k), test::db42304::fast_inv_sqrt(x, k));
      bad += !same_bits(fast_inv_sqrt(xf, k), test::db42304::fast_inv_sqrt(xf, k));
    }
    bad += !same_bits(fast_inv_sqrt<1>(x), test::db42304::fast_inv_sqrt(x, 1));
    bad += !same_bits(fast_inv_sqrt<2>(x), test::db42304::fast_inv_sqrt(x, 2));
    bad += !same_bits(fast_inv_sqrt<1>(xf), test::db42304::fast_inv_sqrt(xf, 1));
    bad += !same_bits(fast_inv_sqrt<2>(xf), test::db42304::fast_inv_sqrt(xf, 2));
  }
  EXPECT_EQ(bad, 0);
}

// Bonds::of, which the clear model uses to find a spring's family constants
// (derived once a pass instead of once a spring), gives for every spring of
// for_each_spring the constants make_bond derives from the spring itself.
template <class T>
int family_mismatches(const ModelParams& p) {
  const kernels::Bonds<T> bonds(p);
  int bad = 0;
  for_each_spring(p, [&](const Spring& sp) {
    const kernels::BondK<T>& K = bonds.of(sp);
    const kernels::BondK<T> W = kernels::make_bond<T>(p, sp.dx, sp.dy, sp.factor);
    bad += !(same_bits(K.Dx, W.Dx) && same_bits(K.Dy, W.Dy) && same_bits(K.Dn, W.Dn) && same_bits(K.D2, W.D2) &&
             same_bits(K.c, W.c) && same_bits(K.L, W.L) && same_bits(K.slack, W.slack));
  });
  return bad;
}

TEST(SpringFormula, EverySpringHasItsFamily) {
  for (const auto& o : option_sets()) {
    if (o.back() == "model.stretch=\"paper\"") continue;  // the families do not depend on the form
    const Scene sc = scene_from(kGrid, o);
    EXPECT_EQ(family_mismatches<float>(sc.params), 0) << describe(o);
    EXPECT_EQ(family_mismatches<double>(sc.params), 0) << describe(o);
  }
}

// ---- trajectories: fused stepper against the clear path --------------------

Scene paper_scene(const std::vector<std::string>& o) {
  const char* src = std::getenv("WAVETANK_SOURCE");
  const std::string path = std::string(src ? src : ".") + "/experiments/scenes/paper_fig4.toml";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path + " (set WAVETANK_SOURCE)");
  std::stringstream ss;
  ss << in.rdbuf();
  return scene_from(ss.str(), o);
}

// The clear path, as SymplecticEuler + FixedStepIntegrator do it, but with
// the reference forces: a = (f - gamma v)/m (held 0), v += a dt, x += v dt,
// project().
template <class T, class M>
void reference_steps(const M& m, T* x, T* v, double dt, int nsteps) {
  const std::size_t nd = m.ndof();
  AlignedVector<T> a(nd), vv(nd);
  const T h = static_cast<T>(dt);
  for (int s = 0; s < nsteps; ++s) {
    // accel() with the clear forces: spring_forces is the fast kernel, so
    // rebuild accel's epilogue around reference_spring_forces
    m.reference_spring_forces(x, a.data());
    const T gamma = static_cast<T>(m.params().gamma);
    for (std::size_t d = 0; d < nd; ++d) {
      const int k = static_cast<int>(d % m.nodes());
      a[d] = has_half_cell(m.params()) ? (a[d] - static_cast<T>(m.params().gamma * m.mass_factor(k)) * v[d]) /
                                             static_cast<T>(m.node_mass(k))
                                       : (a[d] - gamma * v[d]) * static_cast<T>(1.0 / m.params().m);
      if (!m.is_free(d)) a[d] = T(0);
    }
    for (std::size_t d = 0; d < nd; ++d) {
      v[d] += a[d] * h;
      x[d] += v[d] * h;
    }
    m.project(0.0, x, v);
  }
}

template <class T, class M>
void expect_trajectory_equal(const Scene& sc, int nsteps, int threads, bool row_sweep = false) {
  M m(sc);
  ASSERT_TRUE(kernels::FusedSymplecticEuler<T>::supports(m));
  const std::size_t nd = m.ndof();
  AlignedVector<T> y(2 * nd, T(0));
  for (std::size_t q = 0; q < m.forcing().impulses.size(); ++q) m.apply_impulse(q, y.data(), y.data() + nd);
  if (m.forcing().impulses.empty()) y = random_vector<T>(2 * nd, 0.1, 9);  // scenes without a kick: generic start
  m.project(0.0, y.data(), y.data() + nd);
  AlignedVector<T> yf = y;
  reference_steps<T>(m, y.data(), y.data() + nd, sc.time.dt, nsteps);
  kernels::FusedSymplecticEuler<T> fused;
  fused.init(m, threads);
  fused.set_row_sweep(row_sweep);
  fused.step(yf.data(), yf.data() + nd, sc.time.dt, nsteps);
  int bad = 0;
  double moved = 0;
  for (std::size_t d = 0; d < 2 * nd; ++d) {
    moved = std::max(moved, std::abs(double(y[d])));
    if (yf[d] != y[d] && bad++ < 3) ADD_FAILURE() << "state " << d << ": " << yf[d] << " vs " << y[d];
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(moved, 1e-3);  // the test compares a moving surface, not zeros
}

TEST(FusedEuler, PaperSceneTrajectoryEqualsReference) {
  // 300 steps of dt 0.4 = 120 time units: waves reflect off the shore
  for (const char* inv : {"exact", "fast"}) {
    const Scene sc = paper_scene({std::string("model.inv_sqrt=\"") + inv + "\""});
    expect_trajectory_equal<float, SpringMassModel<float>>(sc, 300, 1);
    expect_trajectory_equal<double, SpringMassModel<double>>(sc, 300, 1);
    expect_trajectory_equal<float, SpringMassModel<float>>(sc, 300, 2);
  }
}

TEST(FusedEuler, RowSweepAndWideRowsEqualReference) {
  // the per-row sweep (benchmark variant; also the path for rows wider than
  // half a flat block) on the grids where the flat-block pass would run
  const Scene sc = paper_scene({});
  expect_trajectory_equal<float, SpringMassModel<float>>(sc, 50, 1, true);
  expect_trajectory_equal<float, SpringMassModel<float>>(sc, 50, 2, true);
  expect_trajectory_equal<float, SpringMassModel<float>>(scene_from("[grid]\nnx = 300\nny = 5\n", {}), 20, 2);
}

TEST(FusedEuler, OtherBoundariesAndHeightModelEqualReference) {
  for (const auto& o : option_sets()) {
    if (o.back() == "model.stretch=\"paper\"" || o[o.size() - 2] == "grid.diagonals=false") continue;  // keep it fast
    std::vector<std::string> oo = o;
    oo.push_back("time.dt=0.3");
    expect_trajectory_equal<double, SpringMassModel<double>>(scene_from(kGridOdd, oo), 40, 2);
    expect_trajectory_equal<float, HeightModel<float>>(scene_from(std::string(kGrid) + kAllVertical, oo), 40, 1);
  }
}

TEST(FusedEuler, EqualsRegistrySymplecticEuler) {
  // dt = 0.5 sums exactly, so the driver's step is exactly dt every time
  const Scene sc = paper_scene({"time.dt=0.5"});
  SpringMassModel<float> m(sc);
  const std::size_t nd = m.ndof();
  AlignedVector<float> y(2 * nd, 0.0f);
  m.apply_impulse(0, y.data(), y.data() + nd);
  AlignedVector<float> yf = y;
  auto integ = make_integrator<float>("symplectic_euler");
  IntegratorConfig cfg;
  cfg.dt = 0.5;
  integ->init(m, y.data(), 0.0, cfg);
  ASSERT_TRUE(integ->steps(0.0, 0.5, 200).ok());
  kernels::FusedSymplecticEuler<float> fused;
  fused.init(m, 1);
  fused.step(yf.data(), yf.data() + nd, 0.5, 200);
  for (std::size_t d = 0; d < 2 * nd; ++d) ASSERT_EQ(yf[d], y[d]) << d;
}

TEST(FusedEuler, RefusesObjectsAndForces) {
  const Scene sc = scene_from(std::string(kGrid) +
                              "[[disturbance]]\nkind = \"force\"\nt = 0.0\nduration = 1.0\ncenter = [6.0, 4.0]\n"
                              "radius = 2.0\namplitude = 1.0\n");
  SpringMassModel<double> m(sc);
  std::string why;
  EXPECT_FALSE(kernels::FusedSymplecticEuler<double>::supports(m, &why));
  EXPECT_NE(why.find("force"), std::string::npos);
  kernels::FusedSymplecticEuler<double> f;
  EXPECT_THROW(f.init(m), std::invalid_argument);
}

}  // namespace
}  // namespace wavetank
