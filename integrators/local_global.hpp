// Local-global solver of fast mass-spring systems / projective dynamics
// (Liu, Bargteil, O'Brien & Kavan 2013; Bouaziz et al. 2014) on the
// spring-mass model. Backward Euler with the damping implicit is the
// minimiser of
//   (1 / (2 h^2)) |x - x~|^2_{M'} + sum_s (k_s / 2) (|r_s| - L_s)^2,
//   M' = M + h gamma (per node), x~ = x^n + h M'^-1 M v^n + h^2 M'^-1 f_ext,
// (r_s = D_s + u_b - u_a, L_s = s |D_s|, k_s = c f_s), and
// (|r| - L)^2 = min over |d| = L of |r - d|^2. Alternating over x and the
// auxiliary d_s:
//   local   d_s = L_s r_s / |r_s|                     (each spring apart)
//   global  (M' + h^2 Lap) u = M' x~ + h^2 sum_s k_s B_s (d_s - D_s)
// with Lap = sum_s k_s A_s A_s^T the spring Laplacian, the same for every
// component, and (B_s e)_b = e, (B_s e)_a = -e. The global matrix depends
// only on h, the springs and the held components, so it is factorised
// (sparse Cholesky, Eigen SimplicialLLT) once per step size and reused by
// every iteration and step: stats().jac_evals counts the factorisations
// (two step sizes are kept: the driver's dt and a shortened last step).
// Each iteration does not increase the objective (block coordinate descent
// on a function bounded below), and at a fixed point the gradient
// Lap u - sum B_s (d_s - D_s) is exactly -f(u): the limit (iterations ->
// infinity) is the backward Euler step exactly. With a fixed number of
// iterations and h -> 0 the first one is already an explicit kick at x~,
// so the method is first order at any iteration count.
// Held components are rows of the identity (their value kept); a free
// component next to a held one moves h^2 k u_held to the right-hand side.
// Options: integrator.iterations.
#pragma once
#include <Eigen/SparseCholesky>
#include <memory>
#include <vector>

#include "integrators/fixed_step.hpp"

namespace wavetank {

struct LocalGlobalDefaults {
  static constexpr long long iterations = 10;
};

class LocalGlobal final : public FixedStepIntegrator<double> {
 public:
  std::string name() const override { return "local_global"; }
  LocalGlobal();
  ~LocalGlobal() override;

 protected:
  void allocate() override;
  bool step(double h) override;

 private:
  struct Link {
    int a, b;
    double Dx, Dy, L, k;
  };
  struct Factor;  // one factorised global matrix
  Factor* factor_for(double h);

  int iterations_ = 1, nc_ = 3;
  std::size_t n_ = 0;
  std::vector<Link> springs_;
  std::vector<bool> free_;
  std::vector<double> mass_, rate_;
  std::vector<std::unique_ptr<Factor>> cache_;  // at most two step sizes
  Eigen::VectorXd rhs_, u_, base_;
  AlignedVector<double> x0_, fext_;
};

}  // namespace wavetank
