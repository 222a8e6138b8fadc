// The fused symplectic Euler stepper (see fused_euler.hpp): picks the pass
// for the model and the arithmetic, and instantiates it for the model's
// spring formula.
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
#include "models/kernels/fast_forces.hpp"

namespace wavetank::kernels {

namespace {

template <class T, int NC>
std::unique_ptr<typename FusedSymplecticEuler<T>::Impl> make_impl(const SecondOrderModel<T>& m, Arithmetic arith) {
  const ModelParams& p = m.params();
  const int inv = p.inv_sqrt == InvSqrtKind::exact ? 0 : p.newton_iterations;
  using U = std::unique_ptr<typename FusedSymplecticEuler<T>::Impl>;
  if constexpr (NC == 3 && std::is_same_v<T, float>) {
    if (arith != Arithmetic::exact && inv == 0) {
#if defined(__AVX512F__) || defined(__AVX2__)
      if (fused::approx_pass_applies(p)) {
        if (arith == Arithmetic::estimate) {
          if (p.paper_stretch) return U(new fused::ApproxFlatImpl<true, true>(m));
          return U(new fused::ApproxFlatImpl<false, true>(m));
        }
        if (p.paper_stretch) return U(new fused::ApproxFlatImpl<true, false>(m));
        return U(new fused::ApproxFlatImpl<false, false>(m));
      }
#endif
      // narrow grids: the two-pass sweep with Newton-refined estimates (also for estimate)
      if (p.paper_stretch) return U(new fused::FusedImpl<T, NC, -1, true>(m));
      return U(new fused::FusedImpl<T, NC, -1, false>(m));
    }
  }
  if (p.paper_stretch) {
    if (inv == 0) return U(new fused::FusedImpl<T, NC, 0, true>(m));
    if (inv == 1) return U(new fused::FusedImpl<T, NC, 1, true>(m));
    return U(new fused::FusedImpl<T, NC, 2, true>(m));
  }
  if (inv == 0) return U(new fused::FusedImpl<T, NC, 0, false>(m));
  if (inv == 1) return U(new fused::FusedImpl<T, NC, 1, false>(m));
  return U(new fused::FusedImpl<T, NC, 2, false>(m));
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
