// The paper's spring-mass grid (full 3-D model) and its height-only reduction
// for scenes where every node is vertical-only or fixed. Both are rows of
// the model registry and share the [model] keys m, c, gamma, s, inv_sqrt,
// newton_iterations, stretch.
#pragma once
#include "models/registry.hpp"
#include "models/second_order_model.hpp"

namespace wavetank {

// The paper's full 3-D spring-mass grid.
template <class T>
class SpringMassModel final : public SecondOrderModel<T> {
 public:
  explicit SpringMassModel(const Scene& scene);
  std::string name() const override { return "spring_mass"; }
  int components() const override { return 3; }
  // The fast kernel (models/kernels/fast_forces.hpp) where it covers the
  // parameters, else reference_spring_forces; equal as values either way.
  void spring_forces(const T* x, T* f) const override;
  // The clear implementation: spring by spring, added to both ends.
  void reference_spring_forces(const T* x, T* f) const;
  void spring_jac_vec(const T* x, const T* w, T* out) const override;
  void spring_jacobian(const T* x, std::vector<Eigen::Triplet<double>>& trip) const override;
  double potential_energy(const T* x) const override;
};

// Reduced model for scenes where every node is vertical-only (or fixed):
// state is heights only; equal to the full model under that constraint.
template <class T>
class HeightModel final : public SecondOrderModel<T> {
 public:
  explicit HeightModel(const Scene& scene);
  std::string name() const override { return "height"; }
  int components() const override { return 1; }
  void spring_forces(const T* x, T* f) const override;  // fast kernel or the reference, as above
  void reference_spring_forces(const T* x, T* f) const;
  void spring_jac_vec(const T* x, const T* w, T* out) const override;
  void spring_jacobian(const T* x, std::vector<Eigen::Triplet<double>>& trip) const override;
  double potential_energy(const T* x) const override;
};

ModelInfo spring_mass_model_info();
ModelInfo height_model_info();

}  // namespace wavetank
