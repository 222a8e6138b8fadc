// The integrator seam. Every method, own or foreign (SUNDIALS, GSL), steps a
// Model<T> through its state buffer y without copying, allocates in init()
// and never while stepping, and reports statistics. A failure is a returned
// Outcome, not an abort.
//
// The driver (run/driver.hpp) owns time, events, recording and failure
// handling; a method implements only its part:
//   fixed-step methods (adaptive() false): steps(t, h, k), k steps of size h
//     from time t, at the times the driver computes (t += h each step);
//   adaptive methods: advance_to(t_out), their own steps up to the driver's
//     next stop, landing on it exactly.
// After the driver changes y (a disturbance, a constraint projection) it
// calls reset(t): cached derivatives and multistep history are stale.
#pragma once
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "models/second_order_model.hpp"

namespace wavetank {

struct IntegratorConfig {
  double dt = 0;          // fixed step, or initial step hint for adaptive methods
  double rtol = 0;        // adaptive methods
  double atol = 0;
  long max_steps = std::numeric_limits<long>::max();  // over the whole run (scenes set their own)
  Options options;        // the scene's [integrator] table (keys declared by the method's registry row)
  // An option's value, or `fallback` when absent.
  double number(const std::string& key, double fallback) const {
    const auto it = options.find(key);
    if (it == options.end()) return fallback;
    if (const auto* d = std::get_if<double>(&it->second)) return *d;
    if (const auto* i = std::get_if<long long>(&it->second)) return static_cast<double>(*i);
    return fallback;
  }
  long long integer(const std::string& key, long long fallback) const {
    const auto it = options.find(key);
    if (it == options.end()) return fallback;
    if (const auto* i = std::get_if<long long>(&it->second)) return *i;
    return fallback;
  }
  std::string text(const std::string& key, const std::string& fallback) const {
    const auto it = options.find(key);
    if (it == options.end()) return fallback;
    if (const auto* v = std::get_if<std::string>(&it->second)) return *v;
    return fallback;
  }
};

// The largest first-order system the dense-Jacobian methods (SUNDIALS dense
// LU, GSL's implicit steppers) accept: (2400)^2 doubles is 46 MB and an LU of
// it takes seconds, every Jacobian.
constexpr std::size_t kDenseMaxUnknowns = 2400;

struct IntegratorStats {
  long steps = 0;
  long rhs_evals = 0;
  long jac_evals = 0;       // Jacobian matrix evaluations
  long jv_evals = 0;        // Jacobian-vector products
  long lin_iters = 0;
  long nonlin_iters = 0;
  long rejected = 0;        // rejected (error-test) steps
  long failures = 0;        // convergence failures
  long restarts = 0;        // reset() calls by the driver (impulses, constraint times)
};

enum class OutcomeStatus { ok, step_limit, convergence_failure, non_finite, library_error };
const char* to_string(OutcomeStatus s);

struct Outcome {
  OutcomeStatus status = OutcomeStatus::ok;
  std::string message;
  bool ok() const { return status == OutcomeStatus::ok; }
};

// The library adapters' (SUNDIALS, GSL) checks, one wording for all: ok, or
// non_finite when a component of y[0, n) is not finite (after a fixed step
// at time t, or after an advance).
inline Outcome finite_state(const double* y, std::size_t n, double t) {
  for (std::size_t d = 0; d < n; ++d)
    if (!std::isfinite(y[d])) return {OutcomeStatus::non_finite, "state became non-finite at t = " + std::to_string(t)};
  return {};
}
inline Outcome finite_state(const double* y, std::size_t n) {
  for (std::size_t d = 0; d < n; ++d)
    if (!std::isfinite(y[d])) return {OutcomeStatus::non_finite, "state became non-finite"};
  return {};
}
// An adaptive run that has taken its cfg.max_steps steps.
inline Outcome step_limit_outcome(long max_steps) {
  return {OutcomeStatus::step_limit, "step limit of " + std::to_string(max_steps) + " reached"};
}

template <class T>
class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string name() const = 0;
  virtual bool adaptive() const = 0;
  // Binds the model and the state buffer (length model.state_size(), owned by
  // the caller and kept alive) at time t0. Allocates everything it will need.
  virtual void init(const Model<T>& model, T* y, double t0, const IntegratorConfig& cfg) = 0;
  // Fixed-step methods: k steps of size h from time t; stats().steps counts
  // the steps taken, also when one fails.
  virtual Outcome steps(double t, double h, long k);
  // Adaptive methods: from the current time to t_out exactly.
  virtual Outcome advance_to(double t_out);
  // The caller changed y at time t.
  virtual void reset(double t) = 0;
  // The time of the bound state (where a failed step or advance stopped).
  virtual double time() const = 0;
  const IntegratorStats& stats() const { return stats_; }

 protected:
  IntegratorStats stats_;
};

}  // namespace wavetank
