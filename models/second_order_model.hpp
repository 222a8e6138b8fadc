// Second-order (mechanical) models: y = [x; v] with
//   m_k x''_k + gamma x'_k = f_k(x) + f_ext_k(t)          (paper, eq. of motion)
// x are DISPLACEMENTS from the flat rest grid, stored structure-of-arrays by
// component: full model x = [ux(n) uy(n) uz(n)], height model x = [uz(n)].
// The first-order form seen by a general integrator is y' = [v; a(t, x, v)].
// Constrained components have a = 0; project() re-imposes constraints and
// rigid objects on a state. The split integrators (symplectic Euler, Verlet,
// the implicit velocity solvers, the fused stepper) use this view.
#pragma once
#include "models/model.hpp"

namespace wavetank {

template <class T>
class SecondOrderModel : public Model<T> {
 public:
  explicit SecondOrderModel(const Scene& scene);
  using Model<T>::nodes;

  virtual int components() const = 0;  // 3 = full, 1 = height only
  std::size_t ndof() const { return this->nodes() * static_cast<std::size_t>(components()); }
  std::size_t state_size() const override { return 2 * ndof(); }
  const SecondOrderModel<T>* second_order() const override { return this; }

  // Conservative spring forces f(x): no damping, no f_ext, no constraints.
  virtual void spring_forces(const T* x, T* f) const = 0;
  // out = (d f / d x) w (exact derivative of the exact-1/l model).
  virtual void spring_jac_vec(const T* x, const T* w, T* out) const = 0;
  // Triplets of d f / d x.
  virtual void spring_jacobian(const T* x, std::vector<Eigen::Triplet<double>>& trip) const = 0;
  virtual double potential_energy(const T* x) const = 0;

  // a = (f(x) - gamma v + f_ext(t)) / m_node, constrained components 0.
  void accel(double t, const T* x, const T* v, T* a) const;
  // First-order form: ydot = [v; a]; its Jacobian [[0, I], [d a/d x, -C]].
  void rhs(double t, const T* y, T* ydot) const override;
  void rhs_jac_vec(double t, const T* y, const T* w, T* out) const override;
  void rhs_jacobian_triplets(double t, const T* y, std::vector<Eigen::Triplet<double>>& trip) const override;
  // d a / d x applied to w (constrained rows 0).
  void accel_jac_vec(const T* x, const T* w, T* out) const;
  // d a / d x as a sparse matrix (ndof x ndof), constrained rows 0.
  void accel_jacobian(const T* x, Eigen::SparseMatrix<double>& J) const;
  // The same as triplets (duplicates to be summed), written over `trip`:
  // a buffer that keeps its capacity makes repeated calls allocation-free.
  void accel_jacobian_triplets(const T* x, std::vector<Eigen::Triplet<double>>& trip) const;
  // d a / d v is diagonal: -gamma / m_node on free components, 0 on held ones.
  double damping_rate(std::size_t dof) const;
  // 1 on free components, 0 on held ones.
  bool is_free(std::size_t dof) const;

  // External forces at t added to f (no-op when none active).
  void add_external_forces(double t, T* f) const;
  // Re-impose fixed/vertical constraints and rigid objects at time t.
  void project(double t, T* x, T* v) const;
  void project(double t, T* y) const override { project(t, y, y + ndof()); }
  // Apply velocity/position disturbance `idx` of forcing().impulses.
  void apply_impulse(std::size_t idx, T* x, T* v) const;
  void apply_impulse(std::size_t idx, T* y) const override { apply_impulse(idx, y, y + ndof()); }

  Energy energy(const T* x, const T* v) const;
  Energy energy(const T* y) const override { return energy(y, y + ndof()); }
  Momentum momentum(const T* x, const T* v) const;
  Momentum momentum(const T* y) const override { return momentum(y, y + ndof()); }

  // Views for output: only x is read, and y = [x; v] starts with x, so x or
  // y may be passed.
  void heights(const T* x, double* z) const override;
  void positions(const T* x, double* p3) const override;  // absolute (X + u), 3 per node
  // v itself (the state's velocity half): the rest grid X does not move, so
  // d (X + u) / dt = v; a height model's v is the vertical component.
  void velocities(double, const T* y, double* v3) const override { velocities_of(y + ndof(), v3); }
  void velocities_of(const T* v, double* v3) const;

  double node_mass(int k) const { return this->params_.m * mass_factor(k); }
  // The absorbing edges' extra damping rate at node k (models/water.hpp);
  // 0 without absorbing edges.
  double sponge_rate(std::size_t k) const { return sponge_.empty() ? 0.0 : sponge_[k]; }
  bool has_sponge() const { return !sponge_.empty(); }
  double mass_factor(int k) const { return mass_factor_.empty() ? 1.0 : mass_factor_[k]; }

 protected:
  using Model<T>::params_;
  using Model<T>::constraints_;
  using Model<T>::forcing_;
  std::size_t dof(int comp, int k) const { return static_cast<std::size_t>(comp) * this->nodes() + k; }
  // component c of node k is free?
  bool comp_free(int comp, int k) const;

  std::vector<double> mass_factor_;  // empty unless a half-cell edge exists (then per node)
  std::vector<double> sponge_;       // empty unless an edge is absorbing (then per node)
};

}  // namespace wavetank
