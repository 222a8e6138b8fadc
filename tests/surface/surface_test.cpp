// Adaptive triangulation (surface/): topology (no cracks, no
// T-junctions), the screen-space bound at every dropped node, full detail at
// bound zero, determinism, folded surfaces; PLY round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "surface/adaptive_mesh.hpp"
#include "surface/mesh_check.hpp"
#include "surface/ply.hpp"

namespace wavetank {
namespace {

// A smooth wavy surface over the grid: a ripple of 6-cell wavelength centred
// near the middle, decaying outwards, with horizontal sloshing as well.
std::vector<double> wavy(int nx, int ny, double amp = 1.0) {
  std::vector<double> p(3 * static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = i, y = j, r = std::hypot(x - 0.45 * nx, y - 0.55 * ny);
      const double w = amp * std::exp(-r / 12.0);
      double* q = &p[3 * static_cast<std::size_t>(j * nx + i)];
      q[0] = x + 0.3 * w * std::sin(r);
      q[1] = y + 0.2 * w * std::cos(0.7 * r);
      q[2] = w * std::cos(r * 2 * M_PI / 6);
    }
  return p;
}

Camera cam_for(int nx, int ny, double dist = 1.0) {
  Camera c;
  c.target = {0.5 * (nx - 1), 0.5 * (ny - 1), 0};
  c.eye = {0.5 * (nx - 1), 0.5 * (ny - 1) - 1.1 * ny * dist, 0.8 * ny * dist};
  return c;
}

void expect_valid(const TriMesh& m, const std::vector<double>& p, const Camera& cam, double tau) {
  const MeshTopology t = check_topology(m);
  EXPECT_EQ(t.bad_edges, 0) << "crack or T-junction";
  EXPECT_EQ(t.non_ccw, 0);
  EXPECT_NEAR(t.param_area, (m.nx - 1.0) * (m.ny - 1.0), 1e-9);  // integer areas: exact
  const DroppedError e = dropped_error(m, p.data(), cam);
  EXPECT_EQ(e.uncovered, 0);
  if (e.dropped > 0) {
    EXPECT_LT(e.max_px, tau) << "bound broken";
  }
  EXPECT_EQ(e.kept + e.dropped, static_cast<long>(m.nx) * m.ny);
}

TEST(AdaptiveMesh, FullDetailAtZeroBound) {
  for (auto [nx, ny] : {std::pair{50, 50}, {13, 7}, {2, 2}, {33, 17}}) {
    const auto p = wavy(nx, ny);
    AdaptiveTriangulator tri(nx, ny);
    const TriMesh m = tri.build(p.data(), cam_for(nx, ny), 0.0);
    EXPECT_EQ(m.triangles(), 2u * (nx - 1) * (ny - 1)) << nx << "x" << ny;
    const TriMesh full = full_triangulation(nx, ny);
    std::set<std::array<int, 3>> a(m.tris.begin(), m.tris.end()), b(full.tris.begin(), full.tris.end());
    EXPECT_EQ(a, b);  // the very triangles of the paper's split
    expect_valid(m, p, cam_for(nx, ny), 0.0);
  }
}

TEST(AdaptiveMesh, NoCracksAndBoundHoldsAcrossGridsBoundsAndDistances) {
  for (auto [nx, ny] : {std::pair{50, 50}, {17, 9}, {7, 50}, {33, 33}, {3, 2}})
    for (double tau : {0.25, 1.0, 4.0, 32.0})
      for (double dist : {0.4, 1.0, 3.0}) {
        SCOPED_TRACE(::testing::Message() << nx << "x" << ny << " tau " << tau << " dist " << dist);
        const auto p = wavy(nx, ny);
        const Camera cam = cam_for(nx, ny, dist);
        AdaptiveTriangulator tri(nx, ny);
        const TriMesh m = tri.build(p.data(), cam, tau);
        expect_valid(m, p, cam, tau);
      }
}

TEST(AdaptiveMesh, SimplifiesAndCountFallsWithBoundAndDistance) {
  const auto p = wavy(50, 50);
  AdaptiveTriangulator tri(50, 50);
  const std::size_t full = 4802;
  const auto n1 = tri.build(p.data(), cam_for(50, 50), 1.0).triangles();
  const auto n8 = tri.build(p.data(), cam_for(50, 50), 8.0).triangles();
  const auto far = tri.build(p.data(), cam_for(50, 50, 4.0), 1.0).triangles();
  // Not a tolerance: a 1-pixel bound on a 600-pixel view of a 0.4-unit
  // ripple must both keep detail and drop some of it; larger bounds and
  // distances may only drop more on this surface.
  EXPECT_LT(n1, full);
  EXPECT_GT(n1, 2u);
  EXPECT_LE(n8, n1);
  EXPECT_LE(far, n1);
}

TEST(AdaptiveMesh, PlaneNeedsTwoTriangles) {
  // A tilted plane is exactly linear in (u, v): nothing is lost by two triangles.
  std::vector<double> p(3 * 50 * 50);
  for (int k = 0; k < 2500; ++k) {
    const double i = k % 50, j = k / 50;
    p[3 * k] = i;
    p[3 * k + 1] = j;
    p[3 * k + 2] = 0.25 * i - 0.5 * j;
  }
  AdaptiveTriangulator tri(50, 50);
  // 1e-3 px: rounding of the interpolation is ~1e-13 px.
  EXPECT_EQ(tri.build(p.data(), cam_for(50, 50), 1e-3).triangles(), 2u);
}

TEST(AdaptiveMesh, FoldedSurfaceIsRefinedWhereAHeightFieldSeesNothing) {
  // z = 0 everywhere but x(u) folds back on itself (dx/du = 1 + 2.1 cos < 0
  // in places): a height-field error is zero, the 3-D error is not.
  const int nx = 40, ny = 20;
  std::vector<double> p(3 * nx * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double* q = &p[3 * (j * nx + i)];
      q[0] = i + 4.0 * std::sin(2 * M_PI * i / 12.0);
      q[1] = j;
      q[2] = 0;
    }
  Camera cam;
  cam.target = {20, 10, 0};
  cam.eye = {20, 10, 40};
  cam.up = {0, 1, 0};
  AdaptiveTriangulator tri(nx, ny);
  const TriMesh m = tri.build(p.data(), cam, 0.5);
  expect_valid(m, p, cam, 0.5);
  EXPECT_GT(m.triangles(), 2u * (nx - 1) * (ny - 1) / 4);
}

TEST(AdaptiveMesh, Deterministic) {
  const auto p = wavy(50, 50);
  AdaptiveTriangulator a(50, 50), b(50, 50);
  const TriMesh m1 = a.build(p.data(), cam_for(50, 50), 2.0);
  a.build(p.data(), cam_for(50, 50, 3.0), 0.5);  // state from a different build must not leak
  const TriMesh m2 = a.build(p.data(), cam_for(50, 50), 2.0);
  const TriMesh m3 = b.build(p.data(), cam_for(50, 50), 2.0);
  EXPECT_EQ(m1.tris, m2.tris);
  EXPECT_EQ(m1.tris, m3.tris);
}

TEST(Ply, RoundTripBinaryAndAscii) {
  const auto p = wavy(20, 12);
  AdaptiveTriangulator tri(20, 12);
  const TriMesh m = tri.build(p.data(), cam_for(20, 12), 1.0);
  std::vector<double> nrm(p.size(), 0.0);
  for (std::size_t k = 0; k < nrm.size(); k += 3) nrm[k + 2] = 1;
  std::vector<float> rgb(p.size(), 0.5f);
  const PlyMesh pm = make_ply_mesh(m, p.data(), nrm.data(), rgb.data());
  const auto dir = std::filesystem::temp_directory_path() / ("wt_ply_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (bool binary : {true, false}) {
    const std::string path = (dir / (binary ? "b.ply" : "a.ply")).string();
    write_ply(path, pm, binary);
    EXPECT_TRUE(is_wavetank_ply(path));  // the header marker the output rules recognise
    const PlyMesh back = read_ply(path);
    EXPECT_EQ(back.vertices(), pm.vertices());
    EXPECT_EQ(back.faces, pm.faces);
    ASSERT_EQ(back.positions.size(), pm.positions.size());
    // float storage (ASCII uses %.9g, which round-trips a float): 24-bit
    // mantissa, coordinates < 64 -> error < 64 * 2^-24 = 3.8e-6.
    for (std::size_t k = 0; k < pm.positions.size(); ++k) EXPECT_NEAR(back.positions[k], pm.positions[k], 4e-6);
    EXPECT_EQ(back.normals.size(), pm.normals.size());
    EXPECT_EQ(back.colours.size(), pm.colours.size());
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wavetank
