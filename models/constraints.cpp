#include "models/constraints.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "models/grid.hpp"

namespace wavetank {

Object::Object(const ObjectSpec& spec) : spec_(spec) {
  if (spec_.path.empty()) throw std::invalid_argument("object: empty path");
}

std::array<double, 3> Object::position(double t) const {
  const auto& P = spec_.path;
  if (t <= P.front()[0]) return {P.front()[1], P.front()[2], P.front()[3]};
  if (t >= P.back()[0]) return {P.back()[1], P.back()[2], P.back()[3]};
  for (std::size_t k = 1; k < P.size(); ++k) {
    if (t <= P[k][0]) {
      const double w = (t - P[k - 1][0]) / (P[k][0] - P[k - 1][0]);
      return {P[k - 1][1] + w * (P[k][1] - P[k - 1][1]), P[k - 1][2] + w * (P[k][2] - P[k - 1][2]),
              P[k - 1][3] + w * (P[k][3] - P[k - 1][3])};
    }
  }
  return {P.back()[1], P.back()[2], P.back()[3]};
}

std::array<double, 3> Object::velocity(double t) const {
  const auto& P = spec_.path;
  for (std::size_t k = 1; k < P.size(); ++k) {
    if (t >= P[k - 1][0] && t < P[k][0]) {
      const double dt = P[k][0] - P[k - 1][0];
      return {(P[k][1] - P[k - 1][1]) / dt, (P[k][2] - P[k - 1][2]) / dt, (P[k][3] - P[k - 1][3]) / dt};
    }
  }
  return {0, 0, 0};
}

bool Object::lower_surface(double t, double x, double y, double& zlo, double& zhi) const {
  const auto c = position(t);
  const double dx = x - c[0], dy = y - c[1];
  if (spec_.shape == ObjectShape::sphere) {
    const double r2 = dx * dx + dy * dy, R2 = spec_.radius * spec_.radius;
    if (r2 >= R2) return false;
    const double dz = std::sqrt(R2 - r2);
    zlo = c[2] - dz;
    zhi = c[2] + dz;
    return true;
  }
  const auto& hs = spec_.half_size;
  if (std::abs(dx) >= hs[0] || std::abs(dy) >= hs[1]) return false;
  zlo = c[2] - hs[2];
  zhi = c[2] + hs[2];
  return true;
}

Constraints::Constraints(const ModelParams& p, const Scene& scene) {
  const int n = p.nodes();
  kind_.assign(n, NodeKind::free);
  auto raise = [&](int k, NodeKind kd) {
    if (static_cast<int>(kd) > static_cast<int>(kind_[k])) kind_[k] = kd;
  };
  // a free edge holds nothing (its nodes keep only their in-grid springs)
  auto edge_kind = [](EdgeKind e) {
    return e == EdgeKind::fixed ? NodeKind::fixed : e == EdgeKind::free ? NodeKind::free : NodeKind::vertical;
  };
  for (int j = 0; j < p.ny; ++j)
    for (int i = 0; i < p.nx; ++i) {
      const int k = node_index(p, i, j);
      if (i == 0 && p.edge(Side::west) != EdgeKind::periodic) raise(k, edge_kind(p.edge(Side::west)));
      if (i == p.nx - 1 && p.edge(Side::east) != EdgeKind::periodic) raise(k, edge_kind(p.edge(Side::east)));
      if (j == 0 && p.edge(Side::south) != EdgeKind::periodic) raise(k, edge_kind(p.edge(Side::south)));
      if (j == p.ny - 1 && p.edge(Side::north) != EdgeKind::periodic) raise(k, edge_kind(p.edge(Side::north)));
    }
  // a wave maker's edge is driven: its nodes follow the prescribed elevation
  // (imposed with the moving constraints), so they are held
  for (const auto& w : scene.wavemakers)
    for (int q = 0; q < (w.edge == Side::west || w.edge == Side::east ? p.ny : p.nx); ++q) {
      const bool col = w.edge == Side::west || w.edge == Side::east;
      const int i = col ? (w.edge == Side::west ? 0 : p.nx - 1) : q;
      const int j = col ? q : (w.edge == Side::south ? 0 : p.ny - 1);
      raise(node_index(p, i, j), NodeKind::fixed);
    }
  std::vector<std::int8_t> claimed(n, -1);  // kind of the explicit constraint that took a node
  for (std::size_t ci = 0; ci < scene.constraints.size(); ++ci) {
    const auto& c = scene.constraints[ci];
    const std::string key = "constraint[" + std::to_string(ci) + "]";
    int covered = 0;
    const NodeKind kd = c.kind == ConstraintKind::vertical ? NodeKind::vertical : NodeKind::fixed;
    // the claim's kind: fixed, vertical or wall (a wall's nodes are held as fixed ones)
    const auto claim = static_cast<std::int8_t>(c.kind == ConstraintKind::wall ? 3 : static_cast<int>(kd));
    if (c.kind == ConstraintKind::wall && wall_.empty()) wall_.assign(static_cast<std::size_t>(n), 0);
    if (c.shape == ShapeKind::mask && c.mask.size() != static_cast<std::size_t>(n))
      throw SceneError(key + ".file", "the mask holds " + std::to_string(c.mask.size()) + " pixels, the grid " +
                                          std::to_string(n) + " nodes (masks are read with the scene)");
    for (int j = 0; j < p.ny; ++j)
      for (int i = 0; i < p.nx; ++i) {
        const double x = i * p.h, y = j * p.h;
        bool in = false;
        switch (c.shape) {
          case ShapeKind::all: in = true; break;
          case ShapeKind::disc: {
            const double dx = x - c.center[0], dy = y - c.center[1];
            in = dx * dx + dy * dy <= c.radius * c.radius;
            break;
          }
          case ShapeKind::rect: in = x >= c.min[0] && x <= c.max[0] && y >= c.min[1] && y <= c.max[1]; break;
          case ShapeKind::mask: in = c.mask[static_cast<std::size_t>(j) * p.nx + i] != 0; break;
        }
        if (!in) continue;
        const int k = node_index(p, i, j);
        // "all" is a background that islands refine; two shaped regions of
        // different kinds on one node are a contradiction in the scene.
        if (c.shape != ShapeKind::all && claimed[k] >= 0 && claimed[k] != claim)
          throw SceneError(key, "contradicts another constraint at node (" + std::to_string(i) + ", " +
                                    std::to_string(j) + "): two of fixed, vertical-only and wall on one node");
        if (c.shape != ShapeKind::all) claimed[k] = claim;
        if (c.kind == ConstraintKind::wall) wall_[static_cast<std::size_t>(k)] = 1;
        raise(k, kd);
        ++covered;
      }
    if (covered == 0) throw SceneError(key, "covers no grid node");
  }
  for (int k = 0; k < n; ++k) {
    if (kind_[k] == NodeKind::fixed) fixed_.push_back(k);
    else if (kind_[k] == NodeKind::vertical) vertical_.push_back(k);
    else ++free_count_;
  }
  for (const auto& o : scene.objects) objects_.emplace_back(o);
}

}  // namespace wavetank
