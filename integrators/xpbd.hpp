// XPBD (Macklin, Mueller & Chentanez 2016) on the spring-mass model: every
// spring a->b is a distance constraint C = l - L (l = |r|, r = D + u_b - u_a,
// L = s |D|, C formed without cancellation as in the model) with compliance
// alpha = 1 / (c f) (f its stiffness factor), so C^2 / (2 alpha) is the
// spring's energy exactly. One step of size h is `substeps` substeps of
// hs = h / substeps; each substep:
//   predict  x~ = x^n + hs m/m' v^n + hs^2 f_ext / m',   m' = m + hs gamma_node,
//   lambda_j = 0, then `iterations` sweeps over the springs, each
//     dlambda_j = (-C_j - at_j lambda_j - g_j grad C_j . (x - x^n))
//                 / ((1 + g_j) grad C_j W grad C_j^T + at_j),
//     lambda_j += dlambda_j,  x += W grad C_j^T dlambda_j,
//   with at_j = alpha_j / hs^2, W = diag(1 / m') (0 on held components),
//   g_j = alpha_j beta / hs the XPBD damping term of a spring damping beta
//   (integrator.spring_damping, default 0: the model has none);
//   v = (x - x^n) / hs.
// Gauss-Seidel (xpbd) applies each correction at once, in the model's spring
// order; Jacobi (xpbd_jacobi) computes every dlambda_j from the same x and
// applies them together, each denominator's grad C W grad C^T raised to its
// Gershgorin row bound (jacobi_sweep), which makes the sweep convergent
// without changing its fixed point or its soft-spring limit.
// The medium's damping gamma v is XPBD's damping term of one more constraint
// per component, C = x - x^n with zero stiffness (alpha -> infinity): its
// converged multiplier is -hs^2 gamma v. It is linear, so it is eliminated
// exactly into the effective mass m' = m + hs gamma and the predictor above.
// What the iteration converges to (iterations -> infinity, if it converges):
// a fixed point has dlambda_j = 0, i.e. C_j(x) + at_j lambda_j = 0 for every
// spring (with g_j terms for beta > 0), and
//   M' (x - x~) = sum over sweeps k of grad C_j(x^(k))^T dlambda_j^(k),
// the gradients taken at the iterates where each increment was applied.
// Backward Euler (M' (x - x~) = hs^2 f(x), the implicit Euler step of the
// model with the damping implicit) needs grad C_j(x)^T lambda_j at the limit
// instead; the difference is the primal residual XPBD neglects,
//   r = sum_k (grad C_j(x^(k)) - grad C_j(x))^T dlambda_j^(k),
// which vanishes for constraints with constant gradients and here is the
// turning of the bonds during the iteration: x^(k) - x = O(hs^2 |a|) and
// dlambda = O(hs^2 |f|) give |r| = O(hs^4), against O(hs^2) for the step.
// So XPBD converges to backward Euler up to O(hs^4) per substep (not to it
// exactly): first order, like backward Euler, for any compliance. With a
// fixed number of sweeps and hs -> 0 the first sweep is an explicit kick at
// x~ (at_j >> grad C W grad C^T) and later sweeps add O(hs^4): still first
// order. Held components have W = 0; moving objects are imposed by the
// driver between steps, as for every method.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "integrators/fixed_step.hpp"
#include "models/grid.hpp"

namespace wavetank {

// Option defaults (the registry row declares the same keys with these values).
struct XpbdDefaults {
  static constexpr long long substeps = 1;
  static constexpr long long iterations = 20;
  static constexpr double spring_damping = 0.0;
};

template <class T>
class Xpbd : public FixedStepIntegrator<T> {
 public:
  explicit Xpbd(bool jacobi) : jacobi_(jacobi) {}
  std::string name() const override { return jacobi_ ? "xpbd_jacobi" : "xpbd"; }

 protected:
  void allocate() override {
    const auto& m = *this->so_;
    const ModelParams& p = m.params();
    substeps_ = static_cast<int>(this->cfg_.integer("substeps", XpbdDefaults::substeps));
    iterations_ = static_cast<int>(this->cfg_.integer("iterations", XpbdDefaults::iterations));
    beta_ = this->cfg_.number("spring_damping", XpbdDefaults::spring_damping);
    nc_ = m.components();
    n_ = m.nodes();
    springs_.clear();
    for_each_spring(p, [&](const Spring& sp) {
      const double Dn = std::sqrt(sp.dx * sp.dx + sp.dy * sp.dy);
      springs_.push_back({sp.a, sp.b, sp.dx, sp.dy, Dn, p.s * Dn, 1.0 / (p.c * sp.factor)});
    });
    free_.resize(this->nd_);
    mass_.resize(this->nd_);
    for (std::size_t d = 0; d < this->nd_; ++d) {
      free_[d] = m.is_free(d);
      mass_[d] = m.node_mass(static_cast<int>(d % n_));
    }
    x0_.assign(this->nd_, T(0));
    fext_.assign(this->nd_, T(0));
    dx_.assign(jacobi_ ? this->nd_ : 0, T(0));
    geo_.resize(jacobi_ ? springs_.size() : 0);
    bound_.assign(jacobi_ ? n_ : 0, 0.0);
    lambda_.assign(springs_.size(), 0.0);
    w_.assign(this->nd_, 0.0);
    wn_.assign(n_, 0.0);
    w_h_ = -1;
  }

  bool step(double h) override {
    const double hs = h / substeps_;
    if (hs != w_h_) {  // effective inverse masses 1 / (m + hs gamma) (damping_rate = gamma / m)
      for (std::size_t d = 0; d < this->nd_; ++d)
        w_[d] = free_[d] ? 1.0 / (mass_[d] * (1.0 + hs * this->so_->damping_rate(d))) : 0.0;
      for (std::size_t k = 0; k < n_; ++k) {  // per node: the free components share one mass
        wn_[k] = 0;
        for (int c = 0; c < nc_; ++c) wn_[k] = std::max(wn_[k], w_[c * n_ + k]);
      }
      w_h_ = hs;
    }
    T* x = this->x();
    T* v = this->v();
    double t = this->t_;
    for (int sub = 0; sub < substeps_; ++sub) {
      std::fill(fext_.begin(), fext_.end(), T(0));
      this->so_->add_external_forces(t + hs, fext_.data());  // at the end of the substep, as backward Euler
      for (std::size_t d = 0; d < this->nd_; ++d) {
        x0_[d] = x[d];
        if (!free_[d]) continue;
        x[d] += static_cast<T>(hs * w_[d] * (mass_[d] * double(v[d]) + hs * double(fext_[d])));
      }
      std::fill(lambda_.begin(), lambda_.end(), 0.0);
      const double ih2 = 1.0 / (hs * hs);
      for (int it = 0; it < iterations_; ++it) {
        if (jacobi_) jacobi_sweep(x, ih2, hs);
        else
          for (std::size_t j = 0; j < springs_.size(); ++j) {
            const Geo g = geometry(springs_[j], x);
            update(springs_[j], g, lambda_[j], x, g.wsum, ih2, hs);
          }
      }
      for (std::size_t d = 0; d < this->nd_; ++d) v[d] = static_cast<T>((double(x[d]) - double(x0_[d])) / hs);
      t += hs;
    }
    // a sweep visits every spring once, as one force evaluation does
    this->stats_.nonlin_iters += static_cast<long>(substeps_) * iterations_;
    this->stats_.rhs_evals += static_cast<long>(substeps_) * iterations_;
    return true;
  }

 private:
  struct Link {
    int a, b;
    double Dx, Dy, Dn, L, alpha;
  };
  // One constraint at x: components, unit gradient n (d C / d u_b = n = -d C / d u_a), C,
  // grad C . (x - x^n), grad C W grad C^T, |n| over the free components at a and at b.
  struct Geo {
    std::size_t ia[3], ib[3];
    int comps[3];
    int nk = 0;
    double n[3] = {0, 0, 0};
    double C = 0, gdx = 0, wsum = 0, ga = 0, gb = 0;
    bool ok = false;
  };
  Geo geometry(const Link& s, const T* x) const {
    Geo g;
    double d[3] = {0, 0, 0}, d0[3] = {0, 0, 0};
    for (int c = 0; c < nc_; ++c) {
      const int comp = nc_ == 1 ? 2 : c;
      g.ia[g.nk] = c * n_ + s.a;
      g.ib[g.nk] = c * n_ + s.b;
      g.comps[g.nk] = comp;
      d[comp] = double(x[g.ib[g.nk]]) - double(x[g.ia[g.nk]]);
      d0[comp] = double(x0_[g.ib[g.nk]]) - double(x0_[g.ia[g.nk]]);
      ++g.nk;
    }
    const double r[3] = {s.Dx + d[0], s.Dy + d[1], d[2]};
    const double l = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    if (!(l > 0)) return g;
    // l - L without cancellation: (2 D.d + |d|^2) / (l + |D|) + (|D| - L)
    g.C = (2 * (s.Dx * d[0] + s.Dy * d[1]) + d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / (l + s.Dn) + (s.Dn - s.L);
    for (int q = 0; q < g.nk; ++q) {
      const double nq = r[g.comps[q]] / l;
      g.n[q] = nq;
      g.wsum += (w_[g.ia[q]] + w_[g.ib[q]]) * nq * nq;
      g.gdx += nq * (d[g.comps[q]] - d0[g.comps[q]]);
      if (w_[g.ia[q]] > 0) g.ga += nq * nq;
      if (w_[g.ib[q]] > 0) g.gb += nq * nq;
    }
    g.ga = std::sqrt(g.ga);
    g.gb = std::sqrt(g.gb);
    g.ok = true;
    return g;
  }
  // dlambda with the denominator's grad C W grad C^T replaced by `wsum`, applied to `out`
  void update(const Link& s, const Geo& g, double& lambda, T* out, double wsum, double ih2, double hs) {
    if (!g.ok) return;
    const double at = s.alpha * ih2;
    const double gd = s.alpha * beta_ / hs;
    const double den = (1 + gd) * wsum + at;
    if (!(den > 0)) return;
    const double dl = (-g.C - at * lambda - gd * g.gdx) / den;
    lambda += dl;
    for (int q = 0; q < g.nk; ++q) {
      out[g.ia[q]] -= static_cast<T>(w_[g.ia[q]] * g.n[q] * dl);
      out[g.ib[q]] += static_cast<T>(w_[g.ib[q]] * g.n[q] * dl);
    }
  }
  // Jacobi: every dlambda from the same x, its denominator's grad C W grad C^T
  // bounded by the row sum of |grad C_j W grad C_k^T| over the springs k
  // sharing a node (<= w_a |n_j|_a S_a + w_b |n_j|_b S_b, S = sum of |n_k|
  // at the node): the iteration matrix then has spectral radius < 1
  // (2 D - A > 0), and for soft springs (alpha~ dominating) the step is
  // unchanged to first order.
  void jacobi_sweep(T* x, double ih2, double hs) {
    std::fill(bound_.begin(), bound_.end(), 0.0);
    for (std::size_t j = 0; j < springs_.size(); ++j) {
      geo_[j] = geometry(springs_[j], x);
      bound_[springs_[j].a] += geo_[j].ga;
      bound_[springs_[j].b] += geo_[j].gb;
    }
    std::fill(dx_.begin(), dx_.end(), T(0));
    for (std::size_t j = 0; j < springs_.size(); ++j) {
      const Link& s = springs_[j];
      const Geo& g = geo_[j];
      const double wsum = wn_[s.a] * g.ga * bound_[s.a] + wn_[s.b] * g.gb * bound_[s.b];
      update(s, g, lambda_[j], dx_.data(), std::max(wsum, g.wsum), ih2, hs);
    }
    for (std::size_t d = 0; d < this->nd_; ++d) x[d] += dx_[d];
  }

  bool jacobi_;
  int substeps_ = 1, iterations_ = 1, nc_ = 3;
  double beta_ = 0;
  std::size_t n_ = 0;
  std::vector<Link> springs_;
  std::vector<Geo> geo_;
  std::vector<bool> free_;
  std::vector<double> mass_, lambda_, w_, wn_, bound_;
  AlignedVector<T> x0_, fext_, dx_;
  double w_h_ = -1;
};

template <class T>
class XpbdGaussSeidel final : public Xpbd<T> {
 public:
  XpbdGaussSeidel() : Xpbd<T>(false) {}
};

template <class T>
class XpbdJacobi final : public Xpbd<T> {
 public:
  XpbdJacobi() : Xpbd<T>(true) {}
};

}  // namespace wavetank
