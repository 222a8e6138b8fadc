// The water parts of the dispersion experiment (README "Water"): the GSL fit
// of the lattice to water (water_match.cpp), circular waves from a Gaussian
// hump, lattice simulation against the exact lattice and the water reference
// mapped through the fit, and the ocean synthesis's own dispersion
// (circular.cpp).
#pragma once
#include <nlohmann/json.hpp>

#include "experiments/common/experiment.hpp"
#include "experiments/dispersion/water_fit.hpp"

namespace wavetank::exp {

// The model the water comparisons use: s = 0.8, diagonals, m 4, c 7.
struct WaterMatch {
  double depth_m = 0.1;
  WaterConstants water;
  WaterFit fit;                 // the band where the lattice can match
  double model_s = 0.8;         // lattice the mapping is for
  double seconds_per_unit = NAN;  // T = sqrt(c (1-s) / (m kappa))
  double band5_lo_m = NAN, band5_hi_m = NAN;  // wavelengths where |error| < 5 %
};

WaterMatch run_water_fit(bool quick, const Output& out, Checks& check, nlohmann::json& meta);
void run_circular(const Args& a, const WaterMatch& wm, const Output& out, Checks& check, nlohmann::json& meta);
void run_ocean(const Args& a, const WaterMatch& wm, const Output& out, Checks& check, nlohmann::json& meta);

}  // namespace wavetank::exp
