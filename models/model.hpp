// The model seam: physics behind a state buffer y. A model is immutable after
// construction; the state lives outside it (the model/data split), in one
// contiguous buffer that the integrators (own, SUNDIALS, GSL) wrap without
// copying:
//   y' = F(t, y)
// Second-order models (the spring-mass grid, height fields) store
// y = [x; v] and derive from SecondOrderModel (models/second_order_model.hpp),
// which adds the mechanical structure M x'' + C x' = f(x) + f_ext(t) that the
// split integrators (symplectic Euler, Verlet, the implicit velocity solvers)
// need. First-order models (shallow water: h, hu, hv) implement F directly;
// `second_order()` is null for them and the registry refuses split methods.
//
// A model is one file plus one row of the model registry (models/registry.hpp):
// its name, the scene features it supports, its [model] keys, its factory.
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
#include "models/water.hpp"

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
class SecondOrderModel;

template <class T>
class Model {
 public:
  explicit Model(const Scene& scene);
  virtual ~Model() = default;

  virtual std::string name() const = 0;
  // The grid (nx, ny, h, edges) and the spring-mass parameters of the scene.
  const ModelParams& params() const { return params_; }
  const Constraints& constraints() const { return constraints_; }
  const Forcing& forcing() const { return forcing_; }
  std::size_t nodes() const { return static_cast<std::size_t>(params_.nodes()); }

  // ---- state layout
  virtual std::size_t state_size() const = 0;
  // The mechanical view (y = [x; v]) or nullptr for a first-order model.
  virtual const SecondOrderModel<T>* second_order() const { return nullptr; }

  // ---- dynamics
  virtual void rhs(double t, const T* y, T* ydot) const = 0;
  // (d F / d y) w, exact where the model has an exact derivative.
  virtual void rhs_jac_vec(double t, const T* y, const T* w, T* out) const = 0;
  // d F / d y as (row, col, value) triplets (duplicates to be summed), written
  // over `trip`: a buffer that keeps its capacity makes repeated calls
  // allocation-free.
  virtual void rhs_jacobian_triplets(double t, const T* y, std::vector<Eigen::Triplet<double>>& trip) const = 0;

  // ---- events (the driver calls these at the scene's event times)
  // Re-imposes held nodes and rigid objects on a state at time t.
  virtual void project(double t, T* y) const = 0;
  // Whether project() can change what rhs() already keeps: moving
  // constraints (rigid objects, wave makers), imposed by the driver every
  // time.constraint_dt.
  bool has_objects() const { return !constraints_.objects().empty() || !wavemakers_.empty(); }
  const std::vector<Wavemaker>& wavemakers() const { return wavemakers_; }
  // Applies velocity/position disturbance `idx` of forcing().impulses.
  virtual void apply_impulse(std::size_t idx, T* y) const = 0;

  // ---- observables (double, node-major, rows j then columns i)
  virtual Energy energy(const T* y) const = 0;
  virtual Momentum momentum(const T* y) const = 0;
  virtual void heights(const T* y, double* z) const = 0;
  virtual void positions(const T* y, double* p3) const = 0;  // absolute, 3 per node
  // Vertex normals from the four neighbours (paper Fig. 7): cross product of
  // the central differences of positions(), one-sided at edges, wrapped when
  // periodic.
  virtual void normals(const T* y, double* n3) const;
  // The nodes' velocities, d positions() / dt (3 per node), of the state y at
  // time t: what record.velocity writes beside the heights.
  virtual void velocities(double t, const T* y, double* v3) const = 0;

 protected:
  ModelParams params_;
  Constraints constraints_;
  Forcing forcing_;
  std::vector<Wavemaker> wavemakers_;  // built with the model's own dispersion relation
};

// The normals above from absolute positions alone (3 per node, rows j then
// columns i), for surfaces read back from a result (mesh, export, render):
// the same formula, so a result's normals equal the run's Model::normals.
void grid_normals(const ModelParams& params, const double* p3, double* n3);

// Builds the scene's model (scene.model, a registry name); throws SceneError
// when the scene asks for something the model cannot do.
template <class T>
std::unique_ptr<Model<T>> make_model(const Scene& scene);

// The same, for callers that need the mechanical view; throws SceneError
// naming model.kind when the scene's model is first-order.
template <class T>
std::unique_ptr<SecondOrderModel<T>> make_second_order_model(const Scene& scene);

}  // namespace wavetank
