// The own implicit methods (Baraff & Witkin 1998 style: Newton on the
// velocity, one sparse symmetric solve per iteration).
//   backward Euler    x1 = x0 + h v1,       v1 = v0 + h a(t0+h, x1, v1)
//   implicit midpoint x1 = x0 + h vm,       vm = v0 + h/2 a(t0+h/2, x0 + h/2 vm, vm),
//                     v1 = 2 vm - v0        (symmetric, symplectic, order 2)
// Both solve  F(u) = u - v0 - s a(t*, x0 + s u, u) = 0  (s = h resp. h/2) by
// Newton. With a = M^-1 (f(x) - gamma v + f_ext) and K = df/dx (symmetric),
//   dF/du = I + s C - s^2 M^-1 K,  C = gamma M^-1,
// and multiplied by M the Newton matrix is symmetric:
//   (M + s gamma - s^2 K) du = -M F    (free dofs; held dofs have du = 0).
// Held (constrained) rows and columns are replaced by the identity: their
// du is zero and F there is zero because a is zero there.
#pragma once
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "integrators/fixed_step.hpp"
#include "integrators/velocity_schur.hpp"

namespace wavetank {

// Newton core shared by both methods; modified Newton (matrix at the start of
// the step), re-evaluated every kRefresh iterations when convergence is slow.
// The matrix is integrators/velocity_schur.hpp's A(s).
template <class T>
class NewtonVelocity {
 public:
  void allocate(const SecondOrderModel<T>& m) {
    model_ = &m;
    const std::size_t nd = m.ndof();
    nd_ = nd;
    xs_.assign(nd, T(0));
    u_.assign(nd, T(0));
    v0_.assign(nd, T(0));
    a_.assign(nd, T(0));
    rhs_.setZero(static_cast<Eigen::Index>(nd));
    du_.setZero(static_cast<Eigen::Index>(nd));
    schur_.allocate(m);
    tol_ = std::max(1e-10, 100.0 * std::numeric_limits<T>::epsilon());
    const ModelParams& p = m.params();
    const double force_scale = p.c * p.h * (4 + (p.diagonals ? 4 * std::sqrt(2.0) : 0));
    double m_min = INFINITY;
    for (std::size_t d = 0; d < nd; ++d) m_min = std::min(m_min, schur_.mass(d));
    roundoff_accel_ = 16 * std::numeric_limits<T>::epsilon() * force_scale / m_min;
  }

  // Solves for u given (t*, x0, v0, s) in the state buffers x, v; leaves u in
  // u(). Returns false with a message when Newton does not converge.
  bool solve(double ts, double s, const T* x, const T* v, IntegratorStats& st, Outcome& fail) {
    const std::size_t nd = nd_;
    std::copy(v, v + nd, v0_.begin());
    std::copy(v, v + nd, u_.begin());  // predictor: u = v0
    double prev = std::numeric_limits<double>::infinity();
    for (int it = 0; it < kMaxIter; ++it) {
      for (std::size_t d = 0; d < nd; ++d) xs_[d] = x[d] + static_cast<T>(s) * u_[d];
      if (it % kRefresh == 0 || !factored_) {
        factored_ = schur_.factorize(xs_.data(), s);
        if (!factored_) {
          ++st.failures;
          fail = {OutcomeStatus::convergence_failure, "sparse LDLT factorisation failed (Newton matrix singular)"};
          return false;
        }
        ++st.jac_evals;
      }
      model_->accel(ts, xs_.data(), u_.data(), a_.data());
      ++st.rhs_evals;
      double unorm = 0;
      for (std::size_t d = 0; d < nd; ++d) {
        const double F = double(u_[d]) - double(v0_[d]) - s * double(a_[d]);
        rhs_[Eigen::Index(d)] = schur_.is_free(d) ? -schur_.mass(d) * F : 0.0;
        // the residual's own scale: the velocity, or the step's velocity
        // change s a where the velocity passes through zero (a standing
        // mode at its turning point has u ~ 0 everywhere)
        unorm = std::max(unorm, std::max(std::abs(double(u_[d])), std::abs(s * double(a_[d]))));
      }
      du_ = schur_.solve(rhs_);
      ++st.lin_iters;
      ++st.nonlin_iters;
      double dn = 0;
      for (std::size_t d = 0; d < nd; ++d) {
        u_[d] += static_cast<T>(du_[Eigen::Index(d)]);
        dn = std::max(dn, std::abs(du_[Eigen::Index(d)]));
      }
      if (!std::isfinite(dn)) break;
      // converged: relative to the velocity scale, or below the residual's
      // roundoff (the springs' forces, up to c h per spring, cancel to eps
      // of that), which a decayed motion's tol |u| can fall under
      if (dn <= tol_ * unorm + s * roundoff_accel_) {
        factored_ = false;
        return true;
      }
      if (dn > 0.9 * prev) factored_ = false;  // slow: re-evaluate the matrix next iteration
      prev = dn;
    }
    factored_ = false;
    ++st.failures;
    fail = {OutcomeStatus::convergence_failure, "Newton did not converge in " + std::to_string(kMaxIter) +
                                                    " iterations (step too large for the nonlinearity?)"};
    return false;
  }
  const T* u() const { return u_.data(); }
  const T* v0() const { return v0_.data(); }

 private:
  static constexpr int kMaxIter = 30;
  static constexpr int kRefresh = 6;

  const SecondOrderModel<T>* model_ = nullptr;
  std::size_t nd_ = 0;
  AlignedVector<T> xs_, u_, v0_, a_;
  Eigen::VectorXd rhs_, du_;
  VelocitySchur<T> schur_;
  double tol_ = 1e-10;
  double roundoff_accel_ = 0;  // the accelerations' roundoff scale (velocity per unit s)
  bool factored_ = false;
};

template <class T>
class BackwardEuler final : public FixedStepIntegrator<T> {
 public:
  std::string name() const override { return "backward_euler"; }

 protected:
  void allocate() override { newton_.allocate(*this->so_); }
  bool step(double h) override {
    if (!newton_.solve(this->t_ + h, h, this->x(), this->v(), this->stats_, this->fail_)) return false;
    T* x = this->x();
    T* v = this->v();
    const T* u = newton_.u();
    const T hh = static_cast<T>(h);
    for (std::size_t d = 0; d < this->nd_; ++d) {
      v[d] = u[d];
      x[d] += hh * u[d];
    }
    return true;
  }

 private:
  NewtonVelocity<T> newton_;
};

template <class T>
class ImplicitMidpoint final : public FixedStepIntegrator<T> {
 public:
  std::string name() const override { return "implicit_midpoint"; }

 protected:
  void allocate() override { newton_.allocate(*this->so_); }
  bool step(double h) override {
    if (!newton_.solve(this->t_ + 0.5 * h, 0.5 * h, this->x(), this->v(), this->stats_, this->fail_)) return false;
    T* x = this->x();
    T* v = this->v();
    const T* u = newton_.u();
    const T* v0 = newton_.v0();
    const T hh = static_cast<T>(h);
    for (std::size_t d = 0; d < this->nd_; ++d) {
      x[d] += hh * u[d];
      v[d] = T(2) * u[d] - v0[d];
    }
    return true;
  }

 private:
  NewtonVelocity<T> newton_;
};

}  // namespace wavetank
