// The eigen route of the modal references (modal_basis.hpp), for edges and
// islands no transform diagonalises (the paper's vertical edge among them).
//
// A = M^-1/2 K M^-1/2 on the free nodes is sparse (nine entries a row), but
// its eigenvectors are dense: one dense solve of n = nx ny free nodes costs
// ~9 n^3 flops and 8 n^2 bytes per copy. The grid's mirror symmetries cut
// that. The mirrors Px: i -> nx-1-i and Py: j -> ny-1-j are involutions that
// commute; where A commutes with one (the edges, islands and masses are
// mirror images: checked on A itself, not assumed from the scene), the space
// splits into its even and odd subspaces, which A does not couple. With both,
// the four classes (sx, sy) in {+1,-1}^2 are spanned by the orbit vectors
//   b = (e_k + sx e_Px k + sy e_Py k + sx sy e_PxPy k) / norm,
// one per orbit and class (zero, so absent, when the class is odd on a mirror
// that fixes the node). B_c^T A B_c is then a block of ~n/4 rows: a quarter
// of the memory of one dense solve and a sixteenth of its time per block,
// exact in exact arithmetic. The blocks' eigenvectors V_c give the modes
// B_c V_c, orthonormal in the M-weighted inner product like the full solve's.
#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "models/constraints.hpp"
#include "models/grid.hpp"
#include "models/lattice_dispersion.hpp"
#include "reference/modal_basis.hpp"

namespace wavetank {

struct EigenBasis::Block {
  Eigen::SparseMatrix<double> B;  // free dofs x class dimension, orthonormal columns
  Eigen::MatrixXd V;              // the block's orthonormal eigenvectors
};

namespace {

struct Setup {
  std::vector<int> free;
  Eigen::VectorXd sqrt_m;
  Eigen::SparseMatrix<double> A;  // M^-1/2 K M^-1/2, symmetric
  std::vector<Eigen::SparseMatrix<double>> B;
  std::string symmetry;
  EigenEstimate est;
};

// Whether the mirror (free slot r -> perm[r]) maps the free set onto itself
// and A onto itself. Tolerance: the mirrored diagonal sums the same <= 8
// spring terms in another order, so entries agree to a few ulps of |A|.
bool commutes(const Setup& s, const std::vector<int>& perm) {
  for (int r : perm)
    if (r < 0) return false;
  const int n = static_cast<int>(perm.size());
  Eigen::PermutationMatrix<Eigen::Dynamic> P(n);
  for (int r = 0; r < n; ++r) P.indices()[r] = perm[r];
  const Eigen::SparseMatrix<double> PA = P * s.A * P.transpose();
  const Eigen::SparseMatrix<double> D = PA - s.A;
  double dmax = 0, amax = 0;
  for (int c = 0; c < n; ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(D, c); it; ++it) dmax = std::max(dmax, std::abs(it.value()));
    for (Eigen::SparseMatrix<double>::InnerIterator it(s.A, c); it; ++it) amax = std::max(amax, std::abs(it.value()));
  }
  for (int r = 0; r < n; ++r)
    if (s.sqrt_m[r] != s.sqrt_m[perm[r]]) return false;
  return dmax <= 1e-14 * 16 * amax;
}

Setup setup(const Scene& scene) {
  Setup s;
  const auto& p = scene.params;
  const Constraints cons(p, scene);
  std::vector<int> slot(static_cast<std::size_t>(p.nodes()), -1);
  for (int k = 0; k < p.nodes(); ++k)
    if (cons.kind(k) != NodeKind::fixed) {
      slot[k] = static_cast<int>(s.free.size());
      s.free.push_back(k);
    }
  const int n = static_cast<int>(s.free.size());
  s.sqrt_m.resize(n);
  for (int r = 0; r < n; ++r) s.sqrt_m[r] = std::sqrt(p.m * mass_factor(p, s.free[r] % p.nx, s.free[r] / p.nx));
  std::vector<Eigen::Triplet<double>> tr;
  const double kt = transverse_stiffness(p);
  for_each_spring(p, [&](const Spring& sp) {
    const double k = kt * sp.factor;
    const int a = slot[sp.a], b = slot[sp.b];
    if (a >= 0) tr.emplace_back(a, a, k / (s.sqrt_m[a] * s.sqrt_m[a]));
    if (b >= 0) tr.emplace_back(b, b, k / (s.sqrt_m[b] * s.sqrt_m[b]));
    if (a >= 0 && b >= 0) {
      tr.emplace_back(a, b, -k / (s.sqrt_m[a] * s.sqrt_m[b]));
      tr.emplace_back(b, a, -k / (s.sqrt_m[a] * s.sqrt_m[b]));
    }
  });
  s.A.resize(n, n);
  s.A.setFromTriplets(tr.begin(), tr.end());

  std::vector<int> px(n), py(n);
  for (int r = 0; r < n; ++r) {
    const int i = s.free[r] % p.nx, j = s.free[r] / p.nx;
    px[r] = slot[node_index(p, p.nx - 1 - i, j)];
    py[r] = slot[node_index(p, i, p.ny - 1 - j)];
  }
  const bool mx = commutes(s, px), my = commutes(s, py);
  for (int r = 0; r < n; ++r) {
    if (!mx) px[r] = r;
    if (!my) py[r] = r;
  }
  s.symmetry = mx && my ? "x and y mirrors" : mx ? "x mirror" : my ? "y mirror" : "none";
  // classes (sx, sy); a missing mirror leaves only its even class
  std::vector<std::pair<int, int>> classes;
  for (int sx : {1, -1})
    for (int sy : {1, -1})
      if ((mx || sx == 1) && (my || sy == 1)) classes.push_back({sx, sy});
  std::vector<std::vector<Eigen::Triplet<double>>> bt(classes.size());
  std::vector<int> dim(classes.size(), 0);
  for (int r = 0; r < n; ++r) {
    const int orbit[4] = {r, px[r], py[r], px[py[r]]};
    if (*std::min_element(orbit, orbit + 4) != r) continue;  // one representative per orbit
    for (std::size_t c = 0; c < classes.size(); ++c) {
      const double sign[4] = {1.0, double(classes[c].first), double(classes[c].second),
                              double(classes[c].first * classes[c].second)};
      int idx[4], m = 0;
      double val[4];
      for (int q = 0; q < 4; ++q) {  // coinciding orbit members add up
        int u = 0;
        while (u < m && idx[u] != orbit[q]) ++u;
        if (u == m) idx[m] = orbit[q], val[m++] = 0;
        val[u] += sign[q];
      }
      double norm2 = 0;
      for (int u = 0; u < m; ++u) norm2 += val[u] * val[u];
      if (norm2 == 0) continue;  // odd on a mirror that fixes this node: not in this class
      for (int u = 0; u < m; ++u)
        if (val[u] != 0) bt[c].emplace_back(idx[u], dim[c], val[u] / std::sqrt(norm2));
      ++dim[c];
    }
  }
  s.est.free_nodes = n;
  double vec_bytes = 0, max_block = 0;
  for (std::size_t c = 0; c < classes.size(); ++c) {
    Eigen::SparseMatrix<double> B(n, dim[c]);
    B.setFromTriplets(bt[c].begin(), bt[c].end());
    s.B.push_back(std::move(B));
    const double nb = dim[c];
    s.est.blocks.push_back(dim[c]);
    vec_bytes += 8 * nb * nb;
    max_block = std::max(max_block, nb);
    s.est.flops += 9 * nb * nb * nb;
  }
  s.est.bytes = vec_bytes + 3 * 8 * max_block * max_block;
  return s;
}

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2g", v);
  return b;
}

std::string bytes_text(double v) {
  char b[32];
  if (v >= 1024.0 * (1u << 20)) std::snprintf(b, sizeof b, "%.3g GiB", v / (1u << 30));
  else std::snprintf(b, sizeof b, "%.3g MiB", v / (1u << 20));
  return b;
}

}  // namespace

bool EigenEstimate::within_limits() const { return bytes <= EigenBasis::max_bytes && flops <= EigenBasis::max_flops; }

EigenEstimate EigenBasis::estimate(const Scene& scene) { return setup(scene).est; }

EigenBasis::EigenBasis(const Scene& scene) {
  const auto& p = scene.params;
  Setup s = setup(scene);
  if (!s.est.within_limits()) {
    std::string blocks;
    for (int b : s.est.blocks) blocks += (blocks.empty() ? "" : ", ") + std::to_string(b);
    throw SceneError("grid.nx", "the eigen-decomposition reference (needed for these edges/islands: no transform "
                                "diagonalises them) on this " + std::to_string(p.nx) + "x" + std::to_string(p.ny) +
                                    " grid (" + std::to_string(s.est.free_nodes) + " free nodes, symmetry blocks of " +
                                    blocks + ") needs about " + bytes_text(s.est.bytes) + " and " +
                                    sci(s.est.flops) + " flops; the limit is " + bytes_text(max_bytes) + " and " +
                                    sci(max_flops) + " flops. Use a smaller grid, or periodic, fixed "
                                    "or half_cell edges, which the FFTW transforms solve at any size");
  }
  free_ = std::move(s.free);
  sqrt_m_ = std::move(s.sqrt_m);
  symmetry_ = s.symmetry;
  n_nodes_ = static_cast<std::size_t>(p.nodes());
  for (auto& B : s.B) {
    Block blk;
    blk.B = std::move(B);
    const Eigen::MatrixXd Ab = Eigen::MatrixXd(blk.B.transpose() * s.A * blk.B);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Ab);
    if (es.info() != Eigen::Success) throw std::runtime_error("eigen-decomposition of the lattice operator failed");
    blk.V = es.eigenvectors();
    // K is positive semi-definite: clip round-off negatives of the zero mode
    for (Eigen::Index r = 0; r < es.eigenvalues().size(); ++r) lambda_.push_back(std::max(0.0, es.eigenvalues()[r]));
    blocks_.push_back(std::move(blk));
  }
}

EigenBasis::~EigenBasis() = default;

std::string EigenBasis::route() const {
  return "eigen (SelfAdjointEigenSolver on M^-1/2 K M^-1/2, " + std::to_string(blocks_.size()) +
         " block(s) by mirror symmetry: " + symmetry_ + ")";
}

void EigenBasis::to_modes(const double* field, std::complex<double>* c) {
  const Eigen::Index n = static_cast<Eigen::Index>(free_.size());
  Eigen::VectorXd w(n);
  for (Eigen::Index r = 0; r < n; ++r) w[r] = sqrt_m_[r] * field[free_[r]];
  std::size_t off = 0;
  for (const auto& b : blocks_) {
    const Eigen::VectorXd cm = b.V.transpose() * (b.B.transpose() * w);
    for (Eigen::Index r = 0; r < cm.size(); ++r) c[off + r] = cm[r];
    off += static_cast<std::size_t>(cm.size());
  }
}

void EigenBasis::from_modes(const std::complex<double>* c, double* field) {
  const Eigen::Index n = static_cast<Eigen::Index>(free_.size());
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  std::size_t off = 0;
  for (const auto& b : blocks_) {
    Eigen::VectorXd cr(b.V.cols());  // real basis: coefficients of a real field are real
    for (Eigen::Index r = 0; r < cr.size(); ++r) cr[r] = c[off + r].real();
    w += b.B * (b.V * cr);
    off += static_cast<std::size_t>(cr.size());
  }
  for (std::size_t k = 0; k < n_nodes_; ++k) field[k] = 0;
  for (Eigen::Index r = 0; r < n; ++r) field[free_[r]] = w[r] / sqrt_m_[r];
}

}  // namespace wavetank
