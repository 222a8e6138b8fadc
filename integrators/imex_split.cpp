// The IMEX split and its sparse Jacobian (imex_split.hpp).
#include "integrators/imex_split.hpp"

#include <algorithm>
#include <utility>

namespace wavetank {

void ImexSplit::init(const SecondOrderModel<double>& m) {
  m_ = &m;
  nd_ = m.ndof();
  const std::size_t n = m.nodes();
  inv_mass_.resize(nd_);
  rate_.resize(nd_);
  free_.resize(nd_);
  for (std::size_t d = 0; d < nd_; ++d) {
    free_[d] = m.is_free(d) ? 1 : 0;
    inv_mass_[d] = free_[d] ? 1.0 / m.node_mass(static_cast<int>(d % n)) : 0.0;
    rate_[d] = m.damping_rate(d);
  }
  f_.assign(nd_, 0.0);
  // the pattern: d a_s / d x (rows nd..2nd, columns 0..nd), I (rows 0..nd,
  // columns nd..2nd), every diagonal
  std::vector<double> zero(nd_, 0.0);
  m.accel_jacobian_triplets(zero.data(), trip_);
  const std::size_t N = 2 * nd_;
  std::vector<std::pair<long, long>> rc;
  rc.reserve(trip_.size() + 2 * N);
  for (const auto& e : trip_) rc.emplace_back(long(nd_) + e.row(), e.col());
  for (std::size_t d = 0; d < nd_; ++d) rc.emplace_back(long(d), long(nd_ + d));
  for (std::size_t i = 0; i < N; ++i) rc.emplace_back(long(i), long(i));
  std::sort(rc.begin(), rc.end());
  rc.erase(std::unique(rc.begin(), rc.end()), rc.end());
  row_ptr_.assign(N + 1, 0);
  col_idx_.resize(rc.size());
  for (std::size_t q = 0; q < rc.size(); ++q) {
    ++row_ptr_[std::size_t(rc[q].first) + 1];
    col_idx_[q] = rc[q].second;
  }
  for (std::size_t i = 0; i < N; ++i) row_ptr_[i + 1] += row_ptr_[i];
  auto slot = [&](long r, long c) {
    const auto b = col_idx_.begin() + row_ptr_[std::size_t(r)], e = col_idx_.begin() + row_ptr_[std::size_t(r) + 1];
    return long(std::lower_bound(b, e, c) - col_idx_.begin());
  };
  slot_.resize(trip_.size());
  for (std::size_t q = 0; q < trip_.size(); ++q) slot_[q] = slot(long(nd_) + trip_[q].row(), trip_[q].col());
  ident_slot_.resize(nd_);
  for (std::size_t d = 0; d < nd_; ++d) ident_slot_[d] = slot(long(d), long(nd_ + d));
}

void ImexSplit::implicit_rhs(const double* y, double* ydot) const {
  m_->spring_forces(y, f_.data());
  for (std::size_t d = 0; d < nd_; ++d) {
    ydot[d] = y[nd_ + d];
    ydot[nd_ + d] = f_[d] * inv_mass_[d];
  }
}

void ImexSplit::explicit_rhs(double t, const double* y, double* ydot) const {
  std::fill(f_.begin(), f_.end(), 0.0);
  m_->add_external_forces(t, f_.data());
  for (std::size_t d = 0; d < nd_; ++d) {
    ydot[d] = 0.0;
    ydot[nd_ + d] = f_[d] * inv_mass_[d] - rate_[d] * y[nd_ + d];
  }
}

void ImexSplit::jacobian(const double* y, std::vector<double>& values) {
  values.assign(col_idx_.size(), 0.0);
  m_->accel_jacobian_triplets(y, trip_);  // capacity kept: no allocation after the first call
  for (std::size_t q = 0; q < trip_.size(); ++q) values[std::size_t(slot_[q])] += trip_[q].value();
  for (std::size_t d = 0; d < nd_; ++d) values[std::size_t(ident_slot_[d])] = 1.0;
}

}  // namespace wavetank
