// The per-point budget of the work-precision sweep, on a predicted cost: a
// run's work counts (steps, RHS and Jacobian-vector evaluations, Jacobian
// evaluations with their factorisations) at fixed prices per node, never its
// measured wall time. The counts are the same for a build on every machine
// and under any load, so which points run, and the table's rows, are too; a
// budget on wall time let the load of a shared machine decide where a
// method's ladder ended.
#pragma once
#include "experiments/work_precision/sweep.hpp"
#include "integrators/registry.hpp"

namespace wavetank::wp {

// Seconds per node of one count, by the method's library and kind: a
// least-squares fit (relative residuals) of wall_s_min on the counts over a
// default run's work_precision.csv on the report machine. Within each group
// the prediction is within a factor ~3 of the measured time for most points;
// a method whose steps cost more than its counts say (gautschi's matrix
// functions, the dense LU) runs a rung or two further than a wall budget
// would let it, the same rungs every time.
struct CostPrices {
  double per_eval, per_jac, per_step;
};

inline CostPrices cost_prices(const IntegratorInfo& info) {
  if (info.library == "sundials") return info.implicit ? CostPrices{1.8e-7, 8.0e-6, 3.7e-7} : CostPrices{5.5e-8, 0, 4.7e-8};
  if (info.library == "gsl") return info.implicit ? CostPrices{2.0e-8, 1.2e-3, 9.0e-8} : CostPrices{1.2e-8, 0, 7.2e-9};
  return info.implicit ? CostPrices{1.3e-7, 7.6e-7, 3.9e-7} : CostPrices{8.4e-9, 0, 9.7e-11};
}

// The predicted seconds of a run from its counts (0 for a run that did none).
inline double predicted_cost_s(const IntegratorInfo& info, long nodes, const CaseResult& r) {
  const CostPrices c = cost_prices(info);
  return static_cast<double>(nodes) *
         (c.per_eval * static_cast<double>(r.rhs + r.jv) + c.per_jac * static_cast<double>(r.jac) +
          c.per_step * static_cast<double>(r.steps));
}

}  // namespace wavetank::wp
