// One explicit table of every integrator: name -> factory and properties.
// The same names are used on the command line, in CSV columns and legends.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "integrators/integrator.hpp"
#include "models/keys.hpp"

namespace wavetank {

struct IntegratorInfo {
  std::string name;
  int order;             // classical order of accuracy
  bool implicit;
  bool adaptive;         // error-controlled step size (uses rtol/atol)
  bool symplectic;
  bool second_order;     // needs the split y = [x; v] (refused for first-order models)
  std::string library;   // "wavetank", "sundials", "gsl"
  std::string summary;
  std::function<std::unique_ptr<Integrator<double>>()> make_double;
  std::function<std::unique_ptr<Integrator<float>>()> make_float;  // empty when double only
  // Largest first-order system it accepts (a dense Jacobian); 0 = no limit.
  std::size_t max_unknowns = 0;
  // Its options: the keys of the scene's [integrator] table (an unknown key
  // there is refused naming it), stored in Scene::integrator_options and
  // handed to init() in IntegratorConfig::options.
  std::vector<Key<Scene>> keys;
  // Exact in time for the linear lattice (the trigonometric method): its
  // order shows only on a nonlinear problem.
  bool exact_linear = false;
};

// Refuses, before any work, a scene this method cannot run (unknown name,
// float precision for a double-only method, a first-order model for a
// second-order split, a system larger than its dense solver takes): throws
// SceneError naming the key.
void check_integrator_for(const IntegratorInfo* info, const std::string& name, const Scene& scene,
                          std::size_t state_size, bool second_order_model);

const std::vector<IntegratorInfo>& integrator_registry();
// nullptr when unknown
const IntegratorInfo* find_integrator(const std::string& name);
// comma-separated list of names (for messages)
std::string integrator_names();

template <class T>
std::unique_ptr<Integrator<T>> make_integrator(const std::string& name);

}  // namespace wavetank
