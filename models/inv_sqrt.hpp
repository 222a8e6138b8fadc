// 1/sqrt(x): exact, or the paper's fast approximation (bit-trick seed plus
// Newton-Raphson refinement y <- y (1.5 - 0.5 x y^2)). The approximation errs
// low after refinement, which acts like a too-short rest length (hidden
// pre-tension, docs/theory.md section 5); results say which one was used.
// The one place of the seed's magic constants and of the Newton step: the
// clear model (runtime step count), the reference's dispersion relation and
// the SIMD kernels (compile-time count, models/kernels/spring_formula.hpp)
// all call these, so they compute the same bits. Everything is inline and
// branch-free per lane, so the kernels' loops still vectorise.
#pragma once
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace wavetank {

enum class InvSqrtKind { exact, fast };

// The bit-trick seed y0 = bits^-1(magic - (bits(x) >> 1)): the classic
// 32-bit constant for float and its 64-bit counterpart for double.
template <class T>
struct FastInvSqrtSeed;
template <>
struct FastInvSqrtSeed<float> {
  using Bits = std::uint32_t;
  static constexpr Bits magic = 0x5f3759dfu;
};
template <>
struct FastInvSqrtSeed<double> {
  using Bits = std::uint64_t;
  static constexpr Bits magic = 0x5fe6eb50c7b537a9ull;
};

template <class T>
constexpr T fast_inv_sqrt_seed(T x) {
  using S = FastInvSqrtSeed<T>;
  return std::bit_cast<T>(static_cast<typename S::Bits>(S::magic - (std::bit_cast<typename S::Bits>(x) >> 1)));
}

// One Newton-Raphson step for 1/sqrt(x), hx = x / 2: y (1.5 - hx y y), in
// exactly this order of operations (the results are compared bit for bit).
template <class T>
constexpr T inv_sqrt_newton(T y, T hx) {
  return y * (T(1.5) - hx * y * y);
}

// The seed refined by NEWTON steps, NEWTON known at compile time (the kernels).
template <int NEWTON, class T>
constexpr T fast_inv_sqrt(T x) {
  T y = fast_inv_sqrt_seed(x);
  const T hx = T(0.5) * x;
  for (int k = 0; k < NEWTON; ++k) y = inv_sqrt_newton(y, hx);
  return y;
}

// The same with the step count known at run time (the clear model: any
// model.newton_iterations); equal bits to fast_inv_sqrt<newton>(x).
template <class T>
  requires std::is_floating_point_v<T>
inline T fast_inv_sqrt(T x, int newton) {
  T y = fast_inv_sqrt_seed(x);
  const T hx = T(0.5) * x;
  for (int k = 0; k < newton; ++k) y = inv_sqrt_newton(y, hx);
  return y;
}

// Correctly rounded 1 / sqrt(x) (vector sqrt and division are, too).
template <class T>
inline T exact_inv_sqrt(T x) {
  return T(1) / std::sqrt(x);
}

template <class T>
inline T inv_sqrt(T x, InvSqrtKind kind, int newton) {
  if (kind == InvSqrtKind::exact) return exact_inv_sqrt(x);
  return fast_inv_sqrt(x, newton);
}

}  // namespace wavetank
