#include "run/modified_energy.hpp"

namespace wavetank {

ModifiedEnergyForm modified_energy_form(const std::string& integrator) {
  // the fused stepper performs symplectic Euler's operations in its order
  if (integrator == "symplectic_euler" || integrator == "symplectic_euler_fused") return ModifiedEnergyForm::kick_drift;
  if (integrator == "velocity_verlet") return ModifiedEnergyForm::verlet;
  return ModifiedEnergyForm::none;
}

std::string modified_energy_note(const std::string& integrator) {
  switch (modified_energy_form(integrator)) {
    case ModifiedEnergyForm::kick_drift:
      return "H + (dt/2) v.f(x): conserved by symplectic Euler (exactly on a linear undamped lattice, to O(dt^2) "
             "otherwise)";
    case ModifiedEnergyForm::verlet:
      return "H - (dt^2/8) f(x).M^-1 f(x): conserved by velocity Verlet (exactly on a linear undamped lattice, to "
             "O(dt^4) otherwise)";
    case ModifiedEnergyForm::none: break;
  }
  return "no column: " + integrator +
         " has no closed-form modified energy here (a higher-order symplectic method keeps H itself within O(dt^p) "
         "of its modified energy; a non-symplectic one conserves none)";
}

template <class T>
ModifiedEnergy<T>::ModifiedEnergy(const Model<T>& model, ModifiedEnergyForm form, double dt)
    : so_(form == ModifiedEnergyForm::none ? nullptr : model.second_order()), form_(form), dt_(dt) {
  if (so_) f_.assign(so_->ndof(), T(0));
}

template <class T>
double ModifiedEnergy<T>::operator()(const T* y, double h_energy) {
  const std::size_t nd = so_->ndof();
  so_->spring_forces(y, f_.data());
  double s = 0;
  if (form_ == ModifiedEnergyForm::kick_drift) {
    // held components have v = 0: they add nothing
    for (std::size_t d = 0; d < nd; ++d) s += static_cast<double>(y[nd + d]) * f_[d];
    return h_energy + 0.5 * dt_ * s;
  }
  // held components do not accelerate: only the free ones carry f . M^-1 f
  const std::size_t n = so_->nodes();
  for (std::size_t d = 0; d < nd; ++d)
    if (so_->is_free(d)) s += static_cast<double>(f_[d]) * f_[d] / so_->node_mass(static_cast<int>(d % n));
  return h_energy - 0.125 * dt_ * dt_ * s;
}

template class ModifiedEnergy<float>;
template class ModifiedEnergy<double>;

}  // namespace wavetank
