// omega_max^2, the number the stability bound rests on, from its one operator
// (reference/stability_bound.hpp's rest_operator) by both solvers: the dense
// eigen-solve and the stability experiment's Lanczos
// (experiments/stability/omega_max.hpp). On a periodic height-only lattice
// the operator is diagonal in Fourier modes, so its largest eigenvalue is the
// largest lattice omega^2 (reference/dispersion.hpp) over the grid's
// wavenumbers k = 2 pi p / (n h): an exact value both must reproduce.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "experiments/stability/omega_max.hpp"
#include "models/model.hpp"
#include "reference/dispersion.hpp"
#include "reference/stability_bound.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

constexpr int kNx = 12, kNy = 10;

std::unique_ptr<SecondOrderModel<double>> periodic_height_lattice(bool diagonals) {
  const Scene sc = test::scene_from(
      "[grid]\nnx = 12\nny = 10\nh = 1.0\ndiagonals = " + std::string(diagonals ? "true" : "false") +
      "\n[model]\nkind = \"height\"\nm = 4.0\nc = 7.0\ns = 0.8\n[boundary]\nkind = \"periodic\"\n"
      "[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n");
  return make_second_order_model<double>(sc);
}

double exact_omega2_max(const ModelParams& p) {
  const LatticeDispersion L = lattice_dispersion(p);
  double w2 = 0;
  for (int q = 0; q < kNy; ++q)
    for (int pp = 0; pp < kNx; ++pp)
      w2 = std::max(w2, L.omega2(2 * std::numbers::pi * pp / (kNx * p.h), 2 * std::numbers::pi * q / (kNy * p.h)));
  return w2;
}

TEST(OmegaMax, RestOperatorIsTheSymmetricFreeBlock) {
  const auto m = periodic_height_lattice(true);
  const Eigen::SparseMatrix<double> A = rest_operator(*m);
  long free = 0;
  for (std::size_t d = 0; d < m->ndof(); ++d) free += m->is_free(d) ? 1 : 0;
  EXPECT_EQ(free, kNx * kNy);  // heights only: every in-plane component is held
  EXPECT_EQ(A.rows(), free);
  EXPECT_EQ(A.cols(), free);
  // symmetrised as (A^T + A) / 2: the two halves are the same sums, to the bit
  EXPECT_EQ((A - Eigen::SparseMatrix<double>(A.transpose())).norm(), 0.0);
}

TEST(OmegaMax, DenseAndLanczosReproduceTheLatticeSpectrum) {
  for (bool diagonals : {true, false}) {
    const auto m = periodic_height_lattice(diagonals);
    const double exact = exact_omega2_max(m->params());
    // round-off of a symmetric eigen-solve of a 120 x 120 matrix with O(1)
    // entries: a few hundred ulps of the largest eigenvalue at most
    EXPECT_NEAR(omega_max_squared(*m) / exact, 1.0, 1e-12) << "diagonals " << diagonals;
    // Lanczos converges to its own stopping rule: residual <= 1e-11 omega2,
    // which bounds the distance to an eigenvalue (omega_max.hpp)
    const stability::LanczosEstimate le = stability::omega_max_squared_lanczos(*m);
    EXPECT_LE(le.residual, 1e-11 * le.omega2);
    EXPECT_NEAR(le.omega2 / exact, 1.0, 1e-10) << "diagonals " << diagonals;
  }
}

}  // namespace
}  // namespace wavetank
