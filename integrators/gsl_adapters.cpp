// GSL odeiv2 adapters: the caller's y is GSL's state array (no copy). The
// Jacobian of y' = F(t, y) (for a second-order model [[0, I], [d a/d x, -C]],
// C = diag(gamma / m)) is filled densely from the model's triplets; d F/d t = 0
// because external forces are piecewise constant and switch only on event
// times, where the driver restarts the integrator. gsl_rk4 is driver-stepped:
// one gsl_odeiv2_step_apply per step of the size the driver gives.
#include "integrators/gsl_adapters.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>

namespace wavetank {

namespace {

const gsl_odeiv2_step_type* step_type(GslStepper s) {
  switch (s) {
    case GslStepper::rk4: return gsl_odeiv2_step_rk4;
    case GslStepper::rkf45: return gsl_odeiv2_step_rkf45;
    case GslStepper::rkck: return gsl_odeiv2_step_rkck;
    case GslStepper::rk8pd: return gsl_odeiv2_step_rk8pd;
    case GslStepper::rk2imp: return gsl_odeiv2_step_rk2imp;
    case GslStepper::rk4imp: return gsl_odeiv2_step_rk4imp;
    case GslStepper::bsimp: return gsl_odeiv2_step_bsimp;
    case GslStepper::msadams: return gsl_odeiv2_step_msadams;
    case GslStepper::msbdf: return gsl_odeiv2_step_msbdf;
  }
  return nullptr;
}

struct DriverDel { void operator()(gsl_odeiv2_driver* d) const { gsl_odeiv2_driver_free(d); } };
struct StepDel { void operator()(gsl_odeiv2_step* s) const { gsl_odeiv2_step_free(s); } };

class GslIntegrator final : public Integrator<double> {
 public:
  explicit GslIntegrator(GslSpec spec) : spec_(std::move(spec)) {}
  std::string name() const override { return spec_.name; }
  bool adaptive() const override { return !spec_.fixed; }

  void init(const Model<double>& model, double* y, double t0, const IntegratorConfig& cfg) override {
    gsl_set_error_handler_off();  // GSL returns codes instead of aborting
    model_ = &model;
    y_ = y;
    t_ = t0;
    cfg_ = cfg;
    dim_ = model.state_size();
    stats_ = {};
    base_steps_ = base_rejected_ = 0;
    setup_error_.clear();
    driver_.reset();
    step_.reset();
    if (spec_.needs_jacobian && dim_ > kDenseMaxUnknowns) {
      setup_error_ = spec_.name + " needs a dense " + std::to_string(dim_) + "^2 Jacobian (" +
                     std::to_string(dim_ * dim_ * 8 / (1 << 20)) + " MiB): small grids only (<= " +
                     std::to_string(kDenseMaxUnknowns) + " unknowns)";
      return;
    }
    if (spec_.needs_jacobian) model.rhs_jacobian_triplets(t0, y, jx_);  // sizes the buffer here, not while stepping
    sys_ = {func, spec_.needs_jacobian ? jac : nullptr, dim_, this};
    if (spec_.fixed) {
      step_.reset(gsl_odeiv2_step_alloc(step_type(spec_.stepper), dim_));
      gsl_odeiv2_step_set_driver(step_.get(), nullptr);
      yerr_.assign(dim_, 0.0);
    } else {
      driver_.reset(gsl_odeiv2_driver_alloc_y_new(&sys_, step_type(spec_.stepper), cfg.dt, cfg.atol, cfg.rtol));
      h_ = cfg.dt;
    }
    if (!driver_ && !step_) setup_error_ = "GSL could not allocate the " + spec_.name + " stepper";
  }

  // gsl_rk4: one library step per driver step.
  Outcome steps(double t, double h, long k) override {
    if (!setup_error_.empty()) return {OutcomeStatus::library_error, setup_error_};
    if (!step_) return {OutcomeStatus::library_error, spec_.name + " is adaptive: the driver calls advance_to"};
    for (long q = 0; q < k; ++q) {
      t_ = t;
      const int status = gsl_odeiv2_step_apply(step_.get(), t, h, y_, yerr_.data(), nullptr, nullptr, &sys_);
      if (status != GSL_SUCCESS) return to_outcome(status);
      t += h;
      t_ = t;
      ++stats_.steps;
      if (Outcome o = finite_state(y_, dim_, t); !o.ok()) return o;
    }
    return {};
  }

  Outcome advance_to(double t_out) override {
    if (!setup_error_.empty()) return {OutcomeStatus::library_error, setup_error_};
    const long left = cfg_.max_steps - stats_.steps;
    if (left <= 0) return step_limit_outcome(cfg_.max_steps);
    int status = GSL_SUCCESS;
    {
      // the driver's own objects, stepped here so that the step limit is
      // exact over the whole run (the driver's nmax counts differently)
      gsl_odeiv2_evolve* e = driver_->e;
      while (t_ < t_out) {
        if (stats_.steps >= cfg_.max_steps) {
          status = GSL_EMAXITER;
          break;
        }
        status = gsl_odeiv2_evolve_apply(e, driver_->c, driver_->s, &sys_, &t_, t_out, &h_, y_);
        stats_.steps = base_steps_ + static_cast<long>(e->count - e->failed_steps);
        if (status != GSL_SUCCESS) break;
        if (std::abs(h_) < 1e-14 * std::max(1.0, std::abs(t_))) {
          status = GSL_ENOPROG;
          break;
        }
      }
      stats_.rejected = base_rejected_ + static_cast<long>(driver_->e->failed_steps);
    }
    if (status != GSL_SUCCESS) return to_outcome(status);
    return finite_state(y_, dim_);
  }

  // y changed: multistep history and FSAL values are stale
  void reset(double t) override {
    t_ = t;
    ++stats_.restarts;
    if (driver_) {
      base_steps_ = stats_.steps;
      base_rejected_ = stats_.rejected;
      gsl_odeiv2_driver_reset(driver_.get());
    }
    if (step_) gsl_odeiv2_step_reset(step_.get());
  }
  double time() const override { return t_; }

 private:
  static int func(double t, const double y[], double dydt[], void* p) {
    auto* self = static_cast<GslIntegrator*>(p);
    self->model_->rhs(t, y, dydt);
    ++self->stats_.rhs_evals;
    return GSL_SUCCESS;
  }
  static int jac(double t, const double y[], double* dfdy, double dfdt[], void* p) {
    auto* self = static_cast<GslIntegrator*>(p);
    const std::size_t N = self->dim_;
    std::fill(dfdy, dfdy + N * N, 0.0);
    std::fill(dfdt, dfdt + N, 0.0);
    self->model_->rhs_jacobian_triplets(t, y, self->jx_);  // capacity kept: no allocation
    for (const auto& e : self->jx_)
      dfdy[static_cast<std::size_t>(e.row()) * N + static_cast<std::size_t>(e.col())] += e.value();
    ++self->stats_.jac_evals;
    return GSL_SUCCESS;
  }
  // The one place where GSL status codes become outcomes.
  Outcome to_outcome(int status) const {
    const std::string msg = spec_.name + ": " + gsl_strerror(status) + " (GSL status " + std::to_string(status) +
                            ") at t = " + std::to_string(t_);
    switch (status) {
      case GSL_EMAXITER: return {OutcomeStatus::step_limit, msg};
      case GSL_ENOPROG:
      case GSL_FAILURE: return {OutcomeStatus::convergence_failure, msg};
      case GSL_EBADFUNC: return {OutcomeStatus::non_finite, msg};
      default: return {OutcomeStatus::library_error, msg};
    }
  }

  GslSpec spec_;
  const Model<double>* model_ = nullptr;
  double* y_ = nullptr;
  double t_ = 0;
  IntegratorConfig cfg_;
  std::size_t dim_ = 0;
  std::vector<double> yerr_;
  std::vector<Eigen::Triplet<double>> jx_;  // Jacobian triplets, reused
  gsl_odeiv2_system sys_{};
  std::unique_ptr<gsl_odeiv2_driver, DriverDel> driver_;
  std::unique_ptr<gsl_odeiv2_step, StepDel> step_;
  long base_steps_ = 0, base_rejected_ = 0;
  double h_ = 0;  // current adaptive step (kept across calls and resets)
  std::string setup_error_;
};

}  // namespace

std::unique_ptr<Integrator<double>> make_gsl(const GslSpec& spec) { return std::make_unique<GslIntegrator>(spec); }

}  // namespace wavetank
