// The model seam: physics behind a state buffer. A model is immutable after
// construction; the state (x, v) lives outside it (the model/data split).
//   m_k x''_k + gamma x'_k = f_k(x) + f_ext_k(t)          (paper, eq. of motion)
// x are DISPLACEMENTS from the flat rest grid, stored structure-of-arrays by
// component: full model x = [ux(n) uy(n) uz(n)], height model x = [uz(n)].
// A first-order integrator sees y = [x; v] (2 ndof), y' = [v; a(t, x, v)].
// Constrained components have a = 0; project() re-imposes constraints and
// rigid objects on a state.
#pragma once
#include <Eigen/SparseCore>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "models/constraints.hpp"
#include "models/forcing.hpp"
#include "models/params.hpp"
#include "models/scene.hpp"

namespace wavetank {

struct Energy {
  double kinetic = 0;
  double potential = 0;
  double total() const { return kinetic + potential; }
};

struct Momentum {
  std::array<double, 3> linear{0, 0, 0};
  std::array<double, 3> angular{0, 0, 0};  // about the origin, of absolute positions
};

template <class T>
class Model {
 public:
  Model(const Scene& scene);
  virtual ~Model() = default;

  virtual std::string name() const = 0;
  virtual int components() const = 0;  // 3 = full, 1 = height only
  std::size_t nodes() const { return static_cast<std::size_t>(params_.nodes()); }
  std::size_t ndof() const { return nodes() * static_cast<std::size_t>(components()); }
  std::size_t state_size() const { return 2 * ndof(); }

  const ModelParams& params() const { return params_; }
  const Constraints& constraints() const { return constraints_; }
  const Forcing& forcing() const { return forcing_; }

  // Conservative spring forces f(x): no damping, no f_ext, no constraints.
  virtual void spring_forces(const T* x, T* f) const = 0;
  // out = (d f / d x) w (exact derivative of the exact-1/l model).
  virtual void spring_jac_vec(const T* x, const T* w, T* out) const = 0;
  // Triplets of d f / d x.
  virtual void spring_jacobian(const T* x, std::vector<Eigen::Triplet<double>>& trip) const = 0;
  virtual double potential_energy(const T* x) const = 0;

  // a = (f(x) - gamma v + f_ext(t)) / m_node, constrained components 0.
  void accel(double t, const T* x, const T* v, T* a) const;
  // First-order form: ydot = [v; a].
  void rhs(double t, const T* y, T* ydot) const;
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
  // Whether project() can change anything that accel() does not already keep:
  // true when objects exist (fixed-step integrators project every step anyway).
  bool has_objects() const { return !constraints_.objects().empty(); }
  // Apply velocity/position disturbance `idx` of forcing().impulses.
  void apply_impulse(std::size_t idx, T* x, T* v) const;

  Energy energy(const T* x, const T* v) const;
  Momentum momentum(const T* x, const T* v) const;

  // Views for output (double, node-major, rows j then columns i).
  void heights(const T* x, double* z) const;
  void positions(const T* x, double* p3) const;  // absolute (X + u), 3 per node
  // Vertex normals from the four neighbours (paper Fig. 7): cross product of
  // the central differences, one-sided at edges, wrapped when periodic.
  void normals(const T* x, double* n3) const;

  double node_mass(int k) const { return params_.m * mass_factor(k); }
  double mass_factor(int k) const { return mass_factor_.empty() ? 1.0 : mass_factor_[k]; }

 protected:
  std::size_t dof(int comp, int k) const { return static_cast<std::size_t>(comp) * nodes() + k; }
  // component c of node k is free?
  bool comp_free(int comp, int k) const;

  ModelParams params_;
  Constraints constraints_;
  Forcing forcing_;
  std::vector<double> mass_factor_;  // empty unless a half-cell edge exists (then per node)
};

// The paper's full 3-D spring-mass grid.
template <class T>
class SpringMassModel final : public Model<T> {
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
class HeightModel final : public Model<T> {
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

// Builds the model the scene names (throws SceneError when it cannot).
template <class T>
std::unique_ptr<Model<T>> make_model(const Scene& scene);

}  // namespace wavetank
