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

namespace wavetank {

// Newton core shared by both methods; modified Newton (matrix at the start of
// the step), re-evaluated every kRefresh iterations when convergence is slow.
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
    mass_.resize(nd);
    gamma_free_.resize(nd);
    free_.resize(nd);
    for (std::size_t d = 0; d < nd; ++d) {
      free_[d] = m.is_free(d);
      mass_[d] = m.node_mass(static_cast<int>(d % m.nodes()));
      // the Newton matrix's damping: gamma, plus the sponge's rate times the mass
      gamma_free_[d] = free_[d] ? (m.has_sponge() ? m.params().gamma + mass_[d] * m.sponge_rate(d % m.nodes())
                                                  : m.params().gamma)
                                : 0.0;
    }
    // The sparsity pattern is fixed by the springs: build it once, map every
    // triplet of spring_jacobian (same order each call) to its slot in the
    // compressed matrix, and analyse the pattern once.
    trip_.clear();
    m.spring_jacobian(xs_.data(), trip_);
    std::vector<Eigen::Triplet<double>> pat;
    pat.reserve(trip_.size() + nd);
    for (std::size_t d = 0; d < nd; ++d) pat.emplace_back(int(d), int(d), 1.0);
    for (const auto& e : trip_)
      if (free_[e.row()] && free_[e.col()]) pat.emplace_back(e.row(), e.col(), 1.0);
    A_.resize(int(nd), int(nd));
    A_.setFromTriplets(pat.begin(), pat.end());
    A_.makeCompressed();
    slot_.assign(trip_.size(), -1);
    for (std::size_t q = 0; q < trip_.size(); ++q) {
      const auto& e = trip_[q];
      if (free_[e.row()] && free_[e.col()]) slot_[q] = slot(e.row(), e.col());
    }
    diag_.resize(nd);
    for (std::size_t d = 0; d < nd; ++d) diag_[d] = slot(int(d), int(d));
    ldlt_.analyzePattern(A_);
    tol_ = std::max(1e-10, 100.0 * std::numeric_limits<T>::epsilon());
    const ModelParams& p = m.params();
    const double force_scale = p.c * p.h * (4 + (p.diagonals ? 4 * std::sqrt(2.0) : 0));
    roundoff_accel_ = 16 * std::numeric_limits<T>::epsilon() * force_scale / *std::min_element(mass_.begin(), mass_.end());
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
        if (!assemble(s)) {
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
        rhs_[Eigen::Index(d)] = free_[d] ? -mass_[d] * F : 0.0;
        // the residual's own scale: the velocity, or the step's velocity
        // change s a where the velocity passes through zero (a standing
        // mode at its turning point has u ~ 0 everywhere)
        unorm = std::max(unorm, std::max(std::abs(double(u_[d])), std::abs(s * double(a_[d]))));
      }
      du_ = ldlt_.solve(rhs_);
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

  int slot(int r, int c) const {
    const int* inner = A_.innerIndexPtr();
    const int b = A_.outerIndexPtr()[c], e = A_.outerIndexPtr()[c + 1];
    return int(std::lower_bound(inner + b, inner + e, r) - inner);
  }
  // A = M + s gamma - s^2 K at xs_ (free block), identity on held dofs.
  bool assemble(double s) {
    trip_.clear();  // keeps its capacity: no allocation after the first call
    model_->spring_jacobian(xs_.data(), trip_);
    double* val = A_.valuePtr();
    std::fill(val, val + A_.nonZeros(), 0.0);
    for (std::size_t d = 0; d < nd_; ++d) val[diag_[d]] = free_[d] ? mass_[d] + s * gamma_free_[d] : 1.0;
    const double s2 = s * s;
    for (std::size_t q = 0; q < trip_.size(); ++q)
      if (slot_[q] >= 0) val[slot_[q]] -= s2 * trip_[q].value();
    ldlt_.factorize(A_);
    factored_ = ldlt_.info() == Eigen::Success;
    return factored_;
  }

  const SecondOrderModel<T>* model_ = nullptr;
  std::size_t nd_ = 0;
  AlignedVector<T> xs_, u_, v0_, a_;
  Eigen::VectorXd rhs_, du_;
  std::vector<double> mass_, gamma_free_;
  std::vector<bool> free_;
  std::vector<Eigen::Triplet<double>> trip_;
  std::vector<int> slot_, diag_;
  Eigen::SparseMatrix<double> A_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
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
