// The IMEX split of a second-order model for ARKODE's ARKStep (the SUNDIALS
// side is in sundials_adapters.cpp; nothing here needs a SUNDIALS header):
//   y = [x; v],  y' = f_I(y) + f_E(t, y)
//   f_I = [v; a_s(x)]               the springs: stiff, implicit
//   f_E = [0; -C v + a_ext(t)]      damping and external forces: explicit
// with a_s = f(x) / m (held components 0), C = diag(gamma / m) and a_ext the
// external forces over the node masses. The stiffness is in f_I alone
// (omega^2 = spring stiffness / m; the damping rate gamma / m is small), and
// f_E is cheap and non-stiff. f_I's Jacobian [[0, I], [d a_s / d x, 0]] is
// sparse with a pattern fixed by the springs: it is laid out once as CSR,
// with every diagonal slot present (ARKODE forms I - gamma J in place), and
// each evaluation writes the values through a map from the model's
// Jacobian triplets (same order every call) to their CSR slots.
#pragma once
#include <vector>

#include "models/second_order_model.hpp"

namespace wavetank {

class ImexSplit {
 public:
  void init(const SecondOrderModel<double>& m);
  void implicit_rhs(const double* y, double* ydot) const;
  void explicit_rhs(double t, const double* y, double* ydot) const;
  // CSR of f_I's Jacobian at y: row pointers, column indices, values.
  void jacobian(const double* y, std::vector<double>& values);
  const std::vector<long>& row_ptr() const { return row_ptr_; }
  const std::vector<long>& col_idx() const { return col_idx_; }
  std::size_t nnz() const { return col_idx_.size(); }

 private:
  const SecondOrderModel<double>* m_ = nullptr;
  std::size_t nd_ = 0;
  std::vector<double> inv_mass_, rate_;
  std::vector<char> free_;
  mutable std::vector<double> f_;
  std::vector<Eigen::Triplet<double>> trip_;
  std::vector<long> row_ptr_, col_idx_, slot_, ident_slot_;
};

}  // namespace wavetank
