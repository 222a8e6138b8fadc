// Matrix functions of the rest-linearised operator (linear_functions.hpp).
#include "integrators/linear_functions.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

#include "reference/modal_basis.hpp"

namespace wavetank {

namespace {

// cos(xi) and sinc(xi) = sin(xi)/xi as functions of z = xi^2 (cosh, sinh(mu)/mu for z < 0)
void cos_sinc(double z, double& C, double& S) {
  if (std::abs(z) < 1e-6) {  // series: truncation below z^3/5040 < 2e-22
    C = 1 - z / 2 * (1 - z / 12);
    S = 1 - z / 6 * (1 - z / 20);
    return;
  }
  if (z > 0) {
    const double xi = std::sqrt(z);
    C = std::cos(xi);
    S = std::sin(xi) / xi;
  } else {
    const double mu = std::sqrt(-z);
    C = std::cosh(mu);
    S = std::sinh(mu) / mu;
  }
}

}  // namespace

double trig_fn(TrigFn f, TrigFilter filter, double z) {
  double C, S;
  cos_sinc(z, C, S);
  double Ch, Sh;  // at xi / 2
  cos_sinc(0.25 * z, Ch, Sh);
  const double sinc2_half = Sh * Sh;            // sinc^2(xi/2) = 2 (1 - cos xi) / xi^2
  const double sin2_half = 0.25 * z * Sh * Sh;  // sin^2(xi/2)
  switch (f) {
    case TrigFn::cos: return C;
    case TrigFn::sinc: return S;
    case TrigFn::xi_sin: return z * S;
    default: break;
  }
  // psi (position weight), phi (filter of the argument of g), psi0 / psi1
  // (velocity weights of g_n and g_{n+1}); see trigonometric.hpp
  switch (filter) {
    case TrigFilter::hochbruck_lubich:
    case TrigFilter::gautschi:
      switch (f) {
        case TrigFn::psi: return sinc2_half;
        case TrigFn::phi: return filter == TrigFilter::gautschi ? 1.0 : S * (1 + sin2_half / 3);
        case TrigFn::psi0: return 2 * S - sinc2_half;
        case TrigFn::psi1: return sinc2_half;
        default: break;
      }
      break;
    case TrigFilter::garcia_archilla:
    case TrigFilter::hairer_lubich:
      switch (f) {
        case TrigFn::psi: return S * S;
        case TrigFn::phi: return filter == TrigFilter::garcia_archilla ? S : 1.0;
        case TrigFn::psi0: return C * S;
        case TrigFn::psi1: return S;
        default: break;
      }
      break;
    case TrigFilter::deuflhard:
      switch (f) {
        case TrigFn::psi: return S;
        case TrigFn::phi: return 1.0;
        case TrigFn::psi0: return C;
        case TrigFn::psi1: return 1.0;
        default: break;
      }
      break;
  }
  return 0.0;
}

// ------------------------------------------------------------------ transform
struct LinearFunctions::Transform {
  std::unique_ptr<TransformBasis<double>> basis;
  std::size_t off = 0;  // first vertical dof
  std::vector<double> field;
  std::vector<std::complex<double>> c, c2;
  std::vector<std::vector<double>> table;  // per TrigFn, per mode
};

LinearFunctions::LinearFunctions() = default;
LinearFunctions::~LinearFunctions() = default;

void LinearFunctions::init(const SecondOrderModel<double>& m, TrigFilter filter, bool krylov_only, double krylov_tol,
                           int krylov_max) {
  model_ = &m;
  filter_ = filter;
  tol_ = krylov_tol;
  kmax_ = krylov_max;
  nd_ = m.ndof();
  const std::size_t n = m.nodes();
  mass_.resize(nd_);
  for (std::size_t d = 0; d < nd_; ++d) mass_[d] = m.node_mass(static_cast<int>(d % n));
  {  // L = -d a / d x at rest; held columns dropped (held components are 0)
    std::vector<double> zero(nd_, 0.0);
    std::vector<Eigen::Triplet<double>> trip;
    m.accel_jacobian_triplets(zero.data(), trip);
    std::vector<Eigen::Triplet<double>> kept;
    kept.reserve(trip.size());
    for (const auto& e : trip)
      if (m.is_free(static_cast<std::size_t>(e.col()))) kept.emplace_back(e.row(), e.col(), -e.value());
    L_.resize(static_cast<Eigen::Index>(nd_), static_cast<Eigen::Index>(nd_));
    L_.setFromTriplets(kept.begin(), kept.end());
  }
  in_krylov_.assign(nd_, 0);
  for (std::size_t d = 0; d < nd_; ++d) in_krylov_[d] = m.is_free(d) ? 1 : 0;
  tr_.reset();
  route_ = "Lanczos (Krylov) on every component";
  TransformLayout lay;
  const ModelParams& p = m.params();
  if (!krylov_only && transform_layout(p, has_island(p, m.constraints().fixed_nodes()), false, lay)) {
    auto t = std::make_unique<Transform>();
    t->basis = std::make_unique<TransformBasis<double>>(p, lay);
    t->off = m.components() == 3 ? 2 * n : 0;
    t->field.assign(n, 0.0);
    t->c.resize(t->basis->modes());
    t->c2.resize(t->basis->modes());
    // check the basis against L on a random vertical field: L w = sum lambda_m c_m phi_m
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> U(-1, 1);
    Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nd_));
    for (std::size_t k = 0; k < n; ++k)
      if (m.is_free(t->off + k)) w[Eigen::Index(t->off + k)] = U(gen);
    const Eigen::VectorXd Lw = L_ * w;
    for (std::size_t k = 0; k < n; ++k) t->field[k] = w[Eigen::Index(t->off + k)];
    t->basis->to_modes(t->field.data(), t->c.data());
    for (std::size_t q = 0; q < t->c.size(); ++q) t->c[q] *= t->basis->lambda()[q];
    t->basis->from_modes(t->c.data(), t->field.data());
    double diff = 0, scale = 0;
    for (std::size_t k = 0; k < n; ++k) {
      diff = std::max(diff, std::abs(t->field[k] - Lw[Eigen::Index(t->off + k)]));
      scale = std::max(scale, std::abs(Lw[Eigen::Index(t->off + k)]));
    }
    if (diff <= 1e-10 * std::max(scale, 1e-300) || scale == 0) {
      for (std::size_t k = 0; k < n; ++k) in_krylov_[t->off + k] = 0;
      route_ = "vertical: " + t->basis->route() + ", exact per mode";
      route_ += m.components() == 3 ? "; in-plane: Lanczos (Krylov)" : "";
      tr_ = std::move(t);
    } else {
      route_ = "Lanczos (Krylov) on every component (the transform's lambda differ from the model's linearisation)";
    }
  }
  u_.setZero(static_cast<Eigen::Index>(nd_));
  w_.setZero(static_cast<Eigen::Index>(nd_));
  h_ = -1;
}

void LinearFunctions::set_step(double h, double shift) {
  h_ = h;
  shift_ = shift;
  if (!tr_) return;
  const auto& lam = tr_->basis->lambda();
  tr_->table.assign(7, std::vector<double>(lam.size()));
  for (int f = 0; f < 7; ++f)
    for (std::size_t q = 0; q < lam.size(); ++q)
      tr_->table[f][q] = trig_fn(static_cast<TrigFn>(f), filter_, h * h * (lam[q] - shift));
}

std::string LinearFunctions::route() const { return route_; }

void LinearFunctions::apply_L(const double* w, double* out) const {
  Eigen::Map<const Eigen::VectorXd> wv(w, static_cast<Eigen::Index>(nd_));
  Eigen::Map<Eigen::VectorXd> ov(out, static_cast<Eigen::Index>(nd_));
  ov = L_ * wv;
}

bool LinearFunctions::apply(const double* w, std::initializer_list<Request> req) {
  for (const auto& r : req) std::fill(r.out, r.out + nd_, 0.0);
  if (tr_) {
    const std::size_t n = tr_->field.size();
    std::copy(w + tr_->off, w + tr_->off + n, tr_->field.begin());
    tr_->basis->to_modes(tr_->field.data(), tr_->c.data());
    for (const auto& r : req) {
      const auto& tab = tr_->table[static_cast<int>(r.f)];
      for (std::size_t q = 0; q < tr_->c.size(); ++q) tr_->c2[q] = tab[q] * tr_->c[q];
      tr_->basis->from_modes(tr_->c2.data(), r.out + tr_->off);
    }
  }
  return krylov(w, req);
}

bool LinearFunctions::krylov(const double* w, std::initializer_list<Request> req) {
  const auto N = static_cast<Eigen::Index>(nd_);
  auto dotM = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    double s = 0;
    for (Eigen::Index d = 0; d < N; ++d) s += mass_[std::size_t(d)] * a[d] * b[d];
    return s;
  };
  for (Eigen::Index d = 0; d < N; ++d) w_[d] = in_krylov_[std::size_t(d)] ? w[d] : 0.0;
  const double nw = std::sqrt(dotM(w_, w_));
  if (nw == 0) return true;
  if (!std::isfinite(nw)) {  // a blown-up state: non-finite out, for the method's non-finite check
    for (const auto& r : req)
      for (Eigen::Index d = 0; d < N; ++d)
        if (in_krylov_[std::size_t(d)]) r.out[d] = nw;
    return true;
  }
  if (Q_.empty()) Q_.emplace_back(N);
  Q_[0] = w_ / nw;
  alpha_.clear();
  beta_.clear();
  const std::size_t nr = req.size();
  std::vector<Eigen::VectorXd> coef(nr), prev(nr);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
  auto coefficients = [&](int m) {
    Eigen::VectorXd dg(m), sub(std::max(m - 1, 1));
    for (int i = 0; i < m; ++i) dg[i] = alpha_[std::size_t(i)];
    for (int i = 0; i + 1 < m; ++i) sub[i] = beta_[std::size_t(i)];
    if (m == 1) {
      for (std::size_t r = 0; r < nr; ++r)
        coef[r] = Eigen::VectorXd::Constant(1, trig_fn(req.begin()[r].f, filter_, h_ * h_ * (dg[0] - shift_)));
      return;
    }
    es.computeFromTridiagonal(dg, sub.head(m - 1), Eigen::ComputeEigenvectors);
    const Eigen::MatrixXd& U = es.eigenvectors();
    for (std::size_t r = 0; r < nr; ++r) {
      Eigen::VectorXd fe(m);
      for (int i = 0; i < m; ++i)
        fe[i] = trig_fn(req.begin()[r].f, filter_, h_ * h_ * (std::max(0.0, es.eigenvalues()[i]) - shift_)) * U(0, i);
      coef[r] = U * fe;
    }
  };
  int m = 0;
  bool done = false;
  for (int j = 0; j < kmax_ && !done; ++j) {
    u_ = L_ * Q_[std::size_t(j)];
    ++matvecs_;
    for (Eigen::Index d = 0; d < N; ++d)
      if (!in_krylov_[std::size_t(d)]) u_[d] = 0;
    const double a = dotM(Q_[std::size_t(j)], u_);
    alpha_.push_back(a);
    for (int pass = 0; pass < 2; ++pass)  // full reorthogonalisation, twice is enough
      for (int i = 0; i <= j; ++i) u_ -= dotM(Q_[std::size_t(i)], u_) * Q_[std::size_t(i)];
    const double b = std::sqrt(dotM(u_, u_));
    m = j + 1;
    const double scale = std::abs(a) + (beta_.empty() ? 0.0 : beta_.back());
    const bool invariant = b <= 1e-14 * std::max(scale, 1e-300);
    if (invariant || m % 4 == 0) {
      coefficients(m);
      if (invariant) done = true;
      else {
        bool conv = m >= 8;
        for (std::size_t r = 0; r < nr && conv; ++r) {
          Eigen::VectorXd pv = Eigen::VectorXd::Zero(m);
          if (prev[r].size() > 0) pv.head(prev[r].size()) = prev[r];
          conv = (coef[r] - pv).norm() <= tol_ * (1 + coef[r].norm());
        }
        done = conv;
        prev = coef;
      }
    }
    if (done) break;
    beta_.push_back(b);
    if (Q_.size() <= std::size_t(j + 1)) Q_.emplace_back(N);
    Q_[std::size_t(j + 1)] = u_ / b;
  }
  kry_steps_ += m;
  if (!done) {
    msg_ = "Lanczos did not converge in integrator.krylov_max = " + std::to_string(kmax_) +
           " steps (h omega_max too large for the Krylov route; raise krylov_max or lower dt)";
    return false;
  }
  for (std::size_t r = 0; r < nr; ++r) {
    double* out = req.begin()[r].out;
    for (int i = 0; i < m; ++i) {
      const double c = nw * coef[r][i];
      const Eigen::VectorXd& q = Q_[std::size_t(i)];
      for (Eigen::Index d = 0; d < N; ++d)
        if (in_krylov_[std::size_t(d)]) out[d] += c * q[d];
    }
  }
  return true;
}

}  // namespace wavetank
