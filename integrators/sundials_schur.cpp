#include "integrators/sundials_schur.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wavetank::sundials_detail {

SchurSolver::SchurSolver(const SecondOrderModel<double>& m, void* cvode_mem)
    : model_(m), mem_(cvode_mem), nd_(m.ndof()) {
  schur_.allocate(m);
  x_.assign(nd_, 0.0);
  w_.assign(nd_, 0.0);
  z_.assign(nd_, 0.0);
  az_.assign(nd_, 0.0);
  rhs_.setZero(static_cast<Eigen::Index>(nd_));
}

SUNLinearSolver SchurSolver::make(SUNContext ctx) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) throw std::runtime_error("SUNLinSolNewEmpty failed");
  S->content = this;
  S->ops->gettype = type;
  S->ops->getid = id;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->free = release;
  return S;
}

int SchurSolver::release(SUNLinearSolver S) {
  S->content = nullptr;  // this object: not SUNDIALS' to free (SUNLinSolFree would free() it)
  SUNLinSolFreeEmpty(S);
  return 0;
}

// CVODE never calls a matrix-embedded solver's setup (it leaves lsetup
// unset), so the solve decides when to refactor, by CVODE's own rule for
// its direct solvers: at the first solve, when gamma has moved by more than
// 30 % since the factorisation, every 20 steps, and after a nonlinear
// convergence failure (a stale Jacobian is the usual cause).
bool SchurSolver::stale() const {
  double g = 0;
  long nst = 0, fails = 0;
  CVodeGetCurrentGamma(mem_, &g);
  CVodeGetNumSteps(mem_, &nst);
  CVodeGetNumNonlinSolvConvFails(mem_, &fails);
  return !factored_ || std::abs(g / gamma_ - 1) > 0.3 || nst - nst_ >= 20 || fails > fails_;
}

int SchurSolver::setup(SUNLinearSolver S, SUNMatrix) {
  auto* self = static_cast<SchurSolver*>(S->content);
  N_Vector y = nullptr;
  double gamma = 0;
  if (CVodeGetCurrentState(self->mem_, &y) < 0 || CVodeGetCurrentGamma(self->mem_, &gamma) < 0) return -1;
  CVodeGetNumSteps(self->mem_, &self->nst_);
  CVodeGetNumNonlinSolvConvFails(self->mem_, &self->fails_);
  // a failed factorisation is recoverable: CVODE retries with a smaller step
  return self->factor(N_VGetArrayPointer(y), gamma) ? 0 : 1;
}

bool SchurSolver::factor(const double* x, double gamma) {
  std::copy(x, x + nd_, x_.begin());
  gamma_ = gamma;
  ++setups_;
  factored_ = schur_.factorize(x_.data(), gamma_);
  return factored_;
}

void SchurSolver::apply(const double* bx, double* out) {
  const std::size_t nd = nd_;
  const double g = gamma_;
  const double* bv = bx + nd;
  // w = (d a/d x) b_x; z = the held dofs' dv (= b_v there), whose coupling
  // into the free rows goes to the right-hand side as gamma^2 (d a/d x) z
  model_.accel_jac_vec(x_.data(), bx, w_.data());
  bool held = false;
  for (std::size_t d = 0; d < nd; ++d) {
    const bool f = schur_.is_free(d);
    z_[d] = f ? 0.0 : bv[d];
    held = held || (!f && bv[d] != 0.0);
  }
  if (held) model_.accel_jac_vec(x_.data(), z_.data(), az_.data());
  for (std::size_t d = 0; d < nd; ++d)
    rhs_[Eigen::Index(d)] = schur_.is_free(d) ? schur_.mass(d) * (bv[d] + g * w_[d] + (held ? g * g * az_[d] : 0.0))
                                              : bv[d];
  dv_ = schur_.solve(rhs_);
  for (std::size_t d = 0; d < nd; ++d) {
    const double dv = dv_[Eigen::Index(d)];
    out[nd + d] = dv;
    out[d] = bx[d] + g * dv;
  }
}

int SchurSolver::solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, double) {
  auto* self = static_cast<SchurSolver*>(S->content);
  if (self->stale() && setup(S, nullptr) != 0) return 1;
  self->apply(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
  // CVODE's correction for a matrix factorised at an older gamma, as it
  // applies it to its own direct solvers (it leaves embedded ones alone):
  // the solution scaled by 2 / (1 + gamma / gamma_factorised)
  double g = self->gamma_;
  CVodeGetCurrentGamma(self->mem_, &g);
  if (g != self->gamma_) N_VScale(2.0 / (1.0 + g / self->gamma_), x, x);
  return std::isfinite(self->dv_.sum()) ? 0 : 1;
}

}  // namespace wavetank::sundials_detail
