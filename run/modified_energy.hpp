// The modified (shadow) energy of a symplectic split method: the quantity the
// method conserves in place of H = T + V (docs/theory.md, "Modified energy").
// For a LINEAR undamped lattice each form below is an exact invariant of the
// discrete map (to round-off) and is positive definite exactly while every
// mode is inside the method's stability interval; for the nonlinear lattice it
// is conserved to O(dt^2) beyond H's own O(dt) swing (backward error analysis).
//   kick_drift (symplectic Euler, v += a dt then x += v dt):
//       H~ = H + (dt / 2) v . f(x)
//   verlet (velocity Verlet, kick-drift-kick, velocities at whole steps):
//       H~ = H - (dt^2 / 8) f(x) . M^-1 f(x)    (free components only)
// f is the conservative spring force (no damping, no external force). The
// other methods have no such closed form here: the higher-order symplectic
// compositions conserve a modified energy within O(dt^p) of H, so H itself
// is the best available; the non-symplectic methods conserve none.
// One place: the driver (its instability check and the series.csv column),
// paper_scene and the stability experiment all evaluate it through this.
#pragma once
#include <string>

#include "models/aligned.hpp"
#include "models/second_order_model.hpp"

namespace wavetank {

enum class ModifiedEnergyForm { none, kick_drift, verlet };

// The form for a registered integrator name (none for every other).
ModifiedEnergyForm modified_energy_form(const std::string& integrator);

// What meta.json says about the series' modified_energy column: its formula,
// or why the method has none.
std::string modified_energy_note(const std::string& integrator);

// Evaluates H~ for one model, form and step; owns a force buffer so repeated
// calls do not allocate. Cost: one spring-force evaluation.
template <class T>
class ModifiedEnergy {
 public:
  ModifiedEnergy() = default;
  ModifiedEnergy(const Model<T>& model, ModifiedEnergyForm form, double dt);
  // false: no modified energy (form none, or a first-order model)
  bool available() const { return so_ != nullptr; }
  // H~ at y = [x; v], given H at y (the caller has it already)
  double operator()(const T* y, double h_energy);

 private:
  const SecondOrderModel<T>* so_ = nullptr;
  ModifiedEnergyForm form_ = ModifiedEnergyForm::none;
  double dt_ = 0;
  AlignedVector<T> f_;
};

}  // namespace wavetank
