// The linear wave equation as a height field (the game-water / OpenTissue
// class of surface models), in physical units:
//   z_tt = div(c^2 grad z) - gamma z_t,     c^2 = g d(x, y)  or given,
// which is c^2 lap z for a constant c (docs/theory.md s.10). Space: the
// grid's bonds (models/grid.hpp) with weights c_ab^2 w / h^2, w = 1 on cell
// sides (the 5-point Laplacian) or 2/3 on sides and 1/6 on diagonals (the
// 9-point isotropic Laplacian), c_ab^2 = g (d_a + d_b) / 2 on a bond (dry
// bonds, d <= 0, carry nothing). Node mass 1, so the forces are the
// accelerations and the energy is
//   E = sum_k z_t,k^2 / 2 + sum_bonds W_ab (z_b - z_a)^2 / 2
// (1/h^2 times the wave equation's energy integral). Every edge kind, the
// sponge, bathymetry and wave makers; fixed nodes are held at zero; a wall
// region ([[constraint]] kind = "wall") is a reflecting no-flux obstacle: the
// bonds into it are cut (the mirror condition, docs/theory.md s.16).
#pragma once
#include "models/aligned.hpp"
#include "models/registry.hpp"
#include "models/second_order_model.hpp"

namespace wavetank {

enum class Laplacian { five_point, nine_point };

template <class T>
class WaveEquationModel final : public SecondOrderModel<T> {
 public:
  explicit WaveEquationModel(const Scene& scene);
  std::string name() const override { return "wave_equation"; }
  int components() const override { return 1; }
  // The fast pass (the interior as vector loops over uniform weights or the
  // bond weight arrays; threads for large grids; the edge ring from a table)
  // or, when set_fast(false), the clear one; equal within rounding.
  void spring_forces(const T* x, T* f) const override;
  // The clear implementation: bond by bond, added to both ends.
  void reference_spring_forces(const T* x, T* f) const;
  void fast_spring_forces(const T* x, T* f) const;
  void spring_jac_vec(const T* x, const T* w, T* out) const override;
  void spring_jacobian(const T* x, std::vector<Eigen::Triplet<double>>& trip) const override;
  double potential_energy(const T* x) const override;

  // Threads of the fast pass (<= 0: OpenMP's maximum from kThreadedNodes
  // nodes, else 1). Below that one thread: a parallel region's fork and
  // barrier cost more than the few nanoseconds a node of this pass takes
  // (BM_WaveEquation<T>/N/1/bar/2 against /N/1/bar/1: two threads lose at
  // 50^2 .. 512^2 on the loaded 2-core machine, gain at 1024^2).
  static constexpr std::size_t kThreadedNodes = std::size_t(1) << 19;
  void set_threads(int threads);
  void set_fast(bool on) { fast_ = on; }
  bool uniform_interior() const { return uniform_; }

 private:
  struct Bond {
    int a, b;
    double w;
  };
  // A node of the edge ring with its eight bond directions resolved once
  // (neighbour wrapped on a periodic axis; weight 0, neighbour itself, where
  // there is no bond).
  struct RingNode {
    int k;
    int nb[8];
    T w[8];
  };
  void build_ring();
  std::vector<Bond> bonds_;
  std::vector<RingNode> ring_;
  // The weight of the bond from node k to its east, north, north-east and
  // north-west neighbour (0 where there is none).
  AlignedVector<T> we_, wn_, wne_, wnw_;
  bool uniform_ = false;  // every bond of an interior node has the side / diagonal weight below
  T side_ = T(0), diag_ = T(0);
  int threads_ = 1;
  bool fast_ = true;
};

ModelInfo wave_equation_model_info();

}  // namespace wavetank
