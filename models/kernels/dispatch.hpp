// The one map from a model's run-time options (model.inv_sqrt,
// newton_iterations, stretch) to the kernel templates' compile-time spring
// formula (InvSqrt, Stretch of spring_formula.hpp), used by the force passes
// (fast_forces.cpp, node_centric.cpp) and the fused stepper
// (integrators/fused/fused_euler.cpp):
//   with_formula<InvSqrt::exact, InvSqrt::fast1, InvSqrt::fast2>(formula_of(p),
//       [&](auto f) { run<decltype(f)::inv, decltype(f)::stretch>(...); });
// instantiates the callee for each listed 1/l and both stretch forms, and
// calls the one the choice names.
#pragma once
#include <stdexcept>
#include <string>
#include <utility>

#include "models/kernels/spring_formula.hpp"
#include "models/params.hpp"

namespace wavetank::kernels {

// A spring formula as compile-time values.
template <InvSqrt I, Stretch S>
struct Formula {
  static constexpr InvSqrt inv = I;
  static constexpr Stretch stretch = S;
};

// A spring formula as run-time values.
struct FormulaChoice {
  InvSqrt inv = InvSqrt::exact;
  Stretch stretch = Stretch::stable;
};

// The exact kernels have the exact 1/l and the fast 1/l with 1 or 2 Newton
// steps; other step counts run the clear model (fast_supported).
inline bool has_kernel_formula(const ModelParams& p) {
  return p.inv_sqrt == InvSqrtKind::exact || p.newton_iterations == 1 || p.newton_iterations == 2;
}

// The formula a model's keys ask for. Throws std::invalid_argument where
// !has_kernel_formula(p).
inline FormulaChoice formula_of(const ModelParams& p) {
  FormulaChoice f;
  f.stretch = p.paper_stretch ? Stretch::paper : Stretch::stable;
  if (p.inv_sqrt == InvSqrtKind::fast) {
    if (p.newton_iterations == 1) f.inv = InvSqrt::fast1;
    else if (p.newton_iterations == 2) f.inv = InvSqrt::fast2;
    else throw std::invalid_argument("no kernel for the fast 1/l with " + std::to_string(p.newton_iterations) +
                                     " Newton steps");
  }
  return f;
}

// fn(Formula<I, S>{}) for the choice c, I among Is; what fn returns (the same
// type for every instantiation). Throws std::logic_error when c.inv is not
// among Is (a caller's own list of what it instantiates).
template <InvSqrt I, InvSqrt... Is, class Fn>
decltype(auto) with_formula(FormulaChoice c, Fn&& fn) {
  if (c.inv == I) {
    if (c.stretch == Stretch::paper) return fn(Formula<I, Stretch::paper>{});
    return fn(Formula<I, Stretch::stable>{});
  }
  if constexpr (sizeof...(Is) > 0) return with_formula<Is...>(c, std::forward<Fn>(fn));
  else throw std::logic_error("kernel formula not instantiated by this caller");
}

}  // namespace wavetank::kernels
