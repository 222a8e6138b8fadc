// The paper's spring-mass forces, clear reference implementation
// (reference_spring_forces; spring_forces hands off to the fast kernels of
// models/kernels/ where they cover the parameters, with equal values).
// One spring's force, stiffness and energy are the formulas of
// models/kernels/spring_formula.hpp, shared with the kernels (written once);
// here they are applied spring by spring, in for_each_spring's order, with
// the model's run-time choices (model.inv_sqrt, newton_iterations, stretch).
#include <cmath>
#include <limits>

#include "models/grid.hpp"
#include "models/lattice_dispersion.hpp"
#include "models/kernels/fast_forces.hpp"
#include "models/kernels/spring_formula.hpp"
#include "models/spring_mass.hpp"

namespace wavetank {

namespace {

using kernels::BondK;
using kernels::Bonds;

// coef = c (l - L) / l of one spring (force on a: coef r), 1/l and the
// stretch form as the model's keys say; rx, ry out (rz = dz)
template <class T>
T spring_coef(const ModelParams& p, const BondK<T>& K, T dx, T dy, T dz, T& rx, T& ry) {
  auto il = [&p](T l2) { return inv_sqrt(l2, p.inv_sqrt, p.newton_iterations); };
  if (p.paper_stretch) return kernels::bond_coef<kernels::Stretch::paper>(K, dx, dy, dz, rx, ry, il);
  return kernels::bond_coef<kernels::Stretch::stable>(K, dx, dy, dz, rx, ry, il);
}

// x_b - x_a of component c (n values a component) in double: the stiffness
// and the energy are formed in double
template <class T>
double diff(const T* x, std::size_t n, int c, const Spring& sp) {
  return double(x[c * n + sp.b]) - double(x[c * n + sp.a]);
}

}  // namespace

// ---------------------------------------------------------------- full model
template <class T>
SpringMassModel<T>::SpringMassModel(const Scene& scene) : SecondOrderModel<T>(scene) {}

template <class T>
void SpringMassModel<T>::spring_forces(const T* x, T* f) const {
  if (kernels::fast_supported(this->params_)) return kernels::fast_spring_forces(this->params_, x, f);
  reference_spring_forces(x, f);
}

template <class T>
void SpringMassModel<T>::reference_spring_forces(const T* x, T* f) const {
  const std::size_t n = this->nodes();
  const T *ux = x, *uy = x + n, *uz = x + 2 * n;
  T *fx = f, *fy = f + n, *fz = f + 2 * n;
  for (std::size_t d = 0; d < 3 * n; ++d) f[d] = T(0);
  const Bonds<T> fam(this->params_);  // the families' constants, once a pass
  for_each_spring(this->params_, [&](const Spring& sp) {
    const T dz = uz[sp.b] - uz[sp.a];
    T rx, ry;
    const T cf = spring_coef(this->params_, fam.of(sp), ux[sp.b] - ux[sp.a], uy[sp.b] - uy[sp.a], dz, rx, ry);
    const T gx = cf * rx, gy = cf * ry, gz = cf * dz;
    fx[sp.a] += gx; fy[sp.a] += gy; fz[sp.a] += gz;
    fx[sp.b] -= gx; fy[sp.b] -= gy; fz[sp.b] -= gz;
  });
}

template <class T>
void SpringMassModel<T>::spring_jac_vec(const T* x, const T* w, T* out) const {
  const std::size_t n = this->nodes();
  for (std::size_t d = 0; d < 3 * n; ++d) out[d] = T(0);
  const Bonds<double> fam(this->params_);
  for_each_spring(this->params_, [&](const Spring& sp) {
    double K[3][3];
    kernels::bond_stiffness(fam.of(sp), diff(x, n, 0, sp), diff(x, n, 1, sp), diff(x, n, 2, sp), K);
    double wr[3];
    for (int c = 0; c < 3; ++c) wr[c] = diff(w, n, c, sp);
    for (int c = 0; c < 3; ++c) {
      const double g = K[c][0] * wr[0] + K[c][1] * wr[1] + K[c][2] * wr[2];
      out[c * n + sp.a] += static_cast<T>(g);
      out[c * n + sp.b] -= static_cast<T>(g);
    }
  });
}

template <class T>
void SpringMassModel<T>::spring_jacobian(const T* x, std::vector<Eigen::Triplet<double>>& trip) const {
  const std::size_t n = this->nodes();
  const Bonds<double> fam(this->params_);
  for_each_spring(this->params_, [&](const Spring& sp) {
    double K[3][3];
    kernels::bond_stiffness(fam.of(sp), diff(x, n, 0, sp), diff(x, n, 1, sp), diff(x, n, 2, sp), K);
    // f_a = F(r), r = x_b - x_a: df_a/dx_b = K, df_a/dx_a = -K; f_b = -f_a.
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const int ra = static_cast<int>(r * n + sp.a), rb = static_cast<int>(r * n + sp.b);
        const int ca = static_cast<int>(c * n + sp.a), cb = static_cast<int>(c * n + sp.b);
        trip.emplace_back(ra, cb, K[r][c]);
        trip.emplace_back(ra, ca, -K[r][c]);
        trip.emplace_back(rb, ca, K[r][c]);
        trip.emplace_back(rb, cb, -K[r][c]);
      }
  });
}

template <class T>
double SpringMassModel<T>::potential_energy(const T* x) const {
  const std::size_t n = this->nodes();
  double e = 0;
  const Bonds<double> fam(this->params_);
  for_each_spring(this->params_, [&](const Spring& sp) {
    e += kernels::bond_energy(fam.of(sp), diff(x, n, 0, sp), diff(x, n, 1, sp), diff(x, n, 2, sp));
  });
  return e;
}

// -------------------------------------------------------------- height model
namespace {
// The height model is exact only when no node moves in the plane.
void require_all_in_plane_held(const Constraints& cons) {
  if (!cons.all_in_plane_held())
    throw SceneError("model.kind", "'height' needs every node vertical-only or fixed (add [[constraint]] kind = "
                                   "\"vertical\", shape = \"all\"); " +
                                       std::to_string(cons.free_count()) + " nodes are free");
}
}  // namespace

template <class T>
HeightModel<T>::HeightModel(const Scene& scene) : SecondOrderModel<T>(scene) {
  require_all_in_plane_held(this->constraints_);
}

template <class T>
void HeightModel<T>::spring_forces(const T* x, T* f) const {
  if (kernels::fast_supported(this->params_)) return kernels::fast_height_forces(this->params_, x, f);
  reference_spring_forces(x, f);
}

template <class T>
void HeightModel<T>::reference_spring_forces(const T* x, T* f) const {
  const std::size_t n = this->nodes();
  for (std::size_t d = 0; d < n; ++d) f[d] = T(0);
  const Bonds<T> fam(this->params_);
  for_each_spring(this->params_, [&](const Spring& sp) {
    const T dz = x[sp.b] - x[sp.a];
    T rx, ry;  // the full model's spring with d = (0, 0, dz)
    const T gz = spring_coef(this->params_, fam.of(sp), T(0), T(0), dz, rx, ry) * dz;
    f[sp.a] += gz;
    f[sp.b] -= gz;
  });
}

template <class T>
void HeightModel<T>::spring_jac_vec(const T* x, const T* w, T* out) const {
  for (std::size_t d = 0; d < this->nodes(); ++d) out[d] = T(0);
  const Bonds<double> fam(this->params_);
  for_each_spring(this->params_, [&](const Spring& sp) {
    double K[3][3];
    kernels::bond_stiffness(fam.of(sp), 0.0, 0.0, diff(x, 0, 0, sp), K);
    const double g = K[2][2] * diff(w, 0, 0, sp);
    out[sp.a] += static_cast<T>(g);
    out[sp.b] -= static_cast<T>(g);
  });
}

template <class T>
void HeightModel<T>::spring_jacobian(const T* x, std::vector<Eigen::Triplet<double>>& trip) const {
  const Bonds<double> fam(this->params_);
  for_each_spring(this->params_, [&](const Spring& sp) {
    double K[3][3];
    kernels::bond_stiffness(fam.of(sp), 0.0, 0.0, diff(x, 0, 0, sp), K);
    trip.emplace_back(sp.a, sp.b, K[2][2]);
    trip.emplace_back(sp.a, sp.a, -K[2][2]);
    trip.emplace_back(sp.b, sp.a, K[2][2]);
    trip.emplace_back(sp.b, sp.b, -K[2][2]);
  });
}

template <class T>
double HeightModel<T>::potential_energy(const T* x) const {
  double e = 0;
  const Bonds<double> fam(this->params_);
  for_each_spring(this->params_, [&](const Spring& sp) { e += kernels::bond_energy(fam.of(sp), 0.0, 0.0, diff(x, 0, 0, sp)); });
  return e;
}

template class SpringMassModel<float>;
template class SpringMassModel<double>;
template class HeightModel<float>;
template class HeightModel<double>;

// ------------------------------------------------------------ registry rows
namespace {

// The [model] keys of the spring-mass family (the paper's Table 1 defaults).
std::vector<Key<Scene>> spring_mass_keys() {
  using S = Scene;
  return {
      number_key<S>("m", [](S& s) -> double& { return s.params.m; }, 4.0, positive(),
                    "node mass m (paper Table 1)"),
      number_key<S>("c", [](S& s) -> double& { return s.params.c; }, 7.0, non_negative(),
                    "spring stiffness c (paper Table 1)"),
      number_key<S>("gamma", [](S& s) -> double& { return s.params.gamma; }, 0.05, non_negative(),
                    "damping gamma of the medium (paper Table 1)"),
      number_key<S>("s", [](S& s) -> double& { return s.params.s; }, 1.0, positive(),
                    "rest-length scale: rest length = s x grid geometry (1 = the paper; < 1 pre-tension)"),
      choice_key<S, InvSqrtKind>("inv_sqrt", [](S& s) -> InvSqrtKind& { return s.params.inv_sqrt; },
                                 {{"exact", InvSqrtKind::exact}, {"fast", InvSqrtKind::fast}}, "exact",
                                 "1/l: exact, or the paper's fast inverse square root (bit-trick seed + Newton)"),
      integer_key<S>("newton_iterations", [](S& s) -> int& { return s.params.newton_iterations; }, 1, closed(0, 4),
                     "Newton steps of the fast 1/l"),
      choice_key<S, bool>("stretch", [](S& s) -> bool& { return s.params.paper_stretch; },
                          {{"stable", false}, {"paper", true}}, "stable",
                          "stretch form: stable (no cancellation) or the paper's c (1 - L/l)"),
  };
}

ModelFeatures spring_mass_features() {
  ModelFeatures f;
  f.edges = {EdgeKind::fixed, EdgeKind::vertical, EdgeKind::periodic, EdgeKind::half_cell, EdgeKind::absorbing,
             EdgeKind::free};
  f.disturbances = {DisturbanceKind::velocity, DisturbanceKind::position, DisturbanceKind::force,
                     DisturbanceKind::noise};
  f.wavemakers = true;
  return f;
}

// The pre-tensioned lattice's linear vertical dispersion; no linear waves at s >= 1.
double spring_mass_omega(const Scene& sc, double kx, double ky) {
  if (sc.params.s >= 1) return std::numeric_limits<double>::quiet_NaN();
  return lattice_omega(sc.params, kx, ky);
}

// M x'' + C x' = f: every node's damping gamma over its mass m (half-cell edge
// nodes carry half of each, the same rate).
double spring_mass_damping(const Scene& sc) { return sc.params.gamma / sc.params.m; }

}  // namespace

ModelInfo spring_mass_model_info() {
  ModelInfo m = model_row<SpringMassModel>(
      "spring_mass", "the paper's grid: point masses, Hooke springs on cell sides and diagonals, 3-D motion");
  m.features = spring_mass_features();
  m.keys = spring_mass_keys();
  m.omega = spring_mass_omega;
  m.damping = spring_mass_damping;
  m.damping_key = "model.gamma";
  return m;
}

ModelInfo height_model_info() {
  ModelInfo m = model_row<HeightModel>(
      "height", "the spring-mass grid with every node vertical-only or fixed: heights only, equal to the full model");
  m.features = spring_mass_features();
  m.features.in_plane_disturbances = false;
  m.keys = spring_mass_keys();
  m.check = [](const Scene& s) { require_all_in_plane_held(Constraints(s.params, s)); };
  m.omega = spring_mass_omega;
  m.damping = spring_mass_damping;
  m.damping_key = "model.gamma";
  return m;
}

}  // namespace wavetank
