// The integrator seam. Every method, own or foreign (SUNDIALS, GSL), steps a
// Model<T> through its state buffer y = [x; v] without copying, allocates in
// init() and never while stepping, and reports statistics. A failure is a
// returned Outcome, not an abort.
#pragma once
#include <memory>
#include <string>

#include "models/model.hpp"

namespace wavetank {

struct IntegratorConfig {
  double dt = 0.4;          // fixed step, or initial/maximum step hint for adaptive methods
  double rtol = 1e-6;       // adaptive methods
  double atol = 1e-9;
  long max_steps = 10'000'000;  // over the whole run
};

struct IntegratorStats {
  long steps = 0;
  long rhs_evals = 0;
  long jac_evals = 0;       // Jacobian matrix evaluations
  long jv_evals = 0;        // Jacobian-vector products
  long lin_iters = 0;
  long nonlin_iters = 0;
  long rejected = 0;        // rejected (error-test) steps
  long failures = 0;        // convergence failures
};

enum class OutcomeStatus { ok, step_limit, convergence_failure, non_finite, library_error };
const char* to_string(OutcomeStatus s);

struct Outcome {
  OutcomeStatus status = OutcomeStatus::ok;
  std::string message;
  bool ok() const { return status == OutcomeStatus::ok; }
};

template <class T>
class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string name() const = 0;
  // Binds the model and the state buffer (length model.state_size(), owned by
  // the caller and kept alive) at time t0. Allocates everything it will need.
  virtual void init(const Model<T>& model, T* y, double t0, const IntegratorConfig& cfg) = 0;
  // Advances the bound state to t_out exactly (fixed-step methods take the
  // last step shorter if t_out is not on the step grid).
  virtual Outcome advance_to(double t_out) = 0;
  // The caller changed y (disturbance, projection) at the current time.
  virtual void reset() = 0;
  virtual double time() const = 0;
  const IntegratorStats& stats() const { return stats_; }

 protected:
  IntegratorStats stats_;
};

}  // namespace wavetank
