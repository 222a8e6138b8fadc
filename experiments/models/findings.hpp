// The models experiment's findings from every run's measured error and cost
// (main.cpp runs the scenes): the invariants the physics fixes, and the
// cheapest model per scene and error level, measured against what `wavetank
// advise` predicts.
#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "experiments/common/experiment.hpp"

namespace wavetank::models_exp {

// One completed run: its scene, its setup's label, grid step (metres),
// measured and predicted relative error, cost (wall s per simulated s).
struct Ran {
  std::string scene, label;
  double h, measured, predicted, cost;
};
// (scene, setup label) -> the errors of its completed runs, in the order of h
using ErrorsByH = std::map<std::pair<std::string, std::string>, std::vector<double>>;

// What the physics fixes: the paper's s = 1 lattice misses linear waves,
// spectral iWave and the dam breaks converge, a linear model's measured error
// equals its prediction, exact dispersion beats the wave equation.
void check_invariants(const ErrorsByH& err_by_h, const std::vector<Ran>& ran, exp::Checks& check);

// cheapest.csv (per scene in `scenes` and error level, the cheapest run that
// reaches it) and advise_agreement.csv (per scene and h: the measured pick
// against the predicted one, checked up to borderline cases).
void write_cheapest(const std::vector<std::string>& scenes, const std::vector<Ran>& ran, exp::Output& out,
                    exp::Checks& check);

}  // namespace wavetank::models_exp
