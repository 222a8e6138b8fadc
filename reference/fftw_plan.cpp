#include "reference/fftw_plan.hpp"

#include <map>
#include <mutex>
#include <new>
#include <stdexcept>
#include <tuple>

#include "models/fftw_api.hpp"

namespace wavetank {

const char* to_string(AxisTransform t) {
  switch (t) {
    case AxisTransform::dft: return "dft";
    case AxisTransform::dst1: return "dst1_rodft00";
    case AxisTransform::dct1: return "dct1_redft00";
    case AxisTransform::dct2: return "dct2_redft10";
  }
  return "?";
}

double axis_norm(AxisTransform t, int n) {
  switch (t) {
    case AxisTransform::dft: return n;
    case AxisTransform::dst1: return 2.0 * (n + 1);
    case AxisTransform::dct1: return 2.0 * (n - 1);
    case AxisTransform::dct2: return 2.0 * n;
  }
  return 1;
}

namespace {

template <class T>
using Api = fftw::Api<T>;

// Plans of one axis: forward and backward (the same plan for the
// self-inverse r2r kinds).
template <class T>
struct AxisPlans {
  typename Api<T>::plan fwd = nullptr, bwd = nullptr;
  AxisTransform kind = AxisTransform::dft;
};

template <class T>
AxisPlans<T> make_axis(int nx, int ny, int axis, AxisTransform kind, void* buf) {
  using A = Api<T>;
  typename A::iodim d{}, hm[2]{};
  AxisPlans<T> out;
  out.kind = kind;
  if (kind == AxisTransform::dft) {  // strides in complex elements
    if (axis == 0) { d = {nx, 1, 1}; hm[0] = {ny, nx, nx}; }
    else { d = {ny, nx, nx}; hm[0] = {nx, 1, 1}; }
    out.fwd = A::guru_dft(&d, hm, 1, buf, FFTW_FORWARD);
    out.bwd = A::guru_dft(&d, hm, 1, buf, FFTW_BACKWARD);
  } else {  // real view: re and im parts transformed alike (second loop dim)
    if (axis == 0) { d = {nx, 2, 2}; hm[0] = {ny, 2 * nx, 2 * nx}; }
    else { d = {ny, 2 * nx, 2 * nx}; hm[0] = {nx, 2, 2}; }
    hm[1] = {2, 1, 1};
    if (kind == AxisTransform::dct2) {  // DCT-II forward, its inverse DCT-III back
      out.fwd = A::guru_r2r(&d, hm, 2, buf, FFTW_REDFT10);
      out.bwd = A::guru_r2r(&d, hm, 2, buf, FFTW_REDFT01);
    } else {
      out.fwd = A::guru_r2r(&d, hm, 2, buf, kind == AxisTransform::dst1 ? FFTW_RODFT00 : FFTW_REDFT00);
      out.bwd = out.fwd;
    }
  }
  if (!out.fwd || !out.bwd) throw std::runtime_error("FFTW could not plan a transform");
  return out;
}

}  // namespace

template <class T>
struct SpectralGrid<T>::Plans {
  AxisPlans<T> x, y;
  ~Plans() {
    for (auto* a : {&x, &y}) {
      if (a->bwd && a->bwd != a->fwd) Api<T>::destroy(a->bwd);
      if (a->fwd) Api<T>::destroy(a->fwd);
    }
  }
};


template <class T>
SpectralGrid<T>::SpectralGrid(int nx, int ny, AxisTransform tx, AxisTransform ty)
    : nx_(nx), ny_(ny), tx_(tx), ty_(ty) {
  if (nx < 1 || ny < 1 || (tx == AxisTransform::dct1 && nx < 2) || (ty == AxisTransform::dct1 && ny < 2))
    throw std::invalid_argument("SpectralGrid: size too small for the transform");
  data_ = static_cast<std::complex<T>*>(Api<T>::alloc(sizeof(std::complex<T>) * size()));
  if (!data_) throw std::bad_alloc();
  for (std::size_t k = 0; k < size(); ++k) data_[k] = 0;
  using Key = std::tuple<int, int, int, int>;
  static std::map<Key, std::weak_ptr<const Plans>> cache;
  // the planner lock (models/fftw_api.hpp) guards the cache as well as planning
  std::lock_guard<std::mutex> lock(fftw::planner_mutex());
  const Key key{nx, ny, static_cast<int>(tx), static_cast<int>(ty)};
  plans_ = cache[key].lock();
  if (!plans_) {
    // ESTIMATE planning does not touch the array, and every fftw_malloc
    // buffer has the same alignment, so the plan serves all buffers.
    auto p = std::make_shared<Plans>();
    p->x = make_axis<T>(nx, ny, 0, tx, data_);
    p->y = make_axis<T>(nx, ny, 1, ty, data_);
    plans_ = p;
    cache[key] = plans_;
  }
}

template <class T>
SpectralGrid<T>::~SpectralGrid() {
  {
    std::lock_guard<std::mutex> lock(fftw::planner_mutex());
    plans_.reset();  // may destroy plans: under the planner lock
  }
  Api<T>::free(data_);
}

template <class T>
void SpectralGrid<T>::forward() {
  for (const auto* a : {&plans_->x, &plans_->y}) {
    if (a->kind == AxisTransform::dft) Api<T>::execute_dft(a->fwd, data_);
    else Api<T>::execute_r2r(a->fwd, data_);
  }
}

template <class T>
void SpectralGrid<T>::backward() {
  for (const auto* a : {&plans_->y, &plans_->x}) {
    if (a->kind == AxisTransform::dft) Api<T>::execute_dft(a->bwd, data_);
    else Api<T>::execute_r2r(a->bwd, data_);
  }
}

template <class T>
double SpectralGrid<T>::norm() const {
  return axis_norm(tx_, nx_) * axis_norm(ty_, ny_);
}

template class SpectralGrid<float>;
template class SpectralGrid<double>;

}  // namespace wavetank
