// Normals of surfaces read back from a result (grid_normals, models/model.hpp)
// and the PLY export that carries them: grid_normals on a model's positions
// is bitwise the model's own normals (one formula, so a result's exported
// normals are the run's), periodic edges wrap, and the nx ny nz a PLY holds
// are unit and the surface code's normals to float32 rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "models/spring_mass.hpp"
#include "surface/ply.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

constexpr const char* kScene = R"(
[grid]
nx = 13
ny = 9
[model]
s = 0.9
)";

struct Surface {
  std::vector<double> pos, nrm;
  ModelParams params;
};

// A random displaced state (in-plane and vertical) of the spring-mass model:
// its positions and the model's normals.
Surface random_surface(const std::vector<std::string>& ov, unsigned seed) {
  const Scene sc = test::scene_from(kScene, ov);
  SpringMassModel<double> m(sc);
  const AlignedVector<double> x = test::random_vector<double>(m.ndof(), 0.3, seed);
  Surface s{std::vector<double>(3 * m.nodes()), std::vector<double>(3 * m.nodes()), m.params()};
  m.positions(x.data(), s.pos.data());
  m.normals(x.data(), s.nrm.data());
  return s;
}

TEST(GridNormals, EqualTheModelsNormalsBitwise) {
  for (const auto& ov : std::vector<std::vector<std::string>>{
           {}, {"boundary.kind=\"periodic\""}, {"boundary.west=\"periodic\"", "boundary.east=\"periodic\""}}) {
    const Surface s = random_surface(ov, 5);
    std::vector<double> n(s.nrm.size());
    grid_normals(s.params, s.pos.data(), n.data());
    EXPECT_EQ(n, s.nrm) << (ov.empty() ? "fixed" : ov[0]);
  }
}

TEST(GridNormals, PeriodicEdgesWrap) {
  // a tilted plane z = a x + b y, periodic in x: the positions jump by the
  // period at the seam, the wrapped differences do not, so every normal is
  // the plane's, the edge columns included (one-sided differences would be too)
  Scene sc = test::scene_from(kScene, {"boundary.west=\"periodic\"", "boundary.east=\"periodic\""});
  const ModelParams& p = sc.params;
  const double a = 0.0, b = 0.25;  // z may not depend on x across a periodic seam
  std::vector<double> pos(3 * static_cast<std::size_t>(p.nx) * p.ny), n(pos.size());
  for (int j = 0; j < p.ny; ++j)
    for (int i = 0; i < p.nx; ++i) {
      double* q = &pos[3 * static_cast<std::size_t>(j * p.nx + i)];
      q[0] = i * p.h, q[1] = j * p.h, q[2] = a * q[0] + b * q[1];
    }
  grid_normals(p, pos.data(), n.data());
  const double len = std::sqrt(a * a + b * b + 1);
  for (std::size_t k = 0; k < n.size(); k += 3) {
    // a few roundings of O(1) numbers: 1e-14 is far above them and far below any real error
    EXPECT_NEAR(n[k], -a / len, 1e-14) << k / 3;
    EXPECT_NEAR(n[k + 1], -b / len, 1e-14) << k / 3;
    EXPECT_NEAR(n[k + 2], 1 / len, 1e-14) << k / 3;
  }
}

TEST(PlyNormals, UnitAndTheSurfaceCodesNormals) {
  const Surface s = random_surface({}, 11);
  const TriMesh tri = full_triangulation(s.params.nx, s.params.ny);
  const PlyMesh mesh = make_ply_mesh(tri, s.pos.data(), s.nrm.data());
  // each vertex's normal is its node's: the node found by its position
  for (std::size_t v = 0; v < mesh.vertices(); ++v) {
    std::size_t found = 0;
    for (std::size_t k = 0; k < s.pos.size() / 3; ++k) {
      if (s.pos[3 * k] != mesh.positions[3 * v] || s.pos[3 * k + 1] != mesh.positions[3 * v + 1] ||
          s.pos[3 * k + 2] != mesh.positions[3 * v + 2])
        continue;
      ++found;
      for (int c = 0; c < 3; ++c) EXPECT_EQ(mesh.normals[3 * v + c], s.nrm[3 * k + c]) << v;
    }
    EXPECT_EQ(found, 1u) << "vertex " << v << " is not exactly one node";
  }
  const std::string path = (std::filesystem::temp_directory_path() / "wavetank_export_test.ply").string();
  for (bool binary : {true, false}) {
    write_ply(path, mesh, binary);
    const PlyMesh back = read_ply(path);
    ASSERT_EQ(back.normals.size(), 3 * back.vertices());
    // the full triangulation uses every node; make_ply_mesh numbers them by
    // first use and carries each node's normal along with its position
    ASSERT_EQ(back.vertices(), static_cast<std::size_t>(s.params.nx) * s.params.ny);
    ASSERT_EQ(mesh.normals.size(), back.normals.size());
    for (std::size_t v = 0; v < back.vertices(); ++v) {
      const double* q = &back.normals[3 * v];
      // float32 (binary) or 9 significant digits (ASCII): each component within
      // 2^-24 relative of the double normal, the length within 3 of those of 1
      EXPECT_NEAR(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]), 1.0, 3.0 / 16777216.0) << v;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(q[c], mesh.normals[3 * v + c], 1.0 / 16777216.0) << v;
    }
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace wavetank
