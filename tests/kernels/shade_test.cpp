// The float normals-and-colours pass (surface/kernels/fast_shade.hpp) against the
// double reference (Model::normals, diffuse_colours). Bound, per node: the
// tangents du, dv are formed in float from float displacements (a few
// roundings u = 2^-24 of |du|, |dv|), the cross product adds two roundings,
// and 1/|n| comes from rsqrt + Newton (about 2^-22) or 1/sqrt; so the unit
// normal is within
//   e_n = (16 u |du| |dv| / |du x dv|) + 2^-21
// of the reference's in each component (the first term grows as the two
// tangents turn parallel: the normal of a fold is ill-conditioned), and a
// colour, a Lipschitz function (slope base (diffuse) |l| <= 1) of the normal
// plus one float rounding of each of its 3 operations, within e_n + 4 u.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "surface/kernels/fast_shade.hpp"
#include "models/spring_mass.hpp"
#include "surface/shading.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

constexpr double kU = 1.0 / 16777216.0;

// largest |fast - reference| over normals and colours, each divided by its bound
double worst_ratio(const std::string& toml, const std::vector<std::string>& ov, bool height_model, double amp,
                   int* checked) {
  const Scene sc = test::scene_from(toml, ov);
  std::unique_ptr<SecondOrderModel<float>> m;
  if (height_model) m = std::make_unique<HeightModel<float>>(sc);
  else m = std::make_unique<SpringMassModel<float>>(sc);
  const std::size_t n = m->nodes(), nd = m->ndof();
  AlignedVector<float> x = test::random_vector<float>(nd, amp, 17);
  std::vector<double> nref(3 * n);
  m->normals(x.data(), nref.data());
  std::vector<double> nf(3 * n);
  const kernels::ShadeLight L;
  Lighting Ld;
  for (int c = 0; c < 3; ++c) Ld.light_dir[c] = L.dir[c], Ld.base[c] = L.base[c];
  Ld.ambient = L.ambient, Ld.diffuse = L.diffuse;
  const std::vector<float> cref = diffuse_colours(nref.data(), n, Ld);
  std::vector<float> nn(3 * n), rgb(3 * n);
  kernels::FastShade(sc.params, L).run(x.data(), m->components(), nn.data(), rgb.data());
  // the tangents in double, for the conditioning term
  std::vector<double> p(3 * n);
  m->positions(x.data(), p.data());
  const int nx = sc.params.nx, ny = sc.params.ny;
  double worst = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * nx + i;
      auto P = [&](int ii, int jj, int c) {
        ii = (ii + nx) % nx, jj = (jj + ny) % ny;
        return p[3 * (static_cast<std::size_t>(jj) * nx + ii) + c];
      };
      const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, nx - 1), j0 = std::max(j - 1, 0), j1 = std::min(j + 1, ny - 1);
      double du[3], dv[3];
      for (int c = 0; c < 3; ++c) du[c] = P(i1, j, c) - P(i0, j, c), dv[c] = P(i, j1, c) - P(i, j0, c);
      const double cr[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
      const double lu = std::sqrt(du[0] * du[0] + du[1] * du[1] + du[2] * du[2]);
      const double lv = std::sqrt(dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]);
      const double lc = std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
      const double en = 16 * kU * lu * lv / lc + std::ldexp(1.0, -21);
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::abs(double(nn[c * n + k]) - nref[3 * k + c]) / en);
        worst = std::max(worst, std::abs(double(rgb[c * n + k]) - cref[3 * k + c]) / (en + 4 * kU));
      }
      ++*checked;
    }
  return worst;
}

TEST(FastShade, NormalsAndColoursWithinTheFloatBound) {
  struct C {
    std::string toml;
    std::vector<std::string> ov;
    bool height;
    double amp;
  } cases[] = {
      {"[grid]\nnx = 50\nny = 50\n", {}, false, 0.3},             // the paper's grid, strong slopes
      {"[grid]\nnx = 50\nny = 50\n", {}, false, 1e-3},            // near rest
      {"[grid]\nnx = 37\nny = 9\n", {"boundary.kind=\"vertical\""}, false, 0.2},  // masked row tails
      {"[grid]\nnx = 40\nny = 30\n[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n", {"model.kind=\"height\""}, true, 0.3},  // height model
      {"[grid]\nnx = 20\nny = 24\n", {"boundary.kind=\"periodic\""}, false, 0.2},  // wrapped edges (scalar)
  };
  for (const C& c : cases) {
    int checked = 0;
    const double w = worst_ratio(c.toml, c.ov, c.height, c.amp, &checked);
    EXPECT_LE(w, 1.0) << c.toml << " amplitude " << c.amp;
    EXPECT_GT(w, 0.0) << "float against double must differ somewhere";
    EXPECT_GT(checked, 0);
  }
}

// A flat grid has the normal (0, 0, 1) and the colour base (ambient + diffuse l_z)
// exactly, on the edges as inside.
TEST(FastShade, FlatGridFacesUp) {
  const Scene sc = test::scene_from("[grid]\nnx = 50\nny = 20\n", {});
  SpringMassModel<float> m(sc);
  const std::size_t n = m.nodes();
  std::vector<float> x(m.ndof(), 0.0f), nn(3 * n), rgb(3 * n);
  const kernels::ShadeLight L;
  kernels::FastShade sh(sc.params, L);
  sh.run(x.data(), 3, nn.data(), rgb.data());
  const double len = std::sqrt(double(L.dir[0]) * L.dir[0] + double(L.dir[1]) * L.dir[1] + double(L.dir[2]) * L.dir[2]);
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_EQ(nn[k], 0.0f) << k;
    ASSERT_EQ(nn[n + k], 0.0f) << k;
    ASSERT_NEAR(nn[2 * n + k], 1.0f, std::ldexp(1.0, -21)) << k;  // rsqrt + Newton
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(rgb[c * n + k], L.base[c] * (L.ambient + L.diffuse * L.dir[2] / len), 1e-6) << k;
  }
}

TEST(FastShade, RefusesADegenerateLight) {
  const Scene sc = test::scene_from("[grid]\nnx = 8\nny = 8\n", {});
  kernels::ShadeLight L;
  L.dir[0] = L.dir[1] = L.dir[2] = 0.0f;
  EXPECT_THROW(kernels::FastShade(sc.params, L), std::invalid_argument);
  L.dir[2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(kernels::FastShade(sc.params, L), std::invalid_argument);
}

}  // namespace
}  // namespace wavetank
