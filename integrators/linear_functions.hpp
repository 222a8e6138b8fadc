// Matrix functions of the model's linear operator at rest, for the
// trigonometric method (integrators/trigonometric.hpp):
//   L = -d a / d x at x = 0  (held rows and columns removed),
// the pre-tensioned lattice's linear operator. At rest every bond lies in
// the plane, so L has no coupling between vertical and in-plane components:
// it is block diagonal, L = diag(L_xy, L_z), and M L is symmetric positive
// semi-definite (M the node masses). For s = 1 (the paper) L_z = 0: the
// springs have no linear vertical stiffness, every vertical function is its
// value at z = 0 and the vertical motion is left entirely to the nonlinear
// remainder.
// f(h^2 (L - shift)) w is applied for the entire functions of
// trigonometric.hpp (cos, sinc and the filters, all functions of z = xi^2):
//   transform block  the vertical components, where the edges allow it
//                    (periodic -> DFT, fixed -> DST-I, half_cell -> DCT-I; no
//                    island): the modal basis of reference/modal_basis.hpp,
//                    per mode f(h^2 (lambda_m - shift)), exact at any h; its
//                    eigenvalues are checked against L on a random field at
//                    start (a mismatch falls back to the Krylov block);
//   Krylov block     every other free component: Lanczos in the M inner
//                    product with full reorthogonalisation, f(L) w ~=
//                    |w|_M Q_m f(T_m) e_1, dimension m grown until the
//                    results of two checks (every 4 steps) differ by less
//                    than krylov_tol (relative) or the subspace is
//                    invariant (then exact); more than krylov_max steps is a
//                    failure that names the key.
#pragma once
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

#include "models/second_order_model.hpp"

namespace wavetank {

// The scalar functions of z = xi^2 (entire: z < 0 gives cosh/sinh).
enum class TrigFn { cos, sinc, xi_sin, phi, psi, psi0, psi1 };
// Filter pairs (psi, phi) of Gautschi-type methods; see trigonometric.hpp.
enum class TrigFilter { hochbruck_lubich, gautschi, garcia_archilla, hairer_lubich, deuflhard };
double trig_fn(TrigFn f, TrigFilter filter, double z);

class LinearFunctions {
 public:
  LinearFunctions();
  ~LinearFunctions();
  // krylov_only: the Krylov block for every component (tests, experiments).
  void init(const SecondOrderModel<double>& model, TrigFilter filter, bool krylov_only, double krylov_tol,
            int krylov_max);
  // z = h^2 (lambda - shift) from now on.
  void set_step(double h, double shift);
  struct Request {
    TrigFn f;
    double* out;
  };
  // out = f(h^2 (L - shift)) w on every component (0 on held ones), for each
  // request; false when the Krylov block did not converge (message()).
  bool apply(const double* w, std::initializer_list<Request> req);
  // out = L w
  void apply_L(const double* w, double* out) const;
  const std::string& message() const { return msg_; }
  std::string route() const;
  long matvecs() const { return matvecs_; }
  long krylov_steps() const { return kry_steps_; }

 private:
  struct Transform;  // the vertical block through a modal basis
  bool krylov(const double* w, std::initializer_list<Request> req);

  const SecondOrderModel<double>* model_ = nullptr;
  TrigFilter filter_ = TrigFilter::hochbruck_lubich;
  std::size_t nd_ = 0;
  Eigen::SparseMatrix<double, Eigen::RowMajor> L_;
  std::vector<double> mass_;
  std::vector<char> in_krylov_;  // free components not in the transform block
  std::unique_ptr<Transform> tr_;
  double h_ = 0, shift_ = 0, tol_ = 1e-12;
  int kmax_ = 200;
  std::vector<Eigen::VectorXd> Q_;
  Eigen::VectorXd u_, w_;
  std::vector<double> alpha_, beta_;
  std::string msg_, route_;
  long matvecs_ = 0, kry_steps_ = 0;
};

}  // namespace wavetank
