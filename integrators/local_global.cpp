// The local-global step (local_global.hpp).
#include "integrators/local_global.hpp"

#include <cmath>

#include "models/grid.hpp"

namespace wavetank {

struct LocalGlobal::Factor {
  double h = 0;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt;
  std::vector<double> mprime;  // M' per dof (1 on held ones)
};

LocalGlobal::LocalGlobal() = default;
LocalGlobal::~LocalGlobal() = default;

void LocalGlobal::allocate() {
  const auto& m = *so_;
  const ModelParams& p = m.params();
  iterations_ = static_cast<int>(cfg_.integer("iterations", LocalGlobalDefaults::iterations));
  nc_ = m.components();
  n_ = m.nodes();
  springs_.clear();
  for_each_spring(p, [&](const Spring& sp) {
    const double Dn = std::sqrt(sp.dx * sp.dx + sp.dy * sp.dy);
    springs_.push_back({sp.a, sp.b, sp.dx, sp.dy, p.s * Dn, p.c * sp.factor});
  });
  free_.resize(nd_);
  mass_.resize(nd_);
  rate_.resize(nd_);
  for (std::size_t d = 0; d < nd_; ++d) {
    free_[d] = m.is_free(d);
    mass_[d] = m.node_mass(static_cast<int>(d % n_));
    rate_[d] = m.damping_rate(d);
  }
  const auto N = static_cast<Eigen::Index>(nd_);
  rhs_.setZero(N);
  u_.setZero(N);
  base_.setZero(N);
  x0_.assign(nd_, 0.0);
  fext_.assign(nd_, 0.0);
  cache_.clear();
}

LocalGlobal::Factor* LocalGlobal::factor_for(double h) {
  // the driver's steps are t_land + k dt: a last step of a segment can be dt
  // up to rounding (1 ulp); a matrix for h (1 + 1e-12) differs from the one
  // for h by less than its own factorisation's round-off, so it is reused
  for (auto& f : cache_)
    if (std::abs(f->h - h) <= 1e-12 * h) return f.get();
  auto f = std::make_unique<Factor>();
  f->h = h;
  f->mprime.assign(nd_, 1.0);
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(nd_ + 4 * springs_.size() * nc_);
  for (std::size_t d = 0; d < nd_; ++d) {
    if (free_[d]) f->mprime[d] = mass_[d] * (1.0 + h * rate_[d]);
    trip.emplace_back(int(d), int(d), f->mprime[d]);
  }
  const double h2 = h * h;
  for (const auto& s : springs_)
    for (int c = 0; c < nc_; ++c) {
      const int ia = static_cast<int>(c * n_ + s.a), ib = static_cast<int>(c * n_ + s.b);
      const double k = h2 * s.k;
      if (free_[ia]) trip.emplace_back(ia, ia, k);
      if (free_[ib]) trip.emplace_back(ib, ib, k);
      if (free_[ia] && free_[ib]) {
        trip.emplace_back(ia, ib, -k);
        trip.emplace_back(ib, ia, -k);
      }
    }
  Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(nd_), static_cast<Eigen::Index>(nd_));
  A.setFromTriplets(trip.begin(), trip.end());
  f->llt.compute(A);
  ++stats_.jac_evals;
  if (f->llt.info() != Eigen::Success) return nullptr;
  if (cache_.size() >= 2) cache_.erase(cache_.begin());  // keep the most recent two
  cache_.push_back(std::move(f));
  return cache_.back().get();
}

bool LocalGlobal::step(double h) {
  Factor* F = factor_for(h);
  if (!F) {
    ++stats_.failures;
    fail_ = {OutcomeStatus::convergence_failure, "sparse Cholesky of M' + h^2 L failed (not positive definite)"};
    return false;
  }
  double* x = this->x();
  double* v = this->v();
  std::fill(fext_.begin(), fext_.end(), 0.0);
  so_->add_external_forces(t_ + h, fext_.data());
  // base = M' x~ (free), the held value (held)
  for (std::size_t d = 0; d < nd_; ++d) {
    x0_[d] = x[d];
    base_[Eigen::Index(d)] = free_[d] ? F->mprime[d] * x[d] + h * (mass_[d] * v[d] + h * fext_[d]) : x[d];
    u_[Eigen::Index(d)] = free_[d] ? base_[Eigen::Index(d)] / F->mprime[d] : x[d];  // start at x~
  }
  const double h2 = h * h;
  for (int it = 0; it < iterations_; ++it) {
    rhs_ = base_;
    for (const auto& s : springs_) {
      double d[3] = {0, 0, 0};
      for (int c = 0; c < nc_; ++c) {
        const int comp = nc_ == 1 ? 2 : c;
        d[comp] = u_[Eigen::Index(c * n_ + s.b)] - u_[Eigen::Index(c * n_ + s.a)];
      }
      const double r[3] = {s.Dx + d[0], s.Dy + d[1], d[2]};
      const double l = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      const double sc = l > 0 ? s.L / l : 0.0;
      const double D[3] = {s.Dx, s.Dy, 0.0};
      for (int c = 0; c < nc_; ++c) {
        const int comp = nc_ == 1 ? 2 : c;
        const double e = h2 * s.k * (sc * r[comp] - D[comp]);  // h^2 k (d_s - D_s)
        const auto ia = Eigen::Index(c * n_ + s.a), ib = Eigen::Index(c * n_ + s.b);
        const bool fa = free_[std::size_t(ia)], fb = free_[std::size_t(ib)];
        if (fb) rhs_[ib] += e + (fa ? 0.0 : h2 * s.k * u_[ia]);
        if (fa) rhs_[ia] += -e + (fb ? 0.0 : h2 * s.k * u_[ib]);
      }
    }
    u_ = F->llt.solve(rhs_);
  }
  stats_.nonlin_iters += iterations_;
  stats_.lin_iters += iterations_;
  stats_.rhs_evals += iterations_;  // a local step visits every spring once, as one force evaluation does
  for (std::size_t d = 0; d < nd_; ++d) {
    x[d] = u_[Eigen::Index(d)];
    v[d] = free_[d] ? (x[d] - x0_[d]) / h : v[d];
  }
  return true;
}

}  // namespace wavetank
