// The symmetric Newton matrix of an implicit step of a second-order model,
// taken in the velocity. For y = [x; v] with x' = v, v' = a = M^-1 (f(x) -
// Gamma v + f_ext), K = df/dx (symmetric) and the step's coefficient s, the
// implicit equations reduce to one in the velocity whose matrix, multiplied
// by M, is
//   A(s) = M + s Gamma - s^2 K(x)     on the free dofs,
// the identity on held (constrained) dofs, whose acceleration is zero.
// Gamma = gamma plus the sponge's rate times the mass (the absorbing edges).
// The springs fix the sparsity pattern: it is built once, every triplet of
// spring_jacobian (same order each call) mapped to its slot in the
// compressed matrix, and analysed once (Eigen's SimplicialLDLT, AMD order).
// Users: the own backward Euler and implicit midpoint (integrators/
// implicit_methods.hpp, s = h and h/2) and CVODE's Newton solve through the
// velocity Schur complement (integrators/sundials_schur.cpp, s = CVODE's
// gamma).
#pragma once
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <vector>

#include "models/aligned.hpp"
#include "models/second_order_model.hpp"

namespace wavetank {

template <class T>
class VelocitySchur {
 public:
  void allocate(const SecondOrderModel<T>& m) {
    model_ = &m;
    const std::size_t nd = m.ndof();
    nd_ = nd;
    mass_.resize(nd);
    gamma_free_.resize(nd);
    free_.resize(nd);
    for (std::size_t d = 0; d < nd; ++d) {
      free_[d] = m.is_free(d);
      mass_[d] = m.node_mass(static_cast<int>(d % m.nodes()));
      gamma_free_[d] = free_[d] ? (m.has_sponge() ? m.params().gamma + mass_[d] * m.sponge_rate(d % m.nodes())
                                                  : m.params().gamma)
                                : 0.0;
    }
    const AlignedVector<T> x0(nd, T(0));
    trip_.clear();
    m.spring_jacobian(x0.data(), trip_);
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
  }

  // A(s) at x, factorised; false when the factorisation fails (singular).
  bool factorize(const T* x, double s) {
    trip_.clear();  // keeps its capacity: no allocation after the first call
    model_->spring_jacobian(x, trip_);
    double* val = A_.valuePtr();
    std::fill(val, val + A_.nonZeros(), 0.0);
    for (std::size_t d = 0; d < nd_; ++d) val[diag_[d]] = free_[d] ? mass_[d] + s * gamma_free_[d] : 1.0;
    const double s2 = s * s;
    for (std::size_t q = 0; q < trip_.size(); ++q)
      if (slot_[q] >= 0) val[slot_[q]] -= s2 * trip_[q].value();
    ldlt_.factorize(A_);
    return ldlt_.info() == Eigen::Success;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const { return ldlt_.solve(rhs); }

  std::size_t ndof() const { return nd_; }
  bool is_free(std::size_t d) const { return free_[d]; }
  double mass(std::size_t d) const { return mass_[d]; }
  double gamma(std::size_t d) const { return gamma_free_[d]; }  // Gamma on free dofs, 0 on held ones

 private:
  int slot(int r, int c) const {
    const int* inner = A_.innerIndexPtr();
    const int b = A_.outerIndexPtr()[c], e = A_.outerIndexPtr()[c + 1];
    return int(std::lower_bound(inner + b, inner + e, r) - inner);
  }

  const SecondOrderModel<T>* model_ = nullptr;
  std::size_t nd_ = 0;
  std::vector<double> mass_, gamma_free_;
  std::vector<bool> free_;
  std::vector<Eigen::Triplet<double>> trip_;
  std::vector<int> slot_, diag_;
  Eigen::SparseMatrix<double> A_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
};

}  // namespace wavetank
