// The paper's step fused into one pass over the state (paper, "explicit
// Euler", which updates v first: symplectic Euler):
//   a = (f(x) - gamma v) / m;  v += a dt;  x += v dt;  held components 0
// Row j's springs are formed from the old rows j and j+1 (sweep.hpp), then
// row j is updated in place; fixed and vertical-only nodes (edges, islands,
// walls) are re-imposed inside the pass, as project() would after the step.
// Grids without wrapped or half-cell edges and rows of at most half a block
// run the flat-block pass of flat_block.hpp (blocks of whole rows, one SIMD
// loop per spring family per block); the others the per-row sweep.
// One step reads and writes x and v once (2 x 2 x ndof values), with a few
// rows of buffers in cache. OpenMP splits the rows into one chunk per thread
// (two barriers per step). The result equals, as values, the generic path
// (Model::accel with the clear forces, v += a dt, x += v dt, project()).
// Not covered (supports() says why): models other than spring_mass and
// height, rigid objects and force disturbances
// (time-dependent f_ext); use the generic SymplecticEuler there.
#pragma once
#include <memory>
#include <string>

#include "models/second_order_model.hpp"

namespace wavetank::kernels {

// exact: the reference's operations (equal results). approximate: float
// full model with exact 1/l only -- rsqrt/rcp + one Newton step and FMAs
// (approx_simd.hpp; each spring coefficient within approx_coef_rel_err() of
// the exact one; flat grids at least 2 SIMD widths wide run the single-pass
// loop of approx_step.hpp). estimate: as approximate but the hardware
// estimates without the Newton steps (relative error < approx_estimate_rel_err(),
// 2^-14 with AVX-512): the modern form of the paper's fast inverse square
// root, with its hidden pre-tension (at most c e0 a spring with the paper's
// stretch); narrow grids run approximate instead. Anything else (double, the
// height model, fast 1/l models, no AVX2) runs the exact arithmetic.
enum class Arithmetic { exact, approximate, estimate };

template <class T>
class FusedSymplecticEuler {
 public:
  FusedSymplecticEuler();
  ~FusedSymplecticEuler();
  FusedSymplecticEuler(FusedSymplecticEuler&&) noexcept;
  FusedSymplecticEuler& operator=(FusedSymplecticEuler&&) noexcept;

  static bool supports(const SecondOrderModel<T>& model, std::string* why = nullptr);
  // Binds the model's parameters and constraints (the model may go away
  // afterwards). threads <= 0: OpenMP's maximum for >= 2^16 nodes, else 1.
  // Throws std::invalid_argument when !supports(model).
  void init(const SecondOrderModel<T>& model, int threads = 0, Arithmetic arith = Arithmetic::exact);
  void set_threads(int threads);
  // Benchmark variant: the per-row sweep (sweep.hpp) even where the
  // flat-block pass (flat_block.hpp) applies. Same results.
  void set_row_sweep(bool on);
  int threads() const { return threads_; }
  // nsteps steps of size dt; x and v are the model's ndof-long blocks.
  void step(T* x, T* v, double dt, int nsteps) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  int threads_ = 1;
};

}  // namespace wavetank::kernels
