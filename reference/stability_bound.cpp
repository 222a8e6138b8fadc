#include "reference/stability_bound.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <algorithm>
#include <vector>

#include "models/aligned.hpp"

namespace wavetank {

Eigen::SparseMatrix<double> rest_operator(const SecondOrderModel<double>& m, const double* at) {
  AlignedVector<double> x(m.ndof(), 0.0);
  if (at) std::copy(at, at + m.ndof(), x.begin());
  Eigen::SparseMatrix<double> J;
  m.accel_jacobian(x.data(), J);
  std::vector<int> free_idx(m.ndof(), -1);
  int nf = 0;
  for (std::size_t d = 0; d < m.ndof(); ++d)
    if (m.is_free(d)) free_idx[d] = nf++;
  std::vector<Eigen::Triplet<double>> trip;
  for (int k = 0; k < J.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(J, k); it; ++it) {
      const int r = free_idx[it.row()], c = free_idx[it.col()];
      if (r >= 0 && c >= 0) trip.emplace_back(r, c, -it.value());
    }
  Eigen::SparseMatrix<double> A(nf, nf);
  A.setFromTriplets(trip.begin(), trip.end());
  return 0.5 * (Eigen::SparseMatrix<double>(A.transpose()) + A);
}

double omega_max_squared(const SecondOrderModel<double>& m, const double* at) {
  const Eigen::MatrixXd A(rest_operator(m, at));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A, Eigen::EigenvaluesOnly);
  return es.eigenvalues().maxCoeff();
}

std::vector<double> top_rest_mode(const SecondOrderModel<double>& m, double* omega2) {
  const Eigen::MatrixXd A(rest_operator(m));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
  const Eigen::Index top = A.rows() - 1;
  if (omega2) *omega2 = es.eigenvalues()(top);
  // rest_operator numbers the free components in order
  std::vector<double> u(m.ndof(), 0.0);
  Eigen::Index r = 0;
  for (std::size_t d = 0; d < m.ndof(); ++d)
    if (m.is_free(d)) u[d] = es.eigenvectors()(r++, top);
  return u;
}

}  // namespace wavetank
