// iWave's spectral operator (models/iwave_spectral.hpp): the FFTW plans, the
// symbol table in each axis basis, and apply().
#include "models/iwave_spectral.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "models/aligned.hpp"
#include "models/fftw_api.hpp"

namespace wavetank {

namespace {

// The length of the periodic (even-extended) axis each basis transforms.
double logical_length(IwaveAxis a, int n) {
  return a == IwaveAxis::periodic ? n : a == IwaveAxis::node_wall ? 2.0 * (n - 1) : 2.0 * n;
}
fftw_r2r_kind forward_kind(IwaveAxis a) {
  return a == IwaveAxis::periodic ? FFTW_R2HC : a == IwaveAxis::node_wall ? FFTW_REDFT00 : FFTW_REDFT10;
}
fftw_r2r_kind backward_kind(IwaveAxis a) {
  return a == IwaveAxis::periodic ? FFTW_HC2R : a == IwaveAxis::node_wall ? FFTW_REDFT00 : FFTW_REDFT01;
}

}  // namespace

bool iwave_axis(EdgeKind lo, EdgeKind hi, IwaveAxis& axis) {
  if (lo != hi) return false;
  switch (lo) {
    case EdgeKind::periodic: axis = IwaveAxis::periodic; return true;
    case EdgeKind::half_cell: axis = IwaveAxis::node_wall; return true;
    case EdgeKind::vertical: axis = IwaveAxis::face_wall; return true;
    default: return false;
  }
}

double iwave_axis_k(IwaveAxis axis, int n, double h, int p) {
  // R2HC index p holds frequency p (p <= n / 2) or n - p (the sine part)
  if (axis == IwaveAxis::periodic) return 2 * std::numbers::pi * std::min(p, n - p) / (n * h);
  return std::numbers::pi * p / (0.5 * logical_length(axis, n) * h);
}

// The buffers, plans and symbol -g S(|k|) / (Nx Ny) of one basis: the
// complex half-spectrum of r2c when every axis is periodic, else the real
// r2r coefficients in place.
template <class T>
struct IwaveSpectral<T>::Plans {
  using F = fftw::Api<T>;
  AlignedVector<T> re;
  typename F::complex* spec = nullptr;
  typename F::plan fwd{}, bwd{};
  std::vector<T> sym;
};

template <class T>
IwaveSpectral<T>::IwaveSpectral(const IwaveOperatorSpec& s, const ModelParams& p) : plans_(std::make_unique<Plans>()) {
  using F = fftw::Api<T>;
  const int nx = p.nx, ny = p.ny;
  IwaveAxis ax = IwaveAxis::periodic, ay = IwaveAxis::periodic;
  iwave_axis(p.edge(Side::west), p.edge(Side::east), ax);
  iwave_axis(p.edge(Side::south), p.edge(Side::north), ay);
  circulant_ = ax == IwaveAxis::periodic && ay == IwaveAxis::periodic;
  Plans& P = *plans_;
  P.re.assign(static_cast<std::size_t>(nx) * ny, T(0));
  const double N = logical_length(ax, nx) * logical_length(ay, ny);
  auto symbol = [&](double kx, double ky) { return static_cast<T>(-s.g * iwave_symbol(s, std::hypot(kx, ky)) / N); };
  std::lock_guard<std::mutex> lock(fftw::planner_mutex());
  if (circulant_) {
    const int nc = nx / 2 + 1;
    const std::size_t ncx = static_cast<std::size_t>(ny) * nc;
    P.spec = static_cast<typename F::complex*>(F::alloc(sizeof(typename F::complex) * ncx));
    P.fwd = F::r2c_2d(ny, nx, P.re.data(), P.spec);  // row-major ny x nx, x fastest
    P.bwd = F::c2r_2d(ny, nx, P.spec, P.re.data());
    P.sym.resize(ncx);
    for (int q = 0; q < ny; ++q)
      for (int pp = 0; pp < nc; ++pp)
        P.sym[static_cast<std::size_t>(q) * nc + pp] =
            symbol(iwave_axis_k(ax, nx, s.h, pp), iwave_axis_k(ay, ny, s.h, q));
    return;
  }
  // R2HC along a periodic axis times a cosine transform along a walled one:
  // the symbol is real and even in each k, so it multiplies the cosine and
  // the sine part of a frequency alike
  P.fwd = F::r2r_2d(ny, nx, P.re.data(), forward_kind(ay), forward_kind(ax));
  P.bwd = F::r2r_2d(ny, nx, P.re.data(), backward_kind(ay), backward_kind(ax));
  P.sym.resize(P.re.size());
  for (int q = 0; q < ny; ++q)
    for (int pp = 0; pp < nx; ++pp)
      P.sym[static_cast<std::size_t>(q) * nx + pp] = symbol(iwave_axis_k(ax, nx, s.h, pp), iwave_axis_k(ay, ny, s.h, q));
}

template <class T>
IwaveSpectral<T>::~IwaveSpectral() {
  using F = fftw::Api<T>;
  std::lock_guard<std::mutex> lock(fftw::planner_mutex());
  F::destroy(plans_->fwd);
  F::destroy(plans_->bwd);
  if (plans_->spec) F::free(plans_->spec);
}

template <class T>
void IwaveSpectral<T>::apply(const T* zm, T* f) {
  using F = fftw::Api<T>;
  Plans& P = *plans_;
  const std::size_t n = P.re.size();
  for (std::size_t k = 0; k < n; ++k) P.re[k] = zm[k];
  F::execute(P.fwd);
  if (circulant_) {
    for (std::size_t c = 0; c < P.sym.size(); ++c) {
      P.spec[c][0] *= P.sym[c];
      P.spec[c][1] *= P.sym[c];
    }
  } else {
    for (std::size_t c = 0; c < n; ++c) P.re[c] *= P.sym[c];
  }
  F::execute(P.bwd);
  for (std::size_t k = 0; k < n; ++k) f[k] = P.re[k];
}

template class IwaveSpectral<float>;
template class IwaveSpectral<double>;

}  // namespace wavetank
