// Stability of the paper's scheme (docs/theory.md). Per linear mode of
// frequency omega, symplectic Euler with explicit damping (beta = gamma dt/m,
// theta = omega dt) is stable iff 0 <= beta < 2 and theta^2 < 4 - 2 beta; so
//   dt_max = (-g + sqrt(g^2 + 4 omega^2)) / omega^2,   g = gamma / m,
// with omega the LARGEST frequency of the full (in-plane included) operator.
#pragma once
#include <vector>
#include <Eigen/SparseCore>
#include <cmath>

#include "models/second_order_model.hpp"

namespace wavetank {

// -d a / d x at the rest state, restricted to the free components (where it
// is symmetric for uniform mass) and symmetrised, (A + A^T) / 2: the operator
// whose largest eigenvalue is omega_max^2, for every solver of it. With x
// (displacements, ndof values): the same of the lattice linearised about that
// state instead of rest (how far a moving state's stiffness has drifted from
// the bound's).
Eigen::SparseMatrix<double> rest_operator(const SecondOrderModel<double>& m, const double* x = nullptr);

// omega_max^2 by a dense symmetric eigen-solve of rest_operator (at rest, or
// about x): exact to round-off, small grids only (experiments/stability/
// omega_max.hpp: Lanczos for large ones).
double omega_max_squared(const SecondOrderModel<double>& m, const double* x = nullptr);

// The top eigenvector of rest_operator (the mode omega_max belongs to) as a
// full-length displacement vector (zero on the held components), norm 1; its
// eigenvalue in *omega2 when given. Dense: small grids only.
std::vector<double> top_rest_mode(const SecondOrderModel<double>& m, double* omega2 = nullptr);

inline double symplectic_euler_dt_bound(double omega2, double gamma_over_m) {
  const double g = gamma_over_m;
  if (omega2 <= 0) return g > 0 ? 2.0 / g : INFINITY;  // only the damping limit beta < 2
  return (-g + std::sqrt(g * g + 4 * omega2)) / omega2;
}

}  // namespace wavetank
