// The paper's spring-mass forces, clear reference implementation
// (reference_spring_forces; spring_forces hands off to the fast kernels of
// models/kernels/ where they cover the parameters, with equal values).
// Spring a->b, rest bond D (in the plane), displacement difference d = u_b - u_a,
// r = D + d, l = |r|, rest length L = s |D|. Force on a (Hooke, eq. 1):
//   f_a = c (l - L) r / l,     f_b = -f_a,
// with the stretch formed without cancellation (physics.md s.5):
//   l - L = (2 D.d + |d|^2) / (l + |D|) + (1 - s) |D|.
// The paper's own rewrite c (1 - L/l) r is available (params.paper_stretch).
// Stiffness of one spring: d f_a / d r = c [ (1 - L/l) I + (L/l) e e^T ], e = r / l.
#include <cmath>
#include <limits>

#include "models/grid.hpp"
#include "models/lattice_dispersion.hpp"
#include "models/kernels/fast_forces.hpp"
#include "models/spring_mass.hpp"

namespace wavetank {

namespace {

template <class T>
struct Bond {
  T rx, ry, rz;  // r = D + d
  T coef;        // c * factor * (l - L) / l
};

template <class T>
inline Bond<T> bond_force(const ModelParams& p, const Spring& sp, T dx, T dy, T dz) {
  const T Dx = static_cast<T>(sp.dx), Dy = static_cast<T>(sp.dy);
  const T Dn = static_cast<T>(std::sqrt(sp.dx * sp.dx + sp.dy * sp.dy));
  const T c = static_cast<T>(p.c * sp.factor);
  Bond<T> b{Dx + dx, Dy + dy, dz, T(0)};
  const T l2 = b.rx * b.rx + b.ry * b.ry + b.rz * b.rz;
  const T il = inv_sqrt(l2, p.inv_sqrt, p.newton_iterations);
  if (p.paper_stretch) {
    b.coef = c * (T(1) - static_cast<T>(p.s) * Dn * il);
  } else {
    const T l = l2 * il;
    const T stretch = (T(2) * (Dx * dx + Dy * dy) + (dx * dx + dy * dy + dz * dz)) / (l + Dn) +
                      static_cast<T>(1.0 - p.s) * Dn;
    b.coef = c * stretch * il;
  }
  return b;
}

// exact stiffness block K = c [ (1 - L/l) I + (L/l) e e^T ] in double
inline void bond_stiffness(const ModelParams& p, const Spring& sp, double dx, double dy, double dz, double K[3][3]) {
  const double r[3] = {sp.dx + dx, sp.dy + dy, dz};
  const double l = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double Dn = std::sqrt(sp.dx * sp.dx + sp.dy * sp.dy);
  const double L = p.s * Dn;
  const double c = p.c * sp.factor;
  const double stretch = (2 * (sp.dx * dx + sp.dy * dy) + (dx * dx + dy * dy + dz * dz)) / (l + Dn) + (1 - p.s) * Dn;
  const double a = c * stretch / l, b = c * L / (l * l * l);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) K[i][j] = (i == j ? a : 0.0) + b * r[i] * r[j];
}

inline double bond_energy(const ModelParams& p, const Spring& sp, double dx, double dy, double dz) {
  const double r[3] = {sp.dx + dx, sp.dy + dy, dz};
  const double l = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double Dn = std::sqrt(sp.dx * sp.dx + sp.dy * sp.dy);
  const double stretch = (2 * (sp.dx * dx + sp.dy * dy) + (dx * dx + dy * dy + dz * dz)) / (l + Dn) + (1 - p.s) * Dn;
  return 0.5 * p.c * sp.factor * stretch * stretch;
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
  for_each_spring(this->params_, [&](const Spring& sp) {
    const auto b = bond_force<T>(this->params_, sp, ux[sp.b] - ux[sp.a], uy[sp.b] - uy[sp.a], uz[sp.b] - uz[sp.a]);
    const T gx = b.coef * b.rx, gy = b.coef * b.ry, gz = b.coef * b.rz;
    fx[sp.a] += gx; fy[sp.a] += gy; fz[sp.a] += gz;
    fx[sp.b] -= gx; fy[sp.b] -= gy; fz[sp.b] -= gz;
  });
}

template <class T>
void SpringMassModel<T>::spring_jac_vec(const T* x, const T* w, T* out) const {
  const std::size_t n = this->nodes();
  for (std::size_t d = 0; d < 3 * n; ++d) out[d] = T(0);
  for_each_spring(this->params_, [&](const Spring& sp) {
    double K[3][3];
    bond_stiffness(this->params_, sp, double(x[sp.b]) - double(x[sp.a]), double(x[n + sp.b]) - double(x[n + sp.a]),
                   double(x[2 * n + sp.b]) - double(x[2 * n + sp.a]), K);
    double wr[3];
    for (int c = 0; c < 3; ++c) wr[c] = double(w[c * n + sp.b]) - double(w[c * n + sp.a]);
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
  for_each_spring(this->params_, [&](const Spring& sp) {
    double K[3][3];
    bond_stiffness(this->params_, sp, double(x[sp.b]) - double(x[sp.a]), double(x[n + sp.b]) - double(x[n + sp.a]),
                   double(x[2 * n + sp.b]) - double(x[2 * n + sp.a]), K);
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
  for_each_spring(this->params_, [&](const Spring& sp) {
    e += bond_energy(this->params_, sp, double(x[sp.b]) - double(x[sp.a]), double(x[n + sp.b]) - double(x[n + sp.a]),
                     double(x[2 * n + sp.b]) - double(x[2 * n + sp.a]));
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
  for_each_spring(this->params_, [&](const Spring& sp) {
    const auto b = bond_force<T>(this->params_, sp, T(0), T(0), x[sp.b] - x[sp.a]);
    const T gz = b.coef * b.rz;
    f[sp.a] += gz;
    f[sp.b] -= gz;
  });
}

template <class T>
void HeightModel<T>::spring_jac_vec(const T* x, const T* w, T* out) const {
  const std::size_t n = this->nodes();
  for (std::size_t d = 0; d < n; ++d) out[d] = T(0);
  for_each_spring(this->params_, [&](const Spring& sp) {
    double K[3][3];
    bond_stiffness(this->params_, sp, 0.0, 0.0, double(x[sp.b]) - double(x[sp.a]), K);
    const double g = K[2][2] * (double(w[sp.b]) - double(w[sp.a]));
    out[sp.a] += static_cast<T>(g);
    out[sp.b] -= static_cast<T>(g);
  });
}

template <class T>
void HeightModel<T>::spring_jacobian(const T* x, std::vector<Eigen::Triplet<double>>& trip) const {
  for_each_spring(this->params_, [&](const Spring& sp) {
    double K[3][3];
    bond_stiffness(this->params_, sp, 0.0, 0.0, double(x[sp.b]) - double(x[sp.a]), K);
    trip.emplace_back(sp.a, sp.b, K[2][2]);
    trip.emplace_back(sp.a, sp.a, -K[2][2]);
    trip.emplace_back(sp.b, sp.a, K[2][2]);
    trip.emplace_back(sp.b, sp.b, -K[2][2]);
  });
}

template <class T>
double HeightModel<T>::potential_energy(const T* x) const {
  double e = 0;
  for_each_spring(this->params_,
                  [&](const Spring& sp) { e += bond_energy(this->params_, sp, 0.0, 0.0, double(x[sp.b]) - double(x[sp.a])); });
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
  f.edges = {EdgeKind::fixed, EdgeKind::vertical, EdgeKind::periodic, EdgeKind::half_cell, EdgeKind::absorbing};
  f.disturbances = {DisturbanceKind::velocity, DisturbanceKind::position, DisturbanceKind::force};
  f.wavemakers = true;
  return f;
}

// The pre-tensioned lattice's linear vertical dispersion; no linear waves at s >= 1.
double spring_mass_omega(const Scene& sc, double kx, double ky) {
  if (sc.params.s >= 1) return std::numeric_limits<double>::quiet_NaN();
  return lattice_omega(sc.params, kx, ky);
}

}  // namespace

ModelInfo spring_mass_model_info() {
  ModelInfo m;
  m.name = "spring_mass";
  m.summary = "the paper's grid: point masses, Hooke springs on cell sides and diagonals, 3-D motion";
  m.features = spring_mass_features();
  m.keys = spring_mass_keys();
  m.omega = spring_mass_omega;
  m.make_double = [](const Scene& s) { return std::unique_ptr<Model<double>>(new SpringMassModel<double>(s)); };
  m.make_float = [](const Scene& s) { return std::unique_ptr<Model<float>>(new SpringMassModel<float>(s)); };
  return m;
}

ModelInfo height_model_info() {
  ModelInfo m;
  m.name = "height";
  m.summary = "the spring-mass grid with every node vertical-only or fixed: heights only, equal to the full model";
  m.features = spring_mass_features();
  m.features.in_plane_disturbances = false;
  m.keys = spring_mass_keys();
  m.check = [](const Scene& s) { require_all_in_plane_held(Constraints(s.params, s)); };
  m.omega = spring_mass_omega;
  m.make_double = [](const Scene& s) { return std::unique_ptr<Model<double>>(new HeightModel<double>(s)); };
  m.make_float = [](const Scene& s) { return std::unique_ptr<Model<float>>(new HeightModel<float>(s)); };
  return m;
}

}  // namespace wavetank
