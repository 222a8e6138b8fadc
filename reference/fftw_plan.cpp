#include "reference/fftw_plan.hpp"

#include <fftw3.h>

#include <map>
#include <mutex>
#include <new>
#include <stdexcept>
#include <tuple>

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

// One place per precision that maps to the FFTW C API.
template <class T>
struct Api;
template <>
struct Api<double> {
  using plan = fftw_plan;
  using iodim = fftw_iodim;
  static void* alloc(std::size_t b) { return fftw_malloc(b); }
  static void free(void* p) { fftw_free(p); }
  static plan dft(const iodim* d, const iodim* hm, int hr, void* buf, int sign) {
    auto* c = static_cast<fftw_complex*>(buf);
    return fftw_plan_guru_dft(1, d, hr, hm, c, c, sign, FFTW_ESTIMATE);
  }
  static plan r2r(const iodim* d, const iodim* hm, int hr, void* buf, fftw_r2r_kind k) {
    auto* r = static_cast<double*>(buf);
    return fftw_plan_guru_r2r(1, d, hr, hm, r, r, &k, FFTW_ESTIMATE);
  }
  static void exec_dft(plan p, void* buf) {
    auto* c = static_cast<fftw_complex*>(buf);
    fftw_execute_dft(p, c, c);
  }
  static void exec_r2r(plan p, void* buf) {
    auto* r = static_cast<double*>(buf);
    fftw_execute_r2r(p, r, r);
  }
  static void destroy(plan p) { fftw_destroy_plan(p); }
};
template <>
struct Api<float> {
  using plan = fftwf_plan;
  using iodim = fftwf_iodim;
  static void* alloc(std::size_t b) { return fftwf_malloc(b); }
  static void free(void* p) { fftwf_free(p); }
  static plan dft(const iodim* d, const iodim* hm, int hr, void* buf, int sign) {
    auto* c = static_cast<fftwf_complex*>(buf);
    return fftwf_plan_guru_dft(1, d, hr, hm, c, c, sign, FFTW_ESTIMATE);
  }
  static plan r2r(const iodim* d, const iodim* hm, int hr, void* buf, fftwf_r2r_kind k) {
    auto* r = static_cast<float*>(buf);
    return fftwf_plan_guru_r2r(1, d, hr, hm, r, r, &k, FFTW_ESTIMATE);
  }
  static void exec_dft(plan p, void* buf) {
    auto* c = static_cast<fftwf_complex*>(buf);
    fftwf_execute_dft(p, c, c);
  }
  static void exec_r2r(plan p, void* buf) {
    auto* r = static_cast<float*>(buf);
    fftwf_execute_r2r(p, r, r);
  }
  static void destroy(plan p) { fftwf_destroy_plan(p); }
};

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
    out.fwd = A::dft(&d, hm, 1, buf, FFTW_FORWARD);
    out.bwd = A::dft(&d, hm, 1, buf, FFTW_BACKWARD);
  } else {  // real view: re and im parts transformed alike (second loop dim)
    if (axis == 0) { d = {nx, 2, 2}; hm[0] = {ny, 2 * nx, 2 * nx}; }
    else { d = {ny, 2 * nx, 2 * nx}; hm[0] = {nx, 2, 2}; }
    hm[1] = {2, 1, 1};
    if (kind == AxisTransform::dct2) {  // DCT-II forward, its inverse DCT-III back
      out.fwd = A::r2r(&d, hm, 2, buf, FFTW_REDFT10);
      out.bwd = A::r2r(&d, hm, 2, buf, FFTW_REDFT01);
    } else {
      out.fwd = A::r2r(&d, hm, 2, buf, kind == AxisTransform::dst1 ? FFTW_RODFT00 : FFTW_REDFT00);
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

namespace {
// FFTW's planner is not thread-safe: one lock guards the cache and planning.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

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
  std::lock_guard<std::mutex> lock(planner_mutex());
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
    std::lock_guard<std::mutex> lock(planner_mutex());
    plans_.reset();  // may destroy plans: under the planner lock
  }
  Api<T>::free(data_);
}

template <class T>
void SpectralGrid<T>::forward() {
  for (const auto* a : {&plans_->x, &plans_->y}) {
    if (a->kind == AxisTransform::dft) Api<T>::exec_dft(a->fwd, data_);
    else Api<T>::exec_r2r(a->fwd, data_);
  }
}

template <class T>
void SpectralGrid<T>::backward() {
  for (const auto* a : {&plans_->y, &plans_->x}) {
    if (a->kind == AxisTransform::dft) Api<T>::exec_dft(a->bwd, data_);
    else Api<T>::exec_r2r(a->bwd, data_);
  }
}

template <class T>
double SpectralGrid<T>::norm() const {
  return axis_norm(tx_, nx_) * axis_norm(ty_, ny_);
}

template class SpectralGrid<float>;
template class SpectralGrid<double>;

}  // namespace wavetank
