// iWave (Tessendorf 2004, "Interactive Water Surfaces") as a height field:
//   z_tt + alpha z_t = -g L z,
// L the vertical-derivative operator of models/iwave_operator.hpp, either
//   kernel    Tessendorf's truncated (2P+1)^2 convolution; periodic axes
//             wrap, walls mirror the surface (iWave's own ghost cells: the
//             even extension through the edge nodes for half_cell, half a
//             cell beyond them for vertical), past a fixed or absorbing edge
//             the surface counts as zero (as in his code); or
//   spectral  the exact symbol S(k) through FFTW in the tank's basis
//             (models/iwave_spectral.hpp: Fourier along periodic axes,
//             DCT-I between half_cell walls, DCT-II between vertical ones).
// A half-cell edge node carries half a cell (a corner a quarter), as on the
// lattice: the forces are f = -g W L M z, W those area factors, which the
// base divides out again (W L is symmetric; L alone is not there).
// Obstacles and islands by iWave's masking: the fixed nodes' heights count
// as zero in every evaluation (the operator sees M z, M the 0/1 mask), and
// the base holds them (a = 0). Node mass 1 (W on half-cell edges): the
// energy sum_k W_k z_t,k^2 / 2 + (g / 2) (M z).W L (M z) is conserved by the
// undamped model (W L is symmetric: L restricted to even extensions).
#pragma once
#include <memory>

#include "models/aligned.hpp"
#include "models/iwave_operator.hpp"
#include "models/iwave_spectral.hpp"
#include "models/registry.hpp"
#include "models/second_order_model.hpp"

namespace wavetank {

enum class IwaveOperator { kernel, spectral };

template <class T>
class IwaveModel final : public SecondOrderModel<T> {
 public:
  explicit IwaveModel(const Scene& scene);
  ~IwaveModel() override;
  IwaveModel(const IwaveModel&) = delete;
  IwaveModel& operator=(const IwaveModel&) = delete;
  std::string name() const override { return "iwave"; }
  int components() const override { return 1; }
  // kernel: the fast convolution (or the clear one after set_fast(false));
  // spectral: FFTW. Not re-entrant: one evaluation at a time per model
  // (scratch buffers and plans are the model's).
  void spring_forces(const T* x, T* f) const override;
  void reference_spring_forces(const T* x, T* f) const;  // kernel: node by node, tap by tap
  void fast_spring_forces(const T* x, T* f) const;       // kernel: padded rows as vector loops
  void spring_jac_vec(const T* x, const T* w, T* out) const override;
  // kernel: (2P+1)^2 entries a row; spectral: dense (grids up to 4096 nodes).
  void spring_jacobian(const T* x, std::vector<Eigen::Triplet<double>>& trip) const override;
  double potential_energy(const T* x) const override;

  IwaveOperator op() const { return op_; }
  const IwaveKernel& kernel() const { return *kernel_; }
  // Threads of the fast pass (<= 0: OpenMP's maximum from kThreadedNodes
  // nodes, else 1). Below that one thread: a parallel region's fork and
  // barriers cost more than the pass (BM_Iwave<T>/N/1/2 against /N/1/1: two
  // threads lose at 50^2 and 128^2, gain from about 256^2 on the 2-core machine).
  static constexpr std::size_t kThreadedNodes = std::size_t(1) << 16;
  void set_threads(int threads);
  void set_fast(bool on) { fast_ = on; }

 private:
  void spectral_forces(const T* x, T* f) const;
  void weigh(T* f) const;  // f *= W (nothing without half-cell edges)
  IwaveOperator op_ = IwaveOperator::kernel;
  double g_ = 0;
  const IwaveKernel* kernel_ = nullptr;
  AlignedVector<T> taps_;  // -g K(a, b) = -g scale G(a, b), as G is laid out
  AlignedVector<T> mask_;  // 1, or 0 on fixed nodes
  AlignedVector<T> weight_;  // W: empty, or 1, 1/2 on half-cell edges, 1/4 at their corners
  int P_ = 0, threads_ = 1;
  bool fast_ = true;
  mutable AlignedVector<T> pad_;  // (nx + 2P) x (ny + 2P): M z with its halo
  std::unique_ptr<IwaveSpectral<T>> fft_;
};

IwaveOperatorSpec iwave_operator_spec(const Scene& scene);
ModelInfo iwave_model_info();

}  // namespace wavetank
