// The registry: every integrator the testbed knows, in one table.
#include "integrators/registry.hpp"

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
      own<SymplecticEuler>("symplectic_euler", 1, false, true,
                           "the paper's step: v += a dt, then x += v dt (kick-drift)"),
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
