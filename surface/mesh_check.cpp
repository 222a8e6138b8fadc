// Topology and error checks of a parameter-square triangulation (mesh_check.hpp).
#include "surface/mesh_check.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace wavetank {

bool MeshTopology::ok(const TriMesh& m) const {
  return bad_edges == 0 && non_ccw == 0 &&
         std::abs(param_area - static_cast<double>(m.nx - 1) * (m.ny - 1)) < 1e-9;
}

MeshTopology check_topology(const TriMesh& m) {
  MeshTopology r;
  std::map<std::pair<int, int>, int> use;
  const int nx = m.nx, ny = m.ny;
  for (const auto& t : m.tris) {
    const long ai = t[0] % nx, aj = t[0] / nx, bi = t[1] % nx, bj = t[1] / nx, ci = t[2] % nx, cj = t[2] / nx;
    const long twice = (bi - ai) * (cj - aj) - (bj - aj) * (ci - ai);
    if (twice <= 0) ++r.non_ccw;
    r.param_area += 0.5 * static_cast<double>(twice);
    for (int e = 0; e < 3; ++e) {
      const int p = t[e], q = t[(e + 1) % 3];
      ++use[{std::min(p, q), std::max(p, q)}];
    }
  }
  for (const auto& [e, n] : use) {
    ++r.edges;
    const int pi = e.first % nx, pj = e.first / nx, qi = e.second % nx, qj = e.second / nx;
    const bool on_boundary = (pi == qi && (pi == 0 || pi == nx - 1)) || (pj == qj && (pj == 0 || pj == ny - 1));
    if (on_boundary && n == 1)
      ++r.boundary_edges;
    else if (on_boundary || n != 2)
      ++r.bad_edges;
  }
  return r;
}

DroppedError dropped_error(const TriMesh& m, const double* pos, const Camera& cam) {
  const int nx = m.nx, n = m.nx * m.ny;
  std::vector<std::uint8_t> is_vertex(n, 0), done(n, 0);
  for (const auto& t : m.tris)
    for (int k : t) is_vertex[k] = 1;
  std::vector<double> err(n, 0);
  for (const auto& t : m.tris) {
    int ii[3], jj[3];
    for (int e = 0; e < 3; ++e) {
      ii[e] = t[e] % nx;
      jj[e] = t[e] / nx;
    }
    const long den = static_cast<long>(ii[1] - ii[0]) * (jj[2] - jj[0]) - static_cast<long>(jj[1] - jj[0]) * (ii[2] - ii[0]);
    if (den <= 0) continue;
    for (int j = *std::min_element(jj, jj + 3); j <= *std::max_element(jj, jj + 3); ++j)
      for (int i = *std::min_element(ii, ii + 3); i <= *std::max_element(ii, ii + 3); ++i) {
        const int k = j * nx + i;
        if (is_vertex[k] || done[k]) continue;
        const long nb = static_cast<long>(i - ii[0]) * (jj[2] - jj[0]) - static_cast<long>(j - jj[0]) * (ii[2] - ii[0]);
        const long nc = static_cast<long>(ii[1] - ii[0]) * (j - jj[0]) - static_cast<long>(jj[1] - jj[0]) * (i - ii[0]);
        if (nb < 0 || nc < 0 || nb + nc > den) continue;
        const double wb = static_cast<double>(nb) / den, wc = static_cast<double>(nc) / den, wa = 1 - wb - wc;
        Vec3 q;
        for (int c = 0; c < 3; ++c) q[c] = wa * pos[3 * t[0] + c] + wb * pos[3 * t[1] + c] + wc * pos[3 * t[2] + c];
        err[k] = screen_error(cam, {pos[3 * k], pos[3 * k + 1], pos[3 * k + 2]}, q);
        done[k] = 1;
      }
  }
  DroppedError r;
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    if (is_vertex[k]) {
      ++r.kept;
      continue;
    }
    ++r.dropped;
    if (!done[k]) {
      ++r.uncovered;
      continue;
    }
    r.max_px = std::max(r.max_px, err[k]);
    sum += err[k];
  }
  if (r.dropped > r.uncovered) r.mean_px = sum / static_cast<double>(r.dropped - r.uncovered);
  return r;
}

}  // namespace wavetank
