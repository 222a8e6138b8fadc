// omega_max^2 of a grid too large for reference/stability_bound's dense
// eigen-solve (the paper's 50 x 50 has ~7000 free components): Lanczos on
// the same operator (rest_operator, reference/stability_bound.hpp), with full
// re-orthogonalisation (a few hundred vectors: cheap at this size, and it
// keeps the Ritz values free of ghost copies). The largest Ritz value
// theta is a Rayleigh quotient, so theta <= lambda_max; the residual
// |beta_k s_k| bounds the distance from theta to an eigenvalue, and the
// experiment checks the method against the dense solve on the 16 x 16 grid.
#pragma once
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cmath>
#include <random>
#include <vector>

#include "models/second_order_model.hpp"
#include "reference/stability_bound.hpp"

namespace wavetank::stability {

struct LanczosEstimate {
  double omega2 = 0;    // largest Ritz value
  double residual = 0;  // |beta_k s_k|: an eigenvalue lies within it of omega2
  int iterations = 0;
};

inline LanczosEstimate omega_max_squared_lanczos(const SecondOrderModel<double>& m, int max_iter = 400,
                                                 double rel_tol = 1e-11) {
  const Eigen::SparseMatrix<double> A = rest_operator(m);
  const int nf = static_cast<int>(A.rows());
  const int kmax = std::min(max_iter, nf);
  Eigen::MatrixXd V(nf, kmax + 1);
  std::mt19937_64 rng(12345);  // a fixed start vector: the estimate is reproducible
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < nf; ++i) V(i, 0) = u(rng);
  V.col(0).normalize();
  std::vector<double> alpha, beta;
  LanczosEstimate est;
  for (int k = 0; k < kmax; ++k) {
    Eigen::VectorXd w = A * V.col(k);
    alpha.push_back(V.col(k).dot(w));
    // full re-orthogonalisation, twice (classical Gram-Schmidt loses it once)
    for (int pass = 0; pass < 2; ++pass) w -= V.leftCols(k + 1) * (V.leftCols(k + 1).transpose() * w);
    const double b = w.norm();
    const int n = k + 1;
    // the small tridiagonal solve only every 10 vectors (and at the end)
    if (n % 10 != 0 && n != kmax && b > 1e-300) {
      beta.push_back(b);
      V.col(k + 1) = w / b;
      continue;
    }
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) T(i, i) = alpha[i];
    for (int i = 0; i + 1 < n; ++i) T(i, i + 1) = T(i + 1, i) = beta[i];
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(T);
    est.omega2 = es.eigenvalues()(n - 1);
    est.residual = std::abs(b * es.eigenvectors()(n - 1, n - 1));
    est.iterations = n;
    if (est.residual <= rel_tol * est.omega2 || b <= 1e-300) break;
    beta.push_back(b);
    V.col(k + 1) = w / b;
  }
  return est;
}

}  // namespace wavetank::stability
