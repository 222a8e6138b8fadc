// A model that counts its own evaluations: it wraps the scene's second-order
// model and forwards every force call, counting them. The stability
// experiment divides the counts by the steps taken, so "RHS evaluations per
// step" is measured through the model, whatever the integrator (or the
// library behind it, GSL's step doubling, SUNDIALS' stages) reports itself.
// Its name differs from the wrapped model's, so kernels that recognise a
// model by name (the fused symplectic Euler) take their generic path, which
// performs the same operations.
#pragma once
#include <memory>

#include "models/model.hpp"
#include "models/second_order_model.hpp"

namespace wavetank::stability {

class CountingModel final : public SecondOrderModel<double> {
 public:
  explicit CountingModel(const Scene& sc)
      : SecondOrderModel<double>(sc), inner_(make_second_order_model<double>(sc)) {}

  std::string name() const override { return "counted " + inner_->name(); }
  int components() const override { return inner_->components(); }
  void spring_forces(const double* x, double* f) const override {
    ++forces;
    inner_->spring_forces(x, f);
  }
  void spring_jac_vec(const double* x, const double* w, double* out) const override {
    ++jac_vecs;
    inner_->spring_jac_vec(x, w, out);
  }
  void spring_jacobian(const double* x, std::vector<Eigen::Triplet<double>>& trip) const override {
    ++jacobians;
    inner_->spring_jacobian(x, trip);
  }
  double potential_energy(const double* x) const override { return inner_->potential_energy(x); }

  // Calls so far.
  mutable long forces = 0, jac_vecs = 0, jacobians = 0;

 private:
  std::unique_ptr<SecondOrderModel<double>> inner_;
};

}  // namespace wavetank::stability
