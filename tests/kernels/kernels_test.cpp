// The fast kernels against the clear reference (models/spring_mass.cpp).
// The fast kernels perform the reference's floating-point operations per
// spring and sum each node's springs in the reference's order, so forces and
// whole trajectories must be EQUAL as values (==; only the sign of an exact
// zero may differ) -- no tolerance is needed or allowed. Covered: every edge
// kind and mixes, s = 1 and s < 1, diagonals on/off, both stretch forms,
// exact and fast 1/l (1 and 2 Newton steps), float and double, full and
// height model, 1 and 2 threads, odd grid sizes (SIMD remainders).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/scene_io.hpp"
#include "integrators/registry.hpp"
#include "models/grid.hpp"
#include "models/kernels/fast_forces.hpp"
#include "integrators/fused/fused_euler.hpp"
#include "models/spring_mass.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::random_vector;
using test::scene_from;

const char* kGrid = "[grid]\nnx = 13\nny = 9\n";
const char* kGridOdd = "[grid]\nnx = 37\nny = 11\n";
const char* kAllVertical = "\n[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n";

struct Case {
  std::string boundary;  // overrides for the boundary
  std::vector<std::string> extra;
};

std::vector<std::vector<std::string>> option_sets() {
  std::vector<std::vector<std::string>> out;
  const std::vector<std::string> bounds[] = {
      {"boundary.kind=\"fixed\""},
      {"boundary.kind=\"vertical\""},
      {"boundary.kind=\"periodic\""},
      {"boundary.kind=\"half_cell\""},
      {"boundary.west=\"periodic\"", "boundary.east=\"periodic\"", "boundary.south=\"fixed\"",
       "boundary.north=\"half_cell\""},
      {"boundary.west=\"half_cell\"", "boundary.east=\"vertical\"", "boundary.south=\"periodic\"",
       "boundary.north=\"periodic\""}};
  const std::vector<std::string> invs[] = {{"model.inv_sqrt=\"exact\""},
                                           {"model.inv_sqrt=\"fast\"", "model.newton_iterations=1"},
                                           {"model.inv_sqrt=\"fast\"", "model.newton_iterations=2"}};
  for (const auto& b : bounds)
    for (const char* s : {"model.s=1.0", "model.s=0.8"})
      for (const char* d : {"grid.diagonals=true", "grid.diagonals=false"})
        for (const auto& inv : invs)
          for (const char* st : {"model.stretch=\"stable\"", "model.stretch=\"paper\""}) {
            std::vector<std::string> o = b;
            o.insert(o.end(), inv.begin(), inv.end());
            o.push_back(s);
            o.push_back(d);
            o.push_back(st);
            out.push_back(o);
          }
  return out;
}

std::string describe(const std::vector<std::string>& o) {
  std::string s;
  for (const auto& e : o) s += e + " ";
  return s;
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
