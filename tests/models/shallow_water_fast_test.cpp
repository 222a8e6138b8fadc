// The shallow-water model's fast right-hand side (models/shallow_water_fast.cpp)
// against the clear line sweeps (reference_rhs): the fast pass performs each
// face's and each cell's clear operations in the clear order, only arranged
// in rows and evaluated on every SIMD lane with selects, and the build has
// -ffp-contract=off, so the bound is 0: equal values (== : a zero may differ
// in sign), on every edge kind, wave makers on each axis, wet/dry bottoms,
// every limiter and flux, float and double, one to three threads.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/models/shallow_water_util.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

using test::swe_model;
using test::swe_toml;

struct Case {
  std::string what;
  int nx, ny;
  std::string extra, boundary;
};

const std::string kBar = "[bathymetry]\nkind = \"bar\"\ndepth = 0.5\nshallow = -0.05\ncenter = 1.2\nwidth = 0.6\n";
const std::string kBeach = "[bathymetry]\nkind = \"slope\"\ndepth = 0.5\nshallow = -0.05\nx_start = 0.5\nx_end = 2.5\n";
std::string maker(const std::string& edge, double angle) {
  return "[[wavemaker]]\nedge = \"" + edge + "\"\namplitude = 0.03\nperiod = 0.7\nramp = 0.0\nangle = " +
         std::to_string(angle) + "\n";
}

std::vector<Case> cases() {
  const std::string py = "kind = \"vertical\"\nsouth = \"periodic\"\nnorth = \"periodic\"";
  return {
      {"walls, dry bar crest", 37, 23, kBar, "kind = \"vertical\""},
      {"walls, wave makers west and south", 37, 23, kBar + maker("west", 20) + maker("south", -30),
       "kind = \"vertical\""},
      {"half-cell walls, beach up to dry land", 29, 31, kBeach, "kind = \"half_cell\""},
      {"half-cell walls, wave makers east and north", 29, 31, kBeach + maker("east", 10) + maker("north", 0),
       "kind = \"half_cell\""},
      {"periodic in y, walls in x", 40, 17, kBar, py},
      {"periodic both ways", 33, 20, kBar, "kind = \"periodic\""},
      {"periodic in x, wave maker south, wall north", 26, 19, kBar + maker("south", 15),
       "kind = \"vertical\"\nwest = \"periodic\"\neast = \"periodic\""},
      {"absorbing edges (sponge) over the bar", 44, 44, kBar,
       "kind = \"absorbing\"\nsponge_width = 0.4\nsponge_rate = 5.0"},
      {"narrow: 3 x 9, walls", 3, 9, kBar, "kind = \"vertical\""},
      {"narrow: 9 x 3, periodic", 9, 3, kBar, "kind = \"periodic\""},
  };
}

// A state near the still level with waves, currents and cells on the bar's
// crest both wet and dry (project lifts the dry ones to the bottom).
template <class T>
AlignedVector<T> wet_dry_state(const ShallowWaterModel<T>& m, unsigned seed) {
  const std::size_t n = m.nodes();
  auto y = test::random_vector<T>(3 * n, 0.06, seed);
  for (std::size_t k = n; k < 3 * n; ++k) y[k] = static_cast<T>(y[k] * 2);
  m.project(0, y.data());
  return y;
}

template <class T>
void expect_fast_equals_clear() {
  int dry_seen = 0;
  for (const auto& c : cases())
    for (const std::string lim : {"minmod", "mc", "first_order"})
      for (const std::string flux : {"hll", "rusanov"}) {
        const Scene sc = test::scene_from(swe_toml(c.nx, c.ny, 0.1, c.extra, c.boundary),
                                          {"model.limiter=\"" + lim + "\"", "model.flux=\"" + flux + "\""});
        auto m = swe_model<T>(sc);
        const std::size_t n = m->nodes();
        const auto y = wet_dry_state(*m, 11u + static_cast<unsigned>(c.nx));
        for (std::size_t k = 0; k < n; ++k) dry_seen += m->depth(y.data(), k) == 0;
        std::vector<T> want(3 * n), got(3 * n, T(7));
        const double t = 0.37;  // the wave makers' ghost cells are moving
        m->reference_rhs(t, y.data(), want.data());
        for (int threads : {1, 2, 3}) {
          m->fast_rhs(t, y.data(), got.data(), threads);
          std::size_t differ = 0, first = 3 * n;
          for (std::size_t k = 0; k < 3 * n; ++k) {
            ASSERT_TRUE(std::isfinite(double(want[k]))) << c.what;
            if (got[k] != want[k]) {
              ++differ;
              first = std::min(first, k);
            }
          }
          EXPECT_EQ(differ, 0u) << c.what << ", " << lim << ", " << flux << ", " << threads << " threads; first at "
                                << first << ": " << (first < 3 * n ? double(got[first]) : 0.0) << " vs "
                                << (first < 3 * n ? double(want[first]) : 0.0);
        }
        m->rhs(t, y.data(), got.data());  // rhs is the fast pass
        std::size_t differ = 0;
        for (std::size_t k = 0; k < 3 * n; ++k) differ += got[k] != want[k];
        EXPECT_EQ(differ, 0u) << c.what << " via rhs";
      }
  EXPECT_GT(dry_seen, 0) << "the states must have dry cells";
}

TEST(ShallowWaterFast, EqualsTheClearPassOnEveryEdgeLimiterAndFluxDouble) { expect_fast_equals_clear<double>(); }
TEST(ShallowWaterFast, EqualsTheClearPassOnEveryEdgeLimiterAndFluxFloat) { expect_fast_equals_clear<float>(); }

TEST(ShallowWaterFast, EqualsTheClearPassAtRestOverADryIslandAndAfterSteps) {
  // The lake at rest: the fast rates are the clear ones (round-off of the
  // hydrostatic balance, no more), and after a run the states agree too.
  const Scene sc = test::mound_island_scene({"time.t_end=0.2", "time.dt=0.005"});
  auto m = swe_model<double>(sc);
  const std::size_t n = m->nodes();
  AlignedVector<double> y(3 * n, 0.0);
  m->project(0, y.data());
  std::vector<double> a(3 * n), b(3 * n);
  m->reference_rhs(0, y.data(), a.data());
  m->fast_rhs(0, y.data(), b.data(), 2);
  double worst = 0;
  for (std::size_t k = 0; k < 3 * n; ++k) {
    EXPECT_EQ(a[k], b[k]) << k;
    worst = std::max(worst, std::abs(b[k]));
  }
  EXPECT_LT(worst, 1e-12) << "at rest the rates are round-off";
  // a pulse run with rhs (the fast pass), then the clear rates of the end state
  const auto end = test::swe_run<double>(sc, *m, {}, [&](double* s) {
    for (int i = 0; i < 30; ++i) s[5 * 30 + i] += 0.02;
    m->project(0, s);
  });
  m->reference_rhs(0.2, end.data(), a.data());
  m->fast_rhs(0.2, end.data(), b.data(), 1);
  for (std::size_t k = 0; k < 3 * n; ++k) EXPECT_EQ(a[k], b[k]) << k;
}

}  // namespace
}  // namespace wavetank
