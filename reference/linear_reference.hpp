// Linear references on the scene's grid, evaluated at any time without
// stepping (docs/theory.md s.2, s.3, s.6):
//   lattice   exact solution of the linearised pre-tensioned lattice
//             (s < 1), per mode c'' + g c' + lambda c = 0 in closed form;
//   scheme    the exact per-mode solution of the paper's symplectic Euler on
//             that lattice, taking the driver's very steps (run/schedule.hpp);
//   membrane  the continuum linear wave equation u_tt + g u_t = c0^2 lap u,
//             omega = c0 |k| with the continuum wavenumbers of the same
//             transform (c0 = h sqrt(3 c (1-s)/m) with diagonals);
//   water     linear gravity-capillary waves, omega^2 = (g k + sigma/rho k^3)
//             tanh(k d), in metres and seconds through WaterMapping, with
//             the lattice's conventions: the model's damping on every mode
//             and the k = 0 mode kept (like with like).
// Damping: every kind damps every mode at the rate g the scene's model states
// in its registry row (ModelInfo::damping: gamma/m for the spring mass, whose
// half-cell edge nodes carry half mass and half damping, the mirror-consistent
// choice; gamma for the wave equation, alpha for iWave, 0 for shallow water).
// Initial heights/velocities come from the scene's position/velocity
// disturbances (Gaussian tables of models/forcing.hpp, z component); later
// disturbances are superposed from their own times.
#pragma once
#include <complex>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "models/scene.hpp"
#include "reference/dispersion.hpp"
#include "reference/modal_basis.hpp"
#include "run/schedule.hpp"

namespace wavetank {

enum class ReferenceKind { lattice, scheme, membrane, water, ocean };
const char* to_string(ReferenceKind k);
bool parse_reference_kind(const std::string& s, ReferenceKind& out);

// Grid units -> physical units for the water reference. Lengths: metres_per_h
// metres per grid step h. Times: seconds_per_unit seconds per scene time
// unit; 0 = matched so that the scene's lattice (s < 1) has the phase speed
// of water at wavelength match_wavelength_h grid steps (default: 2 pi times
// the first disturbance radius, the bump's dominant scale), i.e.
//   seconds_per_unit = omega_lattice(k) / omega_water(k / metres_per_h * h).
struct WaterMapping {
  double metres_per_h = 0.01;
  double seconds_per_unit = 0;
  double depth_m = 0.5;
  double match_wavelength_h = 0;
  WaterConstants water;
};

// The water constants a scene declares (water.g, water.sigma_over_rho; rho
// 1000 kg/m^3 with sigma = sigma_over_rho rho: only the ratio enters any
// water relation), and the mapping with them and bathymetry.depth as the
// depth in metres (metres_per_h, seconds_per_unit at their defaults): what
// every water reference of the tool uses for a scene.
WaterConstants water_constants(const Scene& scene);
WaterMapping water_mapping(const Scene& scene);

// Scene checks shared by every linear kind; throws SceneError naming the key.
void check_linear_scene(const Scene& scene, ReferenceKind kind);
// The basis a scene needs: a transform where one diagonalises the lattice,
// else the eigen route (lattice/scheme only).
std::unique_ptr<ModalBasis> make_basis(const Scene& scene, ReferenceKind kind, bool force_eigen = false);

class LinearReference {
 public:
  // force_eigen: use the eigen route even where a transform applies (tests).
  LinearReference(const Scene& scene, ReferenceKind kind, const WaterMapping& water = {}, bool force_eigen = false);
  ~LinearReference();
  // Replaces the scene's disturbances by this state (all nodes) at t = 0.
  void set_initial_state(const double* x0, const double* v0);
  // heights z and vertical velocities vz (per scene time unit) on all nodes
  // at scene time t; for `scheme`, calls must come in non-decreasing t (it
  // steps its modal state forward through the driver's steps) or restart.
  void state_at(double t, double* z, double* vz);
  ReferenceKind kind() const { return kind_; }
  const ModalBasis& basis() const { return *basis_; }
  // omega^2 (per scene time unit^2) and damping rate used for mode j
  double mode_lambda(std::size_t j) const { return lambda_[j]; }
  double damping_rate() const { return g_; }
  nlohmann::json describe() const;

 private:
  struct Group {  // disturbances applied at one time, in mode space
    double t;
    std::vector<std::complex<double>> q, v;
  };
  void advance_scheme(double t);

  Scene scene_;
  ReferenceKind kind_;
  WaterMapping water_;
  std::unique_ptr<ModalBasis> basis_;
  std::vector<double> lambda_;
  double g_ = 0;
  std::vector<Group> groups_;
  nlohmann::json info_;
  // scheme cursor: the driver's clock and the segment it has not applied yet
  std::unique_ptr<StepClock> clock_;
  Segment seg_;
  bool have_seg_ = false;
  double t_cur_ = -1;
  std::size_t next_group_ = 0;
  std::vector<std::complex<double>> cq_, cv_;
  std::vector<std::complex<double>> tq_, tv_;
};

}  // namespace wavetank
