// The Gautschi-type step (trigonometric.hpp).
#include "integrators/trigonometric.hpp"

#include <cmath>
#include <stdexcept>

namespace wavetank {

namespace {

TrigFilter parse_filter(const std::string& s) {
  if (s == "hochbruck_lubich") return TrigFilter::hochbruck_lubich;
  if (s == "gautschi") return TrigFilter::gautschi;
  if (s == "garcia_archilla") return TrigFilter::garcia_archilla;
  if (s == "hairer_lubich") return TrigFilter::hairer_lubich;
  if (s == "deuflhard") return TrigFilter::deuflhard;
  throw std::invalid_argument("integrator.filter: unknown filter '" + s + "'");
}

}  // namespace

void Trigonometric::allocate() {
  const auto& m = *so_;
  beta_ = 0;
  for (std::size_t d = 0; d < nd_; ++d)
    if (m.is_free(d)) {
      const double r = m.damping_rate(d);
      if (beta_ == 0) beta_ = r;
      if (r != beta_) throw std::invalid_argument("gautschi: the damping rate gamma / m must be uniform");
    }
  lin_.init(m, parse_filter(cfg_.text("filter", TrigDefaults::filter)), cfg_.text("route", TrigDefaults::route) == "krylov",
            cfg_.number("krylov_tol", TrigDefaults::krylov_tol),
            static_cast<int>(cfg_.integer("krylov_max", TrigDefaults::krylov_max)));
  for (auto* b : {&x0_, &v0_, &cx_, &sx_, &zx_, &cv_, &sv_, &xb_, &g_, &pg_, &p0g_, &p1g_, &zero_, &lx_})
    b->assign(nd_, 0.0);
  h_ = -1;
  cached_ = false;
}

void Trigonometric::remainder(double t, const double* xbar) {
  so_->accel(t, xbar, zero_.data(), g_.data());
  lin_.apply_L(xbar, lx_.data());
  for (std::size_t d = 0; d < nd_; ++d) g_[d] = so_->is_free(d) ? g_[d] + lx_[d] : 0.0;
  ++stats_.rhs_evals;
  ++stats_.jv_evals;
}

bool Trigonometric::step(double h) {
  if (h != h_) {
    lin_.set_step(h, 0.25 * beta_ * beta_);
    h_ = h;
    cached_ = false;
  }
  const long mv0 = lin_.matvecs(), ks0 = lin_.krylov_steps();
  auto failed = [&] {
    fail_ = {OutcomeStatus::convergence_failure, lin_.message()};
    ++stats_.failures;
    return false;
  };
  double* x = this->x();
  double* v = this->v();
  std::copy(x, x + nd_, x0_.begin());
  std::copy(v, v + nd_, v0_.begin());
  if (!cached_) {  // the functions of x_n and of g_n (after a reset or a new h)
    if (!lin_.apply(x0_.data(), {{TrigFn::cos, cx_.data()},
                                 {TrigFn::sinc, sx_.data()},
                                 {TrigFn::xi_sin, zx_.data()},
                                 {TrigFn::phi, xb_.data()}}))
      return failed();
    remainder(t_, xb_.data());
    if (!lin_.apply(g_.data(), {{TrigFn::psi, pg_.data()}, {TrigFn::psi0, p0g_.data()}})) return failed();
  }
  if (!lin_.apply(v0_.data(), {{TrigFn::cos, cv_.data()}, {TrigFn::sinc, sv_.data()}})) return failed();
  const double e = std::exp(-0.5 * beta_ * h), hb = 0.5 * beta_;
  // y0' = v0 + beta/2 x0: y1 = C x0 + h S (v0 + beta/2 x0) + h^2/2 Psi g0
  // y1' = -(1/h) (z S) x0 + C (v0 + beta/2 x0) + h/2 Psi0 g0  (+ h/2 e^{beta h/2} Psi1 g1 below)
  for (std::size_t d = 0; d < nd_; ++d) {
    x[d] = e * (cx_[d] + h * (sv_[d] + hb * sx_[d]) + 0.5 * h * h * pg_[d]);
    v[d] = -zx_[d] / h + cv_[d] + hb * cx_[d] + 0.5 * h * p0g_[d];  // y1' so far
  }
  // functions of x_{n+1}: the filter for g_{n+1}, and the next step's C, S, xi sin
  if (!lin_.apply(x, {{TrigFn::phi, xb_.data()},
                      {TrigFn::cos, cx_.data()},
                      {TrigFn::sinc, sx_.data()},
                      {TrigFn::xi_sin, zx_.data()}}))
    return failed();
  remainder(t_ + h, xb_.data());
  if (!lin_.apply(g_.data(), {{TrigFn::psi1, p1g_.data()}, {TrigFn::psi, pg_.data()}, {TrigFn::psi0, p0g_.data()}}))
    return failed();
  const double eh = 1.0 / e;  // G1 = e^{beta h/2} g1
  for (std::size_t d = 0; d < nd_; ++d) v[d] = e * (v[d] + 0.5 * h * eh * p1g_[d]) - hb * x[d];
  cached_ = true;
  stats_.jv_evals += lin_.matvecs() - mv0;
  stats_.lin_iters += lin_.krylov_steps() - ks0;
  return true;
}

}  // namespace wavetank
