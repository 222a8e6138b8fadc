// exp::Session: the opening of an experiment's run() (experiment.hpp).
#pragma once
#include <string>

#include "experiments/common/experiment.hpp"

namespace wavetank::exp {

// What every experiment's run() opens with, made in the one order that is
// right: the command line (which may exit 2 before any work), then its output
// directory under the rules, then the checks. Used as
//   exp::Session session(argc, argv, kName, "what it measures");
//   auto& [a, out, check] = session;
struct Session {
  Session(int argc, char** argv, const std::string& name, const std::string& description,
          bool print_passes = false, const Options& options = {})
      : args(parse_args(argc, argv, name, description, options)), out(args), check(name, print_passes) {}
  Args args;
  Output out;
  Checks check;
};

}  // namespace wavetank::exp
