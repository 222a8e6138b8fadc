// The subcommands of `wavetank`. Each returns the process exit status:
// 0 success, 2 bad input (nothing written), 3 run unstable or failed (result
// written with its status), 1 other errors.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "models/scene.hpp"

namespace wavetank {

// Loads and validates a scene (integrator name and precision included); on
// error prints "wavetank: scene error: KEY: problem" and returns false.
bool load_checked(const std::string& path, const std::vector<std::string>& overrides, Scene& out);

struct SimulateArgs {
  std::string scene;
  std::vector<std::string> set;  // key=value overrides
  std::string integrator;        // empty: the scene's
  double dt = NAN, rtol = NAN, atol = NAN;  // NaN: the scene's
  std::string out;
  bool quiet = false;
};
int cmd_simulate(const SimulateArgs& a);
int cmd_validate(const std::string& scene, const std::vector<std::string>& set);
int cmd_integrators(bool json);

}  // namespace wavetank
