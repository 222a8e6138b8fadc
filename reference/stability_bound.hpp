// Stability of the paper's scheme (physics.md s.4). Per linear mode of
// frequency omega, symplectic Euler with explicit damping (beta = gamma dt/m,
// theta = omega dt) is stable iff 0 <= beta < 2 and theta^2 < 4 - 2 beta; so
//   dt_max = (-g + sqrt(g^2 + 4 omega^2)) / omega^2,   g = gamma / m,
// with omega the LARGEST frequency of the full (in-plane included) operator.
#pragma once
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cmath>
#include <vector>

#include "models/aligned.hpp"
#include "models/second_order_model.hpp"

namespace wavetank::exp {

// omega_max^2: the largest eigenvalue of -d a / d x at the rest state,
// restricted to the free components (where it is symmetric for uniform
// mass), by a dense symmetric eigen-solve: exact to round-off, small grids only.
template <class T>
double omega_max_squared(const SecondOrderModel<T>& m) {
  AlignedVector<T> x(m.ndof(), T(0));
  Eigen::SparseMatrix<double> J;
  m.accel_jacobian(x.data(), J);
  std::vector<int> free_idx(m.ndof(), -1);
  int nf = 0;
  for (std::size_t d = 0; d < m.ndof(); ++d)
    if (m.is_free(d)) free_idx[d] = nf++;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nf, nf);
  for (int k = 0; k < J.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(J, k); it; ++it) {
      const int r = free_idx[it.row()], c = free_idx[it.col()];
      if (r >= 0 && c >= 0) A(r, c) = -it.value();
    }
  A = 0.5 * (A + A.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A, Eigen::EigenvaluesOnly);
  return es.eigenvalues().maxCoeff();
}

inline double symplectic_euler_dt_bound(double omega2, double gamma_over_m) {
  const double g = gamma_over_m;
  if (omega2 <= 0) return g > 0 ? 2.0 / g : INFINITY;  // only the damping limit beta < 2
  return (-g + std::sqrt(g * g + 4 * omega2)) / omega2;
}

}  // namespace wavetank::exp
