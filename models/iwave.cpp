// iWave (models/iwave.hpp): the kernel convolution (clear and fast), the
// spectral operator through FFTW, energy, Jacobian, and the registry row.
#include "models/iwave.hpp"

#include "models/grid.hpp"

#include <omp.h>

#include <cmath>
#include <numbers>

namespace wavetank {

namespace {

IwaveOperator operator_of(const Scene& sc) {
  return model_text(sc, "operator") == "spectral" ? IwaveOperator::spectral : IwaveOperator::kernel;
}

// The edges of one axis of n nodes.
struct AxisEdges {
  int n;
  EdgeKind lo, hi;
};
AxisEdges x_axis(const ModelParams& p) { return {p.nx, p.edge(Side::west), p.edge(Side::east)}; }
AxisEdges y_axis(const ModelParams& p) { return {p.ny, p.edge(Side::south), p.edge(Side::north)}; }

// Index q of the node whose height the surface has at index i of an axis:
// i itself inside, wrapped on a periodic axis, mirrored by a wall (the even
// extension: through the edge node for half_cell, half a cell beyond it for
// vertical, again at the far wall when the kernel is wider than the tank),
// and false past any other edge (the surface counts as zero, as in
// Tessendorf's code). A mirror leaves i at most its distance past the wall
// minus n - 1 past the other one (n >= 3 on a grid), so the loop ends.
inline bool along(int i, const AxisEdges& e, int& q) {
  const int n = e.n;
  for (;;) {
    if (i >= 0 && i < n) return q = i, true;
    const EdgeKind k = i < 0 ? e.lo : e.hi;
    if (k == EdgeKind::periodic) return q = ((i % n) + n) % n, true;
    if (k == EdgeKind::half_cell) i = i < 0 ? -i : 2 * (n - 1) - i;
    else if (k == EdgeKind::vertical) i = i < 0 ? -1 - i : 2 * n - 1 - i;
    else return false;
  }
}

}  // namespace

template <class T>
IwaveModel<T>::IwaveModel(const Scene& scene)
    : SecondOrderModel<T>(height_field_scene(scene, model_number(scene, "alpha"), false)) {
  const IwaveOperatorSpec s = iwave_operator_spec(scene);
  op_ = operator_of(scene);
  g_ = s.g;
  const std::size_t n = this->nodes();
  mask_.assign(n, T(1));
  for (int k : this->constraints_.fixed_nodes()) mask_[static_cast<std::size_t>(k)] = T(0);
  // a wave maker's edge is held too, but it is water whose height is given:
  // masked, the operator would never see it and no wave would enter
  for (const auto& w : this->wavemakers())
    for (int k : w.nodes()) mask_[static_cast<std::size_t>(k)] = T(1);
  const ModelParams& p = this->params_;
  if (op_ == IwaveOperator::spectral) {
    fft_ = std::make_unique<IwaveSpectral<T>>(s, p);
  } else {
    kernel_ = &iwave_kernel(s);
    P_ = s.P;
    taps_.resize(kernel_->G.size());
    for (std::size_t q = 0; q < taps_.size(); ++q) taps_[q] = static_cast<T>(-g_ * kernel_->scale * kernel_->G[q]);
    pad_.assign(static_cast<std::size_t>(p.nx + 2 * P_) * (p.ny + 2 * P_), T(0));
  }
  if (has_half_cell(p)) {  // f = W (-g L M z): the base divides by the same W
    weight_.resize(n);
    for (int j = 0; j < p.ny; ++j)
      for (int i = 0; i < p.nx; ++i) weight_[static_cast<std::size_t>(j * p.nx + i)] = T(wavetank::mass_factor(p, i, j));
  }
  set_threads(0);
}

template <class T>
IwaveModel<T>::~IwaveModel() = default;

template <class T>
void IwaveModel<T>::set_threads(int threads) {
  threads_ = threads > 0 ? threads : (this->nodes() >= kThreadedNodes ? omp_get_max_threads() : 1);
}

template <class T>
void IwaveModel<T>::spring_forces(const T* x, T* f) const {
  if (op_ == IwaveOperator::spectral) spectral_forces(x, f);
  else if (fast_) fast_spring_forces(x, f);
  else reference_spring_forces(x, f);
}

template <class T>
void IwaveModel<T>::spectral_forces(const T* x, T* f) const {
  const std::size_t n = this->nodes();
  for (std::size_t k = 0; k < n; ++k) f[k] = x[k] * mask_[k];  // M z, then -g L (M z) in place
  fft_->apply(f, f);
  weigh(f);
}

template <class T>
void IwaveModel<T>::weigh(T* f) const {
  if (weight_.empty()) return;
  for (std::size_t k = 0; k < weight_.size(); ++k) f[k] *= weight_[k];
}

template <class T>
void IwaveModel<T>::reference_spring_forces(const T* x, T* f) const {
  const ModelParams& p = this->params_;
  const int nx = p.nx, ny = p.ny, P = P_, w = 2 * P + 1;
  const AxisEdges ex = x_axis(p), ey = y_axis(p);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      T acc = T(0);
      for (int b = -P; b <= P; ++b) {
        int jj;
        if (!along(j + b, ey, jj)) continue;
        for (int a = -P; a <= P; ++a) {
          int ii;
          if (!along(i + a, ex, ii)) continue;
          const int q = jj * nx + ii;
          acc += taps_[static_cast<std::size_t>((b + P) * w + a + P)] * (x[q] * mask_[q]);
        }
      }
      f[j * nx + i] = acc;
    }
  weigh(f);
}

template <class T>
void IwaveModel<T>::fast_spring_forces(const T* x, T* f) const {
  const ModelParams& p = this->params_;
  const int nx = p.nx, ny = p.ny, P = P_, W = nx + 2 * P, H = ny + 2 * P, w = 2 * P + 1;
  T* pad = pad_.data();
  const T* mask = mask_.data();
  const T* taps = taps_.data();
  const AxisEdges ex = x_axis(p), ey = y_axis(p);
#pragma omp parallel num_threads(threads_) if (threads_ > 1)
  {
    // M z into the padded rows: the halo wrapped on periodic axes, mirrored
    // by walls, else zeros
#pragma omp for schedule(static)
    for (int jj = 0; jj < H; ++jj) {
      T* row = pad + static_cast<std::size_t>(jj) * W;
      int j;
      if (!along(jj - P, ey, j)) {
        for (int ii = 0; ii < W; ++ii) row[ii] = T(0);
        continue;
      }
      const T* z = x + static_cast<std::size_t>(j) * nx;
      const T* m = mask + static_cast<std::size_t>(j) * nx;
#pragma omp simd
      for (int i = 0; i < nx; ++i) row[P + i] = z[i] * m[i];
      for (int a = 0; a < P; ++a) {
        int q;
        row[a] = along(a - P, ex, q) ? z[q] * m[q] : T(0);
        row[P + nx + a] = along(nx + a, ex, q) ? z[q] * m[q] : T(0);
      }
    }
    // f = sum of taps: G(a, b) = G(-a, b) = G(a, -b), so each tap (a, b),
    // a, b >= 0, multiplies the sum of its (up to) four mirror images
#pragma omp for schedule(static)
    for (int j = 0; j < ny; ++j) {
      T* fr = f + static_cast<std::size_t>(j) * nx;
      for (int b = 0; b <= P; ++b) {
        const T* A = pad + static_cast<std::size_t>(j + P + b) * W + P;
        const T* B = pad + static_cast<std::size_t>(j + P - b) * W + P;
        for (int a = 0; a <= P; ++a) {
          const T t = taps[static_cast<std::size_t>((b + P) * w + a + P)];
          if (a == 0 && b == 0) {
#pragma omp simd
            for (int i = 0; i < nx; ++i) fr[i] = t * A[i];
          } else if (b == 0) {
#pragma omp simd
            for (int i = 0; i < nx; ++i) fr[i] += t * (A[i - a] + A[i + a]);
          } else if (a == 0) {
#pragma omp simd
            for (int i = 0; i < nx; ++i) fr[i] += t * (A[i] + B[i]);
          } else {
#pragma omp simd
            for (int i = 0; i < nx; ++i) fr[i] += t * ((A[i - a] + A[i + a]) + (B[i - a] + B[i + a]));
          }
        }
      }
    }
  }
  weigh(f);
}

template <class T>
void IwaveModel<T>::spring_jac_vec(const T*, const T* w, T* out) const {
  spring_forces(w, out);  // linear: the derivative is the operator itself
}

template <class T>
void IwaveModel<T>::spring_jacobian(const T*, std::vector<Eigen::Triplet<double>>& trip) const {
  const ModelParams& p = this->params_;
  const int nx = p.nx, ny = p.ny;
  auto wt = [&](int row) { return weight_.empty() ? 1.0 : double(weight_[static_cast<std::size_t>(row)]); };
  if (op_ == IwaveOperator::spectral) {
    if (this->nodes() > 4096)
      throw SceneError("model.operator", "the spectral operator is dense: its Jacobian matrix is formed for grids of "
                                         "up to 4096 nodes; use an integrator without one, or operator = \"kernel\"");
    const std::size_t n = this->nodes();
    std::vector<T> e(n, T(0)), col(n);
    if (fft_->circulant()) {
      e[0] = T(1);
      fft_->apply(e.data(), col.data());  // column 0 of the circulant -g L
    }
    for (int jb = 0; jb < ny; ++jb)
      for (int ib = 0; ib < nx; ++ib) {
        const int b = jb * nx + ib;
        if (mask_[b] == T(0)) continue;
        if (fft_->circulant()) {
          for (int ja = 0; ja < ny; ++ja)
            for (int ia = 0; ia < nx; ++ia)
              trip.emplace_back(ja * nx + ia, b, double(col[((ja - jb + ny) % ny) * nx + (ia - ib + nx) % nx]));
          continue;
        }
        e[static_cast<std::size_t>(b)] = T(1);  // walls: column b of -g L, one transform each
        fft_->apply(e.data(), col.data());
        e[static_cast<std::size_t>(b)] = T(0);
        for (std::size_t a = 0; a < n; ++a) trip.emplace_back(static_cast<int>(a), b, wt(static_cast<int>(a)) * col[a]);
      }
    return;
  }
  const int P = P_, w = 2 * P + 1;
  const AxisEdges ex = x_axis(p), ey = y_axis(p);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int b = -P; b <= P; ++b) {
        int jj;
        if (!along(j + b, ey, jj)) continue;
        for (int a = -P; a <= P; ++a) {
          int ii;
          if (!along(i + a, ex, ii) || mask_[jj * nx + ii] == T(0)) continue;
          // a mirrored tap may land on a node another tap reaches: the
          // triplets of one entry add up
          trip.emplace_back(j * nx + i, jj * nx + ii,
                            wt(j * nx + i) * double(taps_[static_cast<std::size_t>((b + P) * w + a + P)]));
        }
      }
}

template <class T>
double IwaveModel<T>::potential_energy(const T* x) const {
  AlignedVector<T> f(this->nodes());
  spring_forces(x, f.data());
  double e = 0;  // (g / 2) (M z).L (M z) = -(1/2) (M z).f
  for (std::size_t k = 0; k < f.size(); ++k) e -= 0.5 * double(x[k] * mask_[k]) * double(f[k]);
  return e;
}

template class IwaveModel<float>;
template class IwaveModel<double>;

// ------------------------------------------------------------ registry row
namespace {

void iwave_check(const Scene& sc) {
  if (sc.bathymetry.kind != BathymetryKind::flat)
    throw SceneError("bathymetry.kind", "model 'iwave' has one depth (bathymetry.depth, in its dispersion): it cannot "
                                        "use a non-flat bathymetry (model.kind = \"wave_equation\" can)");
  if (operator_of(sc) != IwaveOperator::spectral) return;
  // a basis per axis (models/iwave_spectral.hpp): both ends periodic, or
  // the same reflecting wall at both
  const char* sides[4] = {"west", "east", "south", "north"};
  const auto& e = sc.params.edges;
  for (std::size_t ax = 0; ax < 2; ++ax) {
    IwaveAxis basis;
    if (iwave_axis(e[2 * ax], e[2 * ax + 1], basis)) continue;
    const bool lo_ok = e[2 * ax] == EdgeKind::periodic || e[2 * ax] == EdgeKind::half_cell ||
                       e[2 * ax] == EdgeKind::vertical;
    throw SceneError(std::string("boundary.") + sides[lo_ok ? 2 * ax + 1 : 2 * ax],
                     "model 'iwave' with model.operator = \"spectral\" needs each axis periodic or walled by one "
                     "kind of wall at both ends (half_cell or vertical: a cosine basis); use operator = \"kernel\" "
                     "for fixed, absorbing or mixed edges");
  }
}

double iwave_omega(const Scene& sc, double kx, double ky) {
  const IwaveOperatorSpec s = iwave_operator_spec(sc);
  const double S = operator_of(sc) == IwaveOperator::spectral ? iwave_symbol(s, std::hypot(kx, ky))
                                                              : kernel_symbol(iwave_kernel(s), s.h, kx, ky);
  return std::sqrt(s.g * S);  // NaN where the truncated kernel's symbol is negative
}

}  // namespace

IwaveOperatorSpec iwave_operator_spec(const Scene& sc) {
  IwaveOperatorSpec s;
  const std::string d = model_text(sc, "dispersion");
  s.dispersion = d == "finite_depth" ? IwaveDispersion::finite_depth
                 : d == "capillary"  ? IwaveDispersion::capillary
                                     : IwaveDispersion::deep;
  s.g = sc.water.g;
  s.depth = sc.bathymetry.depth;
  s.sigma_over_rho = sc.water.sigma_over_rho;
  s.h = sc.params.h;
  s.kernel_sigma = model_number(sc, "kernel_sigma");
  s.P = static_cast<int>(model_integer(sc, "P"));
  return s;
}

ModelInfo iwave_model_info() {
  ModelInfo m = model_row<IwaveModel>(
      "iwave",
      "Tessendorf's iWave z_tt + alpha z_t = -g sqrt(-lap) z: truncated kernel or exact spectral operator; "
      "deep, finite-depth or gravity-capillary dispersion");
  m.features = height_field_features();  // bathymetry: flat only, with its depth (iwave_check)
  m.keys = {
      model_key("operator", KeyType::choice, std::string("kernel"), {},
                "vertical derivative: kernel (Tessendorf's truncated convolution) or spectral (exact, FFTW; "
                "each axis periodic, half_cell or vertical at both ends)",
                {"kernel", "spectral"}),
      model_key("P", KeyType::integer, 6LL, closed(1, 32),
                "kernel half-width: (2P + 1)^2 taps (Tessendorf: 6)"),
      model_key("kernel_sigma", KeyType::number, 1.0, positive(),
                "kernel smoothing: symbol x exp(-kernel_sigma (k h)^2) (Tessendorf: 1)"),
      model_key("dispersion", KeyType::choice, std::string("deep"), {},
                "omega^2: deep (g k), finite_depth (g k tanh k d), capillary ((g k + sigma/rho k^3) tanh k d); "
                "d = bathymetry.depth, sigma/rho = water.sigma_over_rho",
                {"deep", "finite_depth", "capillary"}),
      model_key("alpha", KeyType::number, 0.0, non_negative(), "damping rate alpha of z_t (per time unit)"),
  };
  m.check = iwave_check;
  m.omega = iwave_omega;
  m.damping = [](const Scene& s) { return model_number(s, "alpha"); };  // z_tt + alpha z_t
  m.damping_key = "model.alpha";
  return m;
}

}  // namespace wavetank
