// The paper's integrator, exactly as written there ("explicit Euler"; it
// updates velocity first, so it is semi-implicit / symplectic Euler):
//   a = (f(x) - gamma v + f_ext) / m;  v += a dt;  x += v dt
#pragma once
#include "integrators/fixed_step.hpp"

namespace wavetank {

template <class T>
class SymplecticEuler final : public FixedStepIntegrator<T> {
 public:
  std::string name() const override { return "symplectic_euler"; }

 protected:
  void allocate() override { a_.assign(this->nd_, T(0)); }
  bool step(double h) override {
    T* x = this->x();
    T* v = this->v();
    this->so_->accel(this->t_, x, v, a_.data());
    ++this->stats_.rhs_evals;
    const T dt = static_cast<T>(h);
    for (std::size_t d = 0; d < this->nd_; ++d) {
      v[d] += a_[d] * dt;
      x[d] += v[d] * dt;
    }
    return true;
  }

 private:
  AlignedVector<T> a_;
};

}  // namespace wavetank
