// CVODE's Newton systems (I - gamma J) dy = b for a second-order model,
// J = [[0, I], [d a/d x, -C]], solved through the velocity: with
// dx = b_x + gamma dv the velocity block is integrators/velocity_schur.hpp's
//   (M + gamma Gamma - gamma^2 K) dv = M (b_v + gamma (d a/d x) b_x)
// (held dofs: dv = b_v, their couplings moved to the right-hand side), a
// symmetric matrix of half the size of the first-order one, factorised by a
// sparse LDLT whose pattern is analysed once. The first-order system's LU
// (KLU, or any unsymmetric sparse LU) factorises twice the unknowns with
// pivoting and fills far more on a 2-D grid. A matrix-embedded SUNDIALS
// linear solver: CVODE calls its solve for every Newton iteration, and the
// solve refactors at CVODE's current state and gamma by CVODE's own rule for
// direct solvers (sundials_schur.cpp); between factorisations it is exact for
// the gamma of the last one, as CVODE's own direct solvers are.
#pragma once
#include <sundials/sundials_linearsolver.h>

#include <Eigen/Dense>

#include "integrators/velocity_schur.hpp"

namespace wavetank::sundials_detail {

class SchurSolver {
 public:
  // cvode_mem: where setup reads the current state and gamma.
  SchurSolver(const SecondOrderModel<double>& m, void* cvode_mem);
  // A new SUNLinearSolver (matrix-embedded) whose content is this object;
  // the caller owns it (SUNLinSolFree), this object must outlive it.
  SUNLinearSolver make(SUNContext ctx);
  long setups() const { return setups_; }
  // The factorisation at state x (its position half) and gamma, and the
  // solve of (I - gamma J(x)) out = b (b, out: state-sized), without CVODE.
  bool factor(const double* x, double gamma);
  void apply(const double* b, double* out);

 private:
  static SUNLinearSolver_Type type(SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_EMBEDDED; }
  static SUNLinearSolver_ID id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
  static int setup(SUNLinearSolver S, SUNMatrix);
  static int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, double tol);
  static int release(SUNLinearSolver S);
  bool stale() const;

  const SecondOrderModel<double>& model_;
  void* mem_;
  VelocitySchur<double> schur_;
  std::size_t nd_;
  double gamma_ = 0;
  long setups_ = 0, nst_ = 0, fails_ = 0;  // factorisations; CVODE's steps and convergence failures then
  bool factored_ = false;
  AlignedVector<double> x_, w_, z_, az_;
  Eigen::VectorXd rhs_, dv_;
};

}  // namespace wavetank::sundials_detail
