// The nonlinear shallow-water equations on the scene's depth field, as a
// first-order model (docs/theory.md s.12):
//   d_t h + div(h u) = 0,   d_t (h u) + div(h u u + g h^2 / 2 I) = -g h grad b,
// bottom b = -depth (models/water.hpp depth_field), surface eta = h + b.
// Finite volumes: node (i, j) is the centre of a cell of side grid.h; MUSCL
// reconstruction of eta, h and the velocities with a TVD limiter (minmod or
// MC; first_order: none), the hydrostatic reconstruction of Audusse et al.
// (2004) at every face with an HLL or Rusanov flux: well-balanced (a lake at
// rest, also around dry land, stays at rest to round-off) and
// positivity-preserving: a forward-Euler step keeps h >= 0 when
//   dt * max|s| * (1 / dx + 1 / dy) <= 1/2,
// s the faces' wave-speed estimates (|u| + 2 sqrt(g h) at most), hence so
// do the SSP Runge-Kutta methods (ssp_rk2, ssp_rk3) under the same dt.
//
// State y = [eta(n), h u(n), h v(n)]: the zero state is the still water
// level (the driver starts from y = 0; project() lifts eta to the bottom
// over dry land). heights() records the surface elevation max(eta, b).
// Edges: vertical (a reflecting wall at the cell faces, half a cell beyond
// the edge nodes), half_cell (the wall through the edge nodes, as on the
// lattice: an edge cell is half a cell wide, a corner a quarter, so the
// same face fluxes change it twice as fast; its wall face carries no mass,
// so the positivity bound above holds unchanged), periodic, absorbing
// (a wall behind the scene's sponge, which relaxes eta to the still level and
// the momentum to 0); a [[wavemaker]] edge is a ghost cell carrying the
// prescribed eta and the linear shallow-water velocity eta sqrt(g / d).
// A wall region ([[constraint]] kind = "wall") is cells outside the fluid:
// each face between one of them and a fluid cell is a reflecting wall like
// a vertical edge's (the fluid cell's mirror state beyond it), and the wall
// cells themselves never change.
#pragma once
#include <array>

#include "models/registry.hpp"
#include "models/shallow_water_flux.hpp"

namespace wavetank {

template <class T>
class ShallowWaterModel final : public Model<T> {
 public:
  explicit ShallowWaterModel(const Scene& scene);
  std::string name() const override { return "shallow_water"; }
  std::size_t state_size() const override { return 3 * this->nodes(); }

  // rhs: the fast pass (models/shallow_water_fast.cpp), structure of
  // arrays, branch-free faces vectorised along each row (the x faces) and
  // across it (the y faces of a row, all columns at once), on OpenMP threads
  // over blocks of rows from kThreadedNodes cells on (threads_for);
  // fast_rhs(threads) forces the thread count (the bench's crossover rows).
  // reference_rhs: the clear scalar line sweeps on one thread. Both give
  // the same values bit for bit (tests/models/shallow_water_fast_test.cpp).
  // A scene with wall cells ([[constraint]] kind = "wall") runs the clear
  // sweeps in both: the fast rows have no wall faces.
  void rhs(double t, const T* y, T* ydot) const override;
  void fast_rhs(double t, const T* y, T* ydot, int threads) const;
  void reference_rhs(double t, const T* y, T* ydot) const;
  // Below kThreadedNodes cells one thread, without a parallel region: its
  // fork and barrier cost more than the pass (BM_SweRhs<T>/N/2/2 against
  // /N/2/1: two threads lose at 50^2 and 128^2, break even about 256^2 and
  // gain from 512^2 on the loaded 2-core machine).
  static constexpr std::size_t kThreadedNodes = 256 * 256;
  static int threads_for(std::size_t nodes);
  // The scheme is not differentiable (limiters, max(0, .)): both Jacobians
  // are central finite differences of rhs, the triplets by colouring cells
  // 5 apart (a cell's rhs reads cells up to 2 away along x and y).
  void rhs_jac_vec(double t, const T* y, const T* w, T* out) const override;
  void rhs_jacobian_triplets(double t, const T* y, std::vector<Eigen::Triplet<double>>& trip) const override;

  void project(double t, T* y) const override;
  void apply_impulse(std::size_t idx, T* y) const override;

  // kinetic h |u|^2 / 2, potential g (eta^2 - max(b, 0)^2) / 2 (0 at rest),
  // per unit density, summed over cell areas (half cells on half-cell edges)
  Energy energy(const T* y) const override;
  // linear: (sum h u, sum h v, 0) dA; angular z: sum (x h v - y h u) dA
  Momentum momentum(const T* y) const override;
  void heights(const T* y, double* z) const override;
  void positions(const T* y, double* p3) const override;
  // The cells do not move: (0, 0, d eta / dt) where wet (from rhs), 0 over dry
  // land, where the recorded surface is the bottom. Not the flow velocity
  // (h u / h, h v / h).
  void velocities(double t, const T* y, double* v3) const override;

  double depth(const T* y, std::size_t k) const;  // max(eta - b, 0)
  double bottom(std::size_t k) const { return b_[k]; }
  double mass(const T* y) const;                  // sum h dA
  // The largest face wave-speed bound |u| + 2 sqrt(g h) over the cells, for
  // the CFL condition above.
  double max_signal_speed(const T* y) const;

 private:
  enum class End { wall, periodic, ghost };
  struct Line;
  void sweeps(double t, const T* y, T* ydot) const;
  void sweep(double t, const T* y, T* ydot, bool along_x, int line) const;
  void ghost(double t, int side, int q, T& eta, T& h, T& un, T& ut) const;
  struct FastRows;  // one thread's rows of the fast pass
  End end_of(int side) const;

  double g_ = 0, tol_ = 0;
  swe::Limiter limiter_ = swe::Limiter::minmod;
  swe::Flux flux_ = swe::Flux::hll;
  std::vector<double> b_, still_, sponge_;
  std::vector<double> area_;  // cell area / h^2: 1, 1/2 on a half-cell edge, 1/4 at a corner of two; 0 in a wall
  std::vector<std::uint8_t> wall_;  // 1: a cell of a [[constraint]] kind = "wall" region (empty: none)
  std::array<int, 4> wavemaker_of_{-1, -1, -1, -1};  // by Side: index into wavemakers_
  std::vector<T> bt_, stillt_, sponget_;  // b_, still_, sponge_ in T, for the fast pass
};

ModelInfo shallow_water_model_info();

}  // namespace wavetank
