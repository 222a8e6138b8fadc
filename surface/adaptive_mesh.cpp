// Restricted-quadtree triangulation over the parameter square (see
// adaptive_mesh.hpp for the algorithm and its guarantees).
#include "surface/adaptive_mesh.hpp"

#include <stdexcept>

namespace wavetank {

TriMesh full_triangulation(int nx, int ny) {
  TriMesh m;
  m.nx = nx;
  m.ny = ny;
  m.tris.reserve(2 * static_cast<std::size_t>(nx - 1) * (ny - 1));
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int k00 = j * nx + i, k10 = k00 + 1, k01 = k00 + nx, k11 = k01 + 1;
      m.tris.push_back({k00, k10, k01});
      m.tris.push_back({k01, k10, k11});
    }
  return m;
}

AdaptiveTriangulator::AdaptiveTriangulator(int nx, int ny) : nx_(nx), ny_(ny) {
  if (nx < 2 || ny < 2) throw std::invalid_argument("adaptive triangulation needs nx, ny >= 2");
  Level top;
  top.I = {{0, nx - 1}};
  top.J = {{0, ny - 1}};
  top.parent_i = {-1};
  top.parent_j = {-1};
  levels_.push_back(top);
  auto refine = [](const std::vector<std::array<int, 2>>& in, std::vector<std::array<int, 2>>& out,
                   std::vector<int>& parent) {
    bool any = false;
    for (int a = 0; a < static_cast<int>(in.size()); ++a) {
      const auto [lo, hi] = in[a];
      if (hi - lo >= 2) {
        const int mid = (lo + hi) / 2;
        out.push_back({lo, mid});
        out.push_back({mid, hi});
        parent.push_back(a);
        parent.push_back(a);
        any = true;
      } else {
        out.push_back({lo, hi});
        parent.push_back(a);
      }
    }
    return any;
  };
  for (;;) {
    const Level& prev = levels_.back();
    Level next;
    const bool gi = refine(prev.I, next.I, next.parent_i);
    const bool gj = refine(prev.J, next.J, next.parent_j);
    if (!gi && !gj) break;
    levels_.push_back(std::move(next));
  }
  for (auto& L : levels_) {
    L.split.assign(L.I.size() * L.J.size(), 0);
    L.wants.assign(L.I.size() * L.J.size(), -1);
  }
}

bool AdaptiveTriangulator::active(int d, int a, int b) const {
  if (d == 0) return true;
  const Level& L = levels_[d];
  return levels_[d - 1].split[quad(d - 1, L.parent_i[a], L.parent_j[b])] != 0;
}

// Restricted quadtree: splitting (d, a, b) splits its ancestors and the
// parents of its four same-level neighbours, so no leaf borders a leaf more
// than one level finer.
void AdaptiveTriangulator::force_split(int d, int a, int b) {
  Level& L = levels_[d];
  auto& s = L.split[quad(d, a, b)];
  if (s) return;
  s = 1;
  if (d == 0) return;
  force_split(d - 1, L.parent_i[a], L.parent_j[b]);
  const int na = static_cast<int>(L.I.size()), nb = static_cast<int>(L.J.size());
  const int da[4] = {-1, 1, 0, 0}, db[4] = {0, 0, -1, 1};
  for (int e = 0; e < 4; ++e) {
    const int a2 = a + da[e], b2 = b + db[e];
    if (a2 < 0 || b2 < 0 || a2 >= na || b2 >= nb) continue;
    force_split(d - 1, L.parent_i[a2], L.parent_j[b2]);
  }
}

namespace {

// Screen error at node (i, j) of the triangle with parameter-space corners
// c[3] (node indices), or -1 when (i, j) is outside it.
double tri_error(const double* pos, const Camera& cam, int nx, const int c[3], int i, int j) {
  const int ai = c[0] % nx, aj = c[0] / nx, bi = c[1] % nx, bj = c[1] / nx, ci = c[2] % nx, cj = c[2] / nx;
  const long den = static_cast<long>(bi - ai) * (cj - aj) - static_cast<long>(bj - aj) * (ci - ai);
  const long nb = static_cast<long>(i - ai) * (cj - aj) - static_cast<long>(j - aj) * (ci - ai);
  const long nc = static_cast<long>(bi - ai) * (j - aj) - static_cast<long>(bj - aj) * (i - ai);
  if (nb < 0 || nc < 0 || nb + nc > den) return -1;
  const double wb = static_cast<double>(nb) / den, wc = static_cast<double>(nc) / den, wa = 1 - wb - wc;
  const double *A = pos + 3 * c[0], *B = pos + 3 * c[1], *C = pos + 3 * c[2], *P = pos + 3 * (j * nx + i);
  const Vec3 q{wa * A[0] + wb * B[0] + wc * C[0], wa * A[1] + wb * B[1] + wc * C[1],
               wa * A[2] + wb * B[2] + wc * C[2]};
  return screen_error(cam, {P[0], P[1], P[2]}, q);
}

}  // namespace

// Whether the quad's plain two-triangle approximation drops a node whose
// error reaches tau (the refinement test; the exact check is in emit_leaf).
bool AdaptiveTriangulator::wants_split(int d, int a, int b) {
  Level& L = levels_[d];
  auto& w = L.wants[quad(d, a, b)];
  if (w >= 0) return w != 0;
  const auto [i0, i1] = L.I[a];
  const auto [j0, j1] = L.J[b];
  const int c1[3] = {j0 * nx_ + i0, j0 * nx_ + i1, j1 * nx_ + i0};
  const int c2[3] = {j1 * nx_ + i0, j0 * nx_ + i1, j1 * nx_ + i1};
  bool bad = false;
  for (int j = j0; j <= j1 && !bad; ++j)
    for (int i = i0; i <= i1 && !bad; ++i) {
      if ((i == i0 || i == i1) && (j == j0 || j == j1)) continue;
      double e = tri_error(pos_, *cam_, nx_, c1, i, j);
      if (e < 0) e = tri_error(pos_, *cam_, nx_, c2, i, j);
      bad = e >= tau_;
    }
  w = bad ? 1 : 0;
  return bad;
}

bool AdaptiveTriangulator::refine_sweep() {
  bool changed = false;
  for (int d = 0; d + 1 < static_cast<int>(levels_.size()); ++d) {
    const Level& L = levels_[d];
    const int na = static_cast<int>(L.I.size()), nb = static_cast<int>(L.J.size());
    for (int b = 0; b < nb; ++b)
      for (int a = 0; a < na; ++a) {
        if (L.split[quad(d, a, b)] || !active(d, a, b)) continue;
        if (L.I[a][1] - L.I[a][0] < 2 && L.J[b][1] - L.J[b][0] < 2) continue;  // one cell
        if (wants_split(d, a, b)) {
          force_split(d, a, b);
          changed = true;
        }
      }
  }
  return changed;
}

bool AdaptiveTriangulator::emit_leaf(int d, int a, int b, std::vector<std::array<int, 3>>& out, bool check) {
  const Level& L = levels_[d];
  const auto [i0, i1] = L.I[a];
  const auto [j0, j1] = L.J[b];
  const int na = static_cast<int>(L.I.size()), nb = static_cast<int>(L.J.size());
  auto finer = [&](int a2, int b2) {
    return a2 >= 0 && b2 >= 0 && a2 < na && b2 < nb && L.split[quad(d, a2, b2)] != 0;
  };
  auto node = [&](int i, int j) { return j * nx_ + i; };
  // Boundary polygon, counter-clockwise: corners plus the midpoints that a
  // finer neighbour shares (the boundary of the square has none).
  int poly[8], np = 0, apex = -1;
  auto put_mid = [&](bool present, int i, int j) {
    if (!present) return;
    if (apex < 0) apex = np;
    poly[np++] = node(i, j);
  };
  const int mi = (i0 + i1) / 2, mj = (j0 + j1) / 2;
  poly[np++] = node(i0, j0);
  put_mid(i1 - i0 >= 2 && finer(a, b - 1), mi, j0);
  poly[np++] = node(i1, j0);
  put_mid(j1 - j0 >= 2 && finer(a + 1, b), i1, mj);
  poly[np++] = node(i1, j1);
  put_mid(i1 - i0 >= 2 && finer(a, b + 1), mi, j1);
  poly[np++] = node(i0, j1);
  put_mid(j1 - j0 >= 2 && finer(a - 1, b), i0, mj);
  const std::size_t first = out.size();
  if (apex < 0) {  // the paper's diagonal p_i+1j - p_ij+1
    out.push_back({poly[0], poly[1], poly[3]});
    out.push_back({poly[3], poly[1], poly[2]});
  } else {  // fan from a shared midpoint: np - 2 triangles, none degenerate
    for (int k = 1; k + 1 < np; ++k) out.push_back({poly[apex], poly[(apex + k) % np], poly[(apex + k + 1) % np]});
  }
  if (!check) return true;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const int k = node(i, j);
      bool vertex = false;
      for (int p = 0; p < np; ++p) vertex = vertex || poly[p] == k;
      if (vertex) continue;
      for (std::size_t t = first; t < out.size(); ++t) {
        const double e = tri_error(pos_, *cam_, nx_, out[t].data(), i, j);
        if (e < 0) continue;
        if (e >= tau_) return false;
        break;
      }
    }
  return true;
}

TriMesh AdaptiveTriangulator::build(const double* pos3, const Camera& cam, double tau_px, LodStats* stats) {
  pos_ = pos3;
  cam_ = &cam;
  tau_ = tau_px;
  for (auto& L : levels_) {
    std::fill(L.split.begin(), L.split.end(), 0);
    std::fill(L.wants.begin(), L.wants.end(), -1);
  }
  TriMesh m;
  m.nx = nx_;
  m.ny = ny_;
  int passes = 0, leaves = 0;
  for (;;) {
    ++passes;
    while (refine_sweep()) {
    }
    m.tris.clear();
    leaves = 0;
    std::vector<std::array<int, 3>> bad;  // (d, a, b) of leaves breaking the bound
    for (int d = 0; d < static_cast<int>(levels_.size()); ++d) {
      const Level& L = levels_[d];
      const int na = static_cast<int>(L.I.size()), nb = static_cast<int>(L.J.size());
      for (int b = 0; b < nb; ++b)
        for (int a = 0; a < na; ++a) {
          if (L.split[quad(d, a, b)] || !active(d, a, b)) continue;
          ++leaves;
          if (!emit_leaf(d, a, b, m.tris, true)) bad.push_back({d, a, b});
        }
    }
    if (bad.empty()) break;
    for (const auto& q : bad) force_split(q[0], q[1], q[2]);
  }
  if (stats) *stats = {passes, leaves, static_cast<int>(levels_.size())};
  pos_ = nullptr;
  cam_ = nullptr;
  return m;
}

}  // namespace wavetank
