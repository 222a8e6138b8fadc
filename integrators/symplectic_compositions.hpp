// Fourth-order symplectic splittings of y = [x; v],
//   x' = v,  v' = a_c(t, x) - C v,   a_c = (f(x) + f_ext(t)) / m, C = diag(gamma / m),
// split into two exactly solvable flows:
//   A(tau): the drift with the damping, x' = v, v' = -C v, solved exactly:
//           v <- e^{-C tau} v after x += (1 - e^{-C tau}) / C v
//           (x += tau v where C = 0; expm1 keeps the small-C limit exact);
//   B(tau): the kick v += tau a_c(t, x) (x fixed).
// The damping is thus an exactly integrated sub-flow of the splitting, not a
// term bolted onto the kick. With B = (0, g(x)) and A linear in v the
// Runge-Kutta-Nystrom structure survives the damping: [B,[B,A]] = (0, -2 g' g)
// depends on x alone, so [B,[B,[B,A]]] = 0 and the RKN order conditions (the
// reduced set) are the ones that apply.
// Each step is the palindrome B(b_1 h) A(a_1 h) B(b_2 h) ... A(a_1 h) B(b_1 h):
//   yoshida4      Yoshida (1990) / Forest & Ruth (1990) triple jump of
//                 velocity Verlet, w1 = 1 / (2 - 2^(1/3)), w0 = 1 - 2 w1:
//                 a = (w1, w0, w1), b = (w1/2, (w1+w0)/2, (w0+w1)/2, w1/2);
//                 3 force evaluations per step (the last kick's is the next
//                 step's first: FSAL), order 4.
//   blanes_moan4  Blanes & Moan (2002), SRKN_6^b: an RKN splitting
//                 optimised for small error constants, 6 force evaluations
//                 per step (FSAL), order 4.
// Both are symmetric; for gamma = 0 symplectic, with damping conformally
// symplectic (every sub-flow contracts the symplectic form by e^{-C tau}).
// Kicks are evaluated at the time reached by the drifts before them.
#pragma once
#include <cmath>
#include <vector>

#include "integrators/fixed_step.hpp"

namespace wavetank {

// The palindromic coefficient list of one splitting (first half and the
// middle; the second half is the mirror image).
struct Splitting {
  std::vector<double> a;  // drifts A(a_i h), i = 1..s
  std::vector<double> b;  // kicks B(b_i h), i = 1..s+1 (b_1 before a_1, b_{s+1} after a_s)
};

Splitting yoshida4_splitting();
Splitting blanes_moan4_splitting();

template <class T>
class SplittingIntegrator : public KickDriftIntegrator<T> {
 public:
  explicit SplittingIntegrator(Splitting s) : s_(std::move(s)) {}

 protected:
  void allocate() override {
    KickDriftIntegrator<T>::allocate();
    tables_h_ = -1;
  }
  bool step(double h) override {
    if (h != tables_h_) make_tables(h);
    const std::size_t n = this->nd_;
    T* x = this->x();
    T* v = this->v();
    const auto& m = *this->so_;
    double t = this->t_;
    // FSAL: the first kick's acceleration is the previous step's last one
    // unless the caller changed the state (reset) or objects may have moved it
    this->first_kick_accel(t, x);
    const std::size_t s = s_.a.size();
    for (std::size_t i = 0; i < s; ++i) {
      const T kb = static_cast<T>(s_.b[i] * h);
      for (std::size_t d = 0; d < n; ++d) v[d] += kb * this->a_[d];
      const T* ax = drift_x_[i].data();
      const T* av = drift_v_[i].data();
      for (std::size_t d = 0; d < n; ++d) {
        x[d] += ax[d] * v[d];
        v[d] *= av[d];
      }
      t += s_.a[i] * h;
      m.accel(t, x, this->zero_.data(), this->a_.data());
      ++this->stats_.rhs_evals;
    }
    const T kb = static_cast<T>(s_.b[s] * h);
    for (std::size_t d = 0; d < n; ++d) v[d] += kb * this->a_[d];
    this->have_a_ = true;
    return true;
  }

 private:
  // per drift i and dof: (1 - e^{-C a_i h}) / C and e^{-C a_i h}
  void make_tables(double h) {
    const std::size_t n = this->nd_, s = s_.a.size();
    drift_x_.assign(s, AlignedVector<T>(n));
    drift_v_.assign(s, AlignedVector<T>(n));
    for (std::size_t i = 0; i < s; ++i) {
      const double tau = s_.a[i] * h;
      for (std::size_t d = 0; d < n; ++d) {
        const double r = this->rate_[d];
        drift_x_[i][d] = static_cast<T>(r > 0 ? -std::expm1(-r * tau) / r : tau);
        drift_v_[i][d] = static_cast<T>(std::exp(-r * tau));
      }
    }
    tables_h_ = h;
  }

  Splitting s_;
  std::vector<AlignedVector<T>> drift_x_, drift_v_;
  double tables_h_ = -1;
};

template <class T>
class Yoshida4 final : public SplittingIntegrator<T> {
 public:
  Yoshida4() : SplittingIntegrator<T>(yoshida4_splitting()) {}
  std::string name() const override { return "yoshida4"; }
};

template <class T>
class BlanesMoan4 final : public SplittingIntegrator<T> {
 public:
  BlanesMoan4() : SplittingIntegrator<T>(blanes_moan4_splitting()) {}
  std::string name() const override { return "blanes_moan4"; }
};

inline Splitting yoshida4_splitting() {
  const double w1 = 1.0 / (2.0 - std::cbrt(2.0)), w0 = 1.0 - 2.0 * w1;
  return {{w1, w0, w1}, {0.5 * w1, 0.5 * (w1 + w0), 0.5 * (w0 + w1), 0.5 * w1}};
}

inline Splitting blanes_moan4_splitting() {
  // Blanes & Moan, J. Comput. Appl. Math. 142 (2002), Table 3, SRKN_6^b
  const double b1 = 0.0829844064174052, b2 = 0.396309801498368, b3 = -0.0390563049223486;
  const double b4 = 1.0 - 2.0 * (b1 + b2 + b3);
  const double a1 = 0.245298957184271, a2 = 0.604872665711080, a3 = 0.5 - (a1 + a2);
  return {{a1, a2, a3, a3, a2, a1}, {b1, b2, b3, b4, b3, b2, b1}};
}

}  // namespace wavetank
