// The fused symplectic Euler stepper (see fused_euler.hpp): picks the pass
// for the model and the arithmetic, and instantiates it for the model's
// spring formula through the one dispatch helper (models/kernels/dispatch.hpp).
// The passes: exact_pass.hpp (row sweep / flat blocks, exact arithmetic and
// the approximate arithmetic on narrow grids), approx_pass.hpp (the single
// pass of the approximate and estimate arithmetic); their shared step loop
// and held nodes: step_parts.hpp.
#include "integrators/fused/fused_euler.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <type_traits>

#include "integrators/fused/approx_pass.hpp"
#include "integrators/fused/exact_pass.hpp"
#include "models/kernels/dispatch.hpp"
#include "models/kernels/fast_forces.hpp"

namespace wavetank::kernels {

namespace {

// The pass for model m and arithmetic arith (fused_euler.hpp): the
// hardware-estimate arithmetic only for float full models with exact 1/l,
// the single pass where its grid applies (narrow grids: the two-pass sweep
// with Newton-refined estimates, for estimate too); else the exact pass for
// the model's own 1/l and stretch.
template <class T, int NC>
std::unique_ptr<typename FusedSymplecticEuler<T>::Impl> make_impl(const SecondOrderModel<T>& m, Arithmetic arith) {
  using U = std::unique_ptr<typename FusedSymplecticEuler<T>::Impl>;
  const ModelParams& p = m.params();
  FormulaChoice f = formula_of(p);
  auto sweep_pass = [&](auto fm) { return U(new fused::FusedImpl<T, NC, decltype(fm)::inv, decltype(fm)::stretch>(m)); };
  if constexpr (NC == 3 && std::is_same_v<T, float>) {
    if (arith != Arithmetic::exact && f.inv == InvSqrt::exact) {
#if defined(__AVX512F__) || defined(__AVX2__)
      if (fused::approx_pass_applies(p)) {
        f.inv = arith == Arithmetic::estimate ? InvSqrt::estimate : InvSqrt::approximate;
        return with_formula<InvSqrt::approximate, InvSqrt::estimate>(f, [&](auto fm) {
          return U(new fused::ApproxFlatImpl<decltype(fm)::stretch, decltype(fm)::inv>(m));
        });
      }
#endif
      f.inv = InvSqrt::approximate;
      return with_formula<InvSqrt::approximate>(f, sweep_pass);
    }
  }
  return with_formula<InvSqrt::exact, InvSqrt::fast1, InvSqrt::fast2>(f, sweep_pass);
}

}  // namespace

template <class T>
FusedSymplecticEuler<T>::FusedSymplecticEuler() = default;
template <class T>
FusedSymplecticEuler<T>::~FusedSymplecticEuler() = default;
template <class T>
FusedSymplecticEuler<T>::FusedSymplecticEuler(FusedSymplecticEuler&&) noexcept = default;
template <class T>
FusedSymplecticEuler<T>& FusedSymplecticEuler<T>::operator=(FusedSymplecticEuler&&) noexcept = default;

template <class T>
bool FusedSymplecticEuler<T>::supports(const SecondOrderModel<T>& model, std::string* why) {
  auto no = [&](const char* w) {
    if (why) *why = w;
    return false;
  };
  if (!fast_supported(model.params())) return no("grid under 3 x 3 or 0/3/4 Newton steps (no fast kernel)");
  if (model.has_objects()) return no("rigid objects need project() every step");
  if (!model.forcing().forces.empty()) return no("force disturbances need f_ext(t)");
  return true;
}

template <class T>
void FusedSymplecticEuler<T>::init(const SecondOrderModel<T>& model, int threads, Arithmetic arith) {
  std::string why;
  if (!supports(model, &why)) throw std::invalid_argument("fused symplectic Euler: " + why);
  impl_ = model.components() == 3 ? make_impl<T, 3>(model, arith) : make_impl<T, 1>(model, arith);
  threads_ = default_threads(model.params(), threads);
}

template <class T>
void FusedSymplecticEuler<T>::set_row_sweep(bool on) {
  if (impl_) impl_->row_sweep = on;
}

template <class T>
void FusedSymplecticEuler<T>::set_threads(int threads) {
  threads_ = std::max(1, threads);
}

template <class T>
void FusedSymplecticEuler<T>::step(T* x, T* v, double dt, int nsteps) const {
  if (!impl_) throw std::logic_error("FusedSymplecticEuler::step before init");
  impl_->step(x, v, static_cast<T>(dt), nsteps, threads_);
}

template class FusedSymplecticEuler<float>;
template class FusedSymplecticEuler<double>;

}  // namespace wavetank::kernels
