// The registry: every integrator the testbed knows, in one table.
#include "integrators/registry.hpp"

#include "integrators/explicit_methods.hpp"
#include "integrators/implicit_methods.hpp"
#include "integrators/symplectic_euler.hpp"

namespace wavetank {

const char* to_string(OutcomeStatus s) {
  switch (s) {
    case OutcomeStatus::ok: return "ok";
    case OutcomeStatus::step_limit: return "step_limit";
    case OutcomeStatus::convergence_failure: return "convergence_failure";
    case OutcomeStatus::non_finite: return "non_finite";
    case OutcomeStatus::library_error: return "library_error";
  }
  return "?";
}

namespace {
template <template <class> class M>
IntegratorInfo own(std::string name, int order, bool implicit, bool symplectic, std::string summary,
                   bool with_float = true) {
  IntegratorInfo info{std::move(name), order, implicit, false, symplectic, "wavetank", std::move(summary),
                      [] { return std::unique_ptr<Integrator<double>>(new M<double>()); }, {}};
  if (with_float) info.make_float = [] { return std::unique_ptr<Integrator<float>>(new M<float>()); };
  return info;
}
}  // namespace

const std::vector<IntegratorInfo>& integrator_registry() {
  static const std::vector<IntegratorInfo> table = {
      own<ForwardEuler>("forward_euler", 1, false, false, "explicit Euler on y = [x; v]: y += dt f(y)"),
      own<SymplecticEuler>("symplectic_euler", 1, false, true,
                           "the paper's step: v += a dt, then x += v dt (kick-drift)"),
      own<VelocityVerlet>("velocity_verlet", 2, false, true,
                          "kick-drift-kick; damping split off exactly (Strang), so 2nd order with gamma > 0"),
      own<RungeKutta4>("rk4", 4, false, false, "classic 4-stage Runge-Kutta on y = [x; v]"),
      own<BackwardEuler>("backward_euler", 1, true, false,
                         "Newton on v1 with sparse LDLT of M + dt gamma - dt^2 K (Eigen, pattern analysed once)"),
      own<ImplicitMidpoint>("implicit_midpoint", 2, true, true,
                            "Newton on the midpoint velocity, sparse LDLT of M + dt/2 gamma - dt^2/4 K (Eigen)"),
  };
  return table;
}

const IntegratorInfo* find_integrator(const std::string& name) {
  for (const auto& i : integrator_registry())
    if (i.name == name) return &i;
  return nullptr;
}

std::string integrator_names() {
  std::string s;
  for (const auto& i : integrator_registry()) s += (s.empty() ? "" : ", ") + i.name;
  return s;
}

template <>
std::unique_ptr<Integrator<double>> make_integrator<double>(const std::string& name) {
  const auto* info = find_integrator(name);
  if (!info) throw std::invalid_argument("unknown integrator '" + name + "'; known: " + integrator_names());
  return info->make_double();
}

template <>
std::unique_ptr<Integrator<float>> make_integrator<float>(const std::string& name) {
  const auto* info = find_integrator(name);
  if (!info) throw std::invalid_argument("unknown integrator '" + name + "'; known: " + integrator_names());
  if (!info->make_float) throw std::invalid_argument("integrator '" + name + "' runs in double precision only");
  return info->make_float();
}

}  // namespace wavetank
