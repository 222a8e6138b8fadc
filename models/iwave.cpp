// iWave (models/iwave.hpp): the kernel convolution (clear and fast), the
// spectral operator through FFTW, energy, Jacobian, and the registry row.
#include "models/iwave.hpp"

#include <fftw3.h>
#include <omp.h>

#include <cmath>
#include <mutex>
#include <numbers>

namespace wavetank {

namespace {

std::mutex& fftw_planner_mutex() {  // FFTW's planner is not thread-safe
  static std::mutex mu;
  return mu;
}

template <class T>
struct Fftw;
template <>
struct Fftw<double> {
  using plan = fftw_plan;
  using cpx = fftw_complex;
  static cpx* alloc(std::size_t n) { return fftw_alloc_complex(n); }
  static void free(cpx* p) { fftw_free(p); }
  static plan r2c(int n0, int n1, double* in, cpx* out) { return fftw_plan_dft_r2c_2d(n0, n1, in, out, FFTW_ESTIMATE); }
  static plan c2r(int n0, int n1, cpx* in, double* out) { return fftw_plan_dft_c2r_2d(n0, n1, in, out, FFTW_ESTIMATE); }
  static void exec(plan p) { fftw_execute(p); }
  static void destroy(plan p) { fftw_destroy_plan(p); }
};
template <>
struct Fftw<float> {
  using plan = fftwf_plan;
  using cpx = fftwf_complex;
  static cpx* alloc(std::size_t n) { return fftwf_alloc_complex(n); }
  static void free(cpx* p) { fftwf_free(p); }
  static plan r2c(int n0, int n1, float* in, cpx* out) { return fftwf_plan_dft_r2c_2d(n0, n1, in, out, FFTW_ESTIMATE); }
  static plan c2r(int n0, int n1, cpx* in, float* out) { return fftwf_plan_dft_c2r_2d(n0, n1, in, out, FFTW_ESTIMATE); }
  static void exec(plan p) { fftwf_execute(p); }
  static void destroy(plan p) { fftwf_destroy_plan(p); }
};

IwaveOperator operator_of(const Scene& sc) {
  return model_text(sc, "operator") == "spectral" ? IwaveOperator::spectral : IwaveOperator::kernel;
}

// Index q of i + a along an axis of n nodes: wrapped when periodic, else
// false past the edge.
inline bool along(int i, int n, bool periodic, int& q) {
  if (i >= 0 && i < n) return q = i, true;
  if (!periodic) return false;
  q = ((i % n) + n) % n;
  return true;
}

}  // namespace

// The spectral operator's buffers, plans and symbol -g S(|k|) / (nx ny).
template <class T>
struct IwaveModel<T>::Fft {
  using F = Fftw<T>;
  int nx, ny, nc;
  AlignedVector<T> re;
  typename F::cpx* spec = nullptr;
  typename F::plan fwd{}, bwd{};
  std::vector<T> sym;
  Fft(const IwaveOperatorSpec& s, int nx_, int ny_) : nx(nx_), ny(ny_), nc(nx_ / 2 + 1) {
    re.assign(static_cast<std::size_t>(nx) * ny, T(0));
    const std::size_t ncx = static_cast<std::size_t>(ny) * nc;
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    spec = F::alloc(ncx);
    fwd = F::r2c(ny, nx, re.data(), spec);  // row-major ny x nx, x fastest
    bwd = F::c2r(ny, nx, spec, re.data());
    sym.resize(ncx);
    const double two_pi = 2 * std::numbers::pi, N = double(nx) * ny;
    for (int q = 0; q < ny; ++q)
      for (int p = 0; p < nc; ++p) {
        const double kx = two_pi * p / (nx * s.h), ky = two_pi * (q <= ny / 2 ? q : q - ny) / (ny * s.h);
        sym[static_cast<std::size_t>(q) * nc + p] = static_cast<T>(-s.g * iwave_symbol(s, std::hypot(kx, ky)) / N);
      }
  }
  ~Fft() {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    F::destroy(fwd);
    F::destroy(bwd);
    F::free(spec);
  }
  // f = -g L zm (zm already masked)
  void apply(const T* zm, T* f) {
    const std::size_t n = re.size();
    for (std::size_t k = 0; k < n; ++k) re[k] = zm[k];
    F::exec(fwd);
    for (std::size_t c = 0; c < sym.size(); ++c) {
      spec[c][0] *= sym[c];
      spec[c][1] *= sym[c];
    }
    F::exec(bwd);
    for (std::size_t k = 0; k < n; ++k) f[k] = re[k];
  }
};

template <class T>
IwaveModel<T>::IwaveModel(const Scene& scene)
    : SecondOrderModel<T>(height_field_scene(scene, model_number(scene, "alpha"), false)) {
  const IwaveOperatorSpec s = iwave_operator_spec(scene);
  op_ = operator_of(scene);
  g_ = s.g;
  const std::size_t n = this->nodes();
  mask_.assign(n, T(1));
  for (int k : this->constraints_.fixed_nodes()) mask_[static_cast<std::size_t>(k)] = T(0);
  const ModelParams& p = this->params_;
  if (op_ == IwaveOperator::spectral) {
    fft_ = std::make_unique<Fft>(s, p.nx, p.ny);
  } else {
    kernel_ = &iwave_kernel(s);
    P_ = s.P;
    taps_.resize(kernel_->G.size());
    for (std::size_t q = 0; q < taps_.size(); ++q) taps_[q] = static_cast<T>(-g_ * kernel_->scale * kernel_->G[q]);
    pad_.assign(static_cast<std::size_t>(p.nx + 2 * P_) * (p.ny + 2 * P_), T(0));
  }
  set_threads(0);
}

template <class T>
IwaveModel<T>::~IwaveModel() = default;

template <class T>
void IwaveModel<T>::set_threads(int threads) {
  threads_ = threads > 0 ? threads : (this->nodes() >= (std::size_t(1) << 16) ? omp_get_max_threads() : 1);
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
}

template <class T>
void IwaveModel<T>::reference_spring_forces(const T* x, T* f) const {
  const ModelParams& p = this->params_;
  const int nx = p.nx, ny = p.ny, P = P_, w = 2 * P + 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      T acc = T(0);
      for (int b = -P; b <= P; ++b) {
        int jj;
        if (!along(j + b, ny, p.periodic_y(), jj)) continue;
        for (int a = -P; a <= P; ++a) {
          int ii;
          if (!along(i + a, nx, p.periodic_x(), ii)) continue;
          const int q = jj * nx + ii;
          acc += taps_[static_cast<std::size_t>((b + P) * w + a + P)] * (x[q] * mask_[q]);
        }
      }
      f[j * nx + i] = acc;
    }
}

template <class T>
void IwaveModel<T>::fast_spring_forces(const T* x, T* f) const {
  const ModelParams& p = this->params_;
  const int nx = p.nx, ny = p.ny, P = P_, W = nx + 2 * P, H = ny + 2 * P, w = 2 * P + 1;
  T* pad = pad_.data();
  const T* mask = mask_.data();
  const T* taps = taps_.data();
  const bool px = p.periodic_x(), py = p.periodic_y();
#pragma omp parallel num_threads(threads_) if (threads_ > 1)
  {
    // M z into the padded rows: wrapped halo on periodic axes, else zeros
#pragma omp for schedule(static)
    for (int jj = 0; jj < H; ++jj) {
      T* row = pad + static_cast<std::size_t>(jj) * W;
      int j;
      if (!along(jj - P, ny, py, j)) {
        for (int ii = 0; ii < W; ++ii) row[ii] = T(0);
        continue;
      }
      const T* z = x + static_cast<std::size_t>(j) * nx;
      const T* m = mask + static_cast<std::size_t>(j) * nx;
#pragma omp simd
      for (int i = 0; i < nx; ++i) row[P + i] = z[i] * m[i];
      for (int a = 0; a < P; ++a) {
        int q;
        row[a] = along(a - P, nx, px, q) ? z[q] * m[q] : T(0);
        row[P + nx + a] = along(nx + a, nx, px, q) ? z[q] * m[q] : T(0);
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
}

template <class T>
void IwaveModel<T>::spring_jac_vec(const T*, const T* w, T* out) const {
  spring_forces(w, out);  // linear: the derivative is the operator itself
}

template <class T>
void IwaveModel<T>::spring_jacobian(const T*, std::vector<Eigen::Triplet<double>>& trip) const {
  const ModelParams& p = this->params_;
  const int nx = p.nx, ny = p.ny;
  if (op_ == IwaveOperator::spectral) {
    if (this->nodes() > 4096)
      throw SceneError("model.operator", "the spectral operator is dense: its Jacobian matrix is formed for grids of "
                                         "up to 4096 nodes; use an integrator without one, or operator = \"kernel\"");
    std::vector<T> e0(this->nodes(), T(0)), col(this->nodes());
    e0[0] = T(1);
    fft_->apply(e0.data(), col.data());  // column 0 of the circulant -g L
    for (int jb = 0; jb < ny; ++jb)
      for (int ib = 0; ib < nx; ++ib) {
        const int b = jb * nx + ib;
        if (mask_[b] == T(0)) continue;
        for (int ja = 0; ja < ny; ++ja)
          for (int ia = 0; ia < nx; ++ia)
            trip.emplace_back(ja * nx + ia, b, double(col[((ja - jb + ny) % ny) * nx + (ia - ib + nx) % nx]));
      }
    return;
  }
  const int P = P_, w = 2 * P + 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int b = -P; b <= P; ++b) {
        int jj;
        if (!along(j + b, ny, p.periodic_y(), jj)) continue;
        for (int a = -P; a <= P; ++a) {
          int ii;
          if (!along(i + a, nx, p.periodic_x(), ii) || mask_[jj * nx + ii] == T(0)) continue;
          trip.emplace_back(j * nx + i, jj * nx + ii, double(taps_[static_cast<std::size_t>((b + P) * w + a + P)]));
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

Options& opts(Scene& s) { return s.model_options; }

std::vector<Key<Scene>> iwave_keys() {
  using S = Scene;
  return {
      option_key<S>("operator", KeyType::choice, opts, std::string("kernel"), {},
                    "vertical derivative: kernel (Tessendorf's truncated convolution) or spectral (exact, FFTW; "
                    "periodic tanks)",
                    {"kernel", "spectral"}),
      option_key<S>("P", KeyType::integer, opts, 6LL, closed(1, 32),
                    "kernel half-width: (2P + 1)^2 taps (Tessendorf: 6)"),
      option_key<S>("kernel_sigma", KeyType::number, opts, 1.0, positive(),
                    "kernel smoothing: symbol x exp(-kernel_sigma (k h)^2) (Tessendorf: 1)"),
      option_key<S>("dispersion", KeyType::choice, opts, std::string("deep"), {},
                    "omega^2: deep (g k), finite_depth (g k tanh k d), capillary ((g k + sigma/rho k^3) tanh k d); "
                    "d = bathymetry.depth, sigma/rho = water.sigma_over_rho",
                    {"deep", "finite_depth", "capillary"}),
      option_key<S>("alpha", KeyType::number, opts, 0.0, non_negative(), "damping rate alpha of z_t (per time unit)"),
  };
}

double iwave_omega(const Scene& sc, double kx, double ky) {
  const IwaveOperatorSpec s = iwave_operator_spec(sc);
  const double S = operator_of(sc) == IwaveOperator::spectral ? iwave_symbol(s, std::hypot(kx, ky))
                                                              : kernel_symbol(iwave_kernel(s), s.h, kx, ky);
  return std::sqrt(s.g * S);  // NaN where the truncated kernel's symbol is negative
}

void iwave_check(const Scene& sc) {
  if (sc.bathymetry.kind != BathymetryKind::flat)
    throw SceneError("bathymetry.kind", "model 'iwave' has one depth (bathymetry.depth, in its dispersion): it cannot "
                                        "use a non-flat bathymetry (model.kind = \"wave_equation\" can)");
  if (operator_of(sc) != IwaveOperator::spectral) return;
  const char* sides[4] = {"west", "east", "south", "north"};
  for (int q = 0; q < 4; ++q)
    if (sc.params.edges[static_cast<std::size_t>(q)] != EdgeKind::periodic)
      throw SceneError(std::string("boundary.") + sides[q], "model 'iwave' with model.operator = \"spectral\" needs a "
                                                            "periodic tank (every edge periodic); use operator = "
                                                            "\"kernel\" for walls");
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
  ModelInfo m;
  m.name = "iwave";
  m.summary = "Tessendorf's iWave z_tt + alpha z_t = -g sqrt(-lap) z: truncated kernel or exact spectral operator; "
              "deep, finite-depth or gravity-capillary dispersion";
  m.features.edges = {EdgeKind::fixed, EdgeKind::periodic, EdgeKind::absorbing};
  m.features.disturbances = {DisturbanceKind::velocity, DisturbanceKind::position, DisturbanceKind::force};
  m.features.in_plane_disturbances = false;
  m.features.bathymetry = true;  // flat only, with its depth: iwave_check refuses the others by name
  m.features.wavemakers = true;
  m.keys = iwave_keys();
  m.check = iwave_check;
  m.omega = iwave_omega;
  m.make_double = [](const Scene& s) { return std::unique_ptr<Model<double>>(new IwaveModel<double>(s)); };
  m.make_float = [](const Scene& s) { return std::unique_ptr<Model<float>>(new IwaveModel<float>(s)); };
  return m;
}

}  // namespace wavetank
