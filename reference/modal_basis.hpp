// Bases that diagonalise the linear vertical lattice (docs/theory.md s.2-3).
// Built with wavetank_modal (fftw_plan, modal_basis, dispersion: models and
// FFTW only), which both the references and the integrators (the
// trigonometric method's exact linear propagator) link; the library
// wavetank_reference sits above the driver and so cannot be below them.
//
// m_k u_k'' = sum_springs kt f (u_b - u_a), kt = c (1 - s), f the spring's
// stiffness factor, fixed nodes held at 0. Per mode u = sum c_j phi_j,
// c_j'' + g c_j' + lambda_j c_j = 0.
//  - TransformBasis: separable FFTW transforms on the active sub-grid
//    (periodic axis -> DFT, kx h = 2 pi p / nx; fixed edges -> DST-I on the
//    interior, kx h = pi p / (nx - 1), p = 1..nx-2; half-cell edges -> DCT-I,
//    kx h = pi p / (nx - 1), p = 0..nx-1). Exact because the fixed/half-cell
//    edges are the odd/even mirror images of a periodic lattice.
//  - EigenBasis: any edges and islands: K phi = lambda M phi with M =
//    diag(m f_k), solved as the symmetric M^-1/2 K M^-1/2 (Eigen), split into
//    independent blocks by the grid's mirror symmetries where it has them.
#pragma once
#include <Eigen/Dense>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "models/scene.hpp"
#include "reference/fftw_plan.hpp"

namespace wavetank {

class ModalBasis {
 public:
  virtual ~ModalBasis() = default;
  virtual std::size_t modes() const = 0;
  // lattice omega^2 of each mode (per time unit squared)
  const std::vector<double>& lambda() const { return lambda_; }
  // continuum |k| of each mode (per length unit); empty for the eigen route
  const std::vector<double>& wavenumber() const { return k_; }
  // field: all nx*ny nodes (held nodes ignored) -> mode coefficients
  virtual void to_modes(const double* field, std::complex<double>* c) = 0;
  // coefficients -> field on all nodes (held nodes 0)
  virtual void from_modes(const std::complex<double>* c, double* field) = 0;
  virtual std::string route() const = 0;
  virtual std::string precision() const = 0;

 protected:
  std::vector<double> lambda_, k_;
};

// Which transform each axis needs, and the active sub-grid.
struct TransformLayout {
  AxisTransform tx = AxisTransform::dft, ty = AxisTransform::dft;
  int ox = 0, oy = 0, nxa = 0, nya = 0;
};

// The transform that diagonalises the vertical lattice on an axis with edges
// (a, b): periodic -> DFT, fixed -> DST-I, half_cell -> DCT-I, and with
// reflecting_walls (the continuum references) vertical-only edges as
// reflecting walls -> DCT-I too; false when none does.
bool axis_transform(EdgeKind a, EdgeKind b, bool reflecting_walls, AxisTransform& t);
// Index of the first explicit constraint that fixes a node the edges do not
// fix (an island), or -1.
int island_constraint(const Scene& scene);
// Whether any of these fixed nodes lies off the fixed edges (an island).
bool has_island(const ModelParams& p, const std::vector<int>& fixed_nodes);
// The layout of a grid whose edges a transform diagonalises and that has no
// island; false otherwise (the eigen route or a Krylov method is needed).
bool transform_layout(const ModelParams& p, bool island, bool reflecting_walls, TransformLayout& lay);
bool transform_layout(const Scene& scene, bool reflecting_walls, TransformLayout& lay);

template <class T>
class TransformBasis final : public ModalBasis {
 public:
  TransformBasis(const ModelParams& p, const TransformLayout& lay);
  std::size_t modes() const override { return grid_.size(); }
  void to_modes(const double* field, std::complex<double>* c) override;
  void from_modes(const std::complex<double>* c, double* field) override;
  std::string route() const override;
  std::string precision() const override { return sizeof(T) == 4 ? "float" : "double"; }
  const TransformLayout& layout() const { return lay_; }

 private:
  ModelParams p_;
  TransformLayout lay_;
  SpectralGrid<T> grid_;
};

// What the eigen route will cost, known before any dense matrix exists: the
// free nodes split into mirror-symmetry blocks (reference/eigen_basis.cpp),
// each solved densely. bytes: the stored eigenvectors (sum nb^2 doubles) plus
// the largest block's matrix, solver copy and result (3 max nb^2); flops: the
// dense symmetric eigen-solve with vectors, ~9 nb^3 per block (Householder
// tridiagonalisation and its accumulation ~8/3 nb^3, implicit QL ~6 nb^3).
struct EigenEstimate {
  int free_nodes = 0;
  std::vector<int> blocks;  // sizes, one per symmetry class
  double bytes = 0, flops = 0;
  bool within_limits() const;
};

class EigenBasis final : public ModalBasis {
 public:
  // Limits of the dense route: the output budget's default memory, and ~5
  // minutes of one core at a few GFLOP/s (the paper's 50x50 needs ~1e9 split
  // into blocks; a 100x100 grid with mirror-symmetric edges ~6e11).
  static constexpr double max_bytes = 2.0 * (1u << 30);
  static constexpr double max_flops = 1e12;
  // Cheap (O(nodes) memory): the sparse operator and its symmetry classes.
  static EigenEstimate estimate(const Scene& scene);
  // Throws SceneError("grid.nx", ...) naming the grid, free nodes and the
  // estimate when it exceeds the limits, before allocating any dense matrix.
  EigenBasis(const Scene& scene);
  ~EigenBasis() override;
  std::size_t modes() const override { return static_cast<std::size_t>(lambda_.size()); }
  void to_modes(const double* field, std::complex<double>* c) override;
  void from_modes(const std::complex<double>* c, double* field) override;
  std::string route() const override;
  std::string precision() const override { return "double"; }

 private:
  struct Block;
  std::vector<int> free_;          // node index of each free dof
  Eigen::VectorXd sqrt_m_;         // sqrt of node masses of the free nodes
  std::vector<Block> blocks_;      // symmetry classes, modes in this order
  std::string symmetry_;           // which mirrors split the operator
  std::size_t n_nodes_ = 0;
};

}  // namespace wavetank
