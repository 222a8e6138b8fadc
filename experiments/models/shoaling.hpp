// The models experiment's shoaling scene: a wave train from a wave maker up a
// slope. The amplitude A(x) along the channel's first row is a least-squares
// fit of a cos(omega t) + b sin(omega t) + c over the last two wave periods
// (every period / 16); the incident amplitude A_inc is its mean over the flat
// deep part between 1.5 m and 1.5 m before the slope; the error is the
// largest |A(x) / A_inc - K_s(x)| / K_s(x) from the slope's foot to 0.5 m
// before the sponge, K_s the linear shoaling coefficient of the local depth
// (reference/water_waves). Normalising by the measured A_inc keeps the wave
// maker's own amplitude error out of the shoaling error.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "models/model.hpp"
#include "models/scene.hpp"

namespace wavetank::models_exp {

class ShoalingProbe {
 public:
  explicit ShoalingProbe(const Scene& sc);
  double sample_dt() const { return period_ / 16; }
  // Called with every sample of the run.
  void sample(double t, const Model<double>& m, const double* y);
  struct Result {
    double err_rel = 0;     // largest relative amplitude error over the slope and shelf
    double err_rms = 0;     // RMS of A - A_inc K_s over the same nodes (metres)
    double err_shelf_m = 0; // |A - A_inc K_s| at the shelf's middle, metres
    double a_inc = 0;       // metres
    std::vector<double> x, amplitude, ks;  // the profile, for the figure
  };
  Result result() const;

 private:
  Scene sc_;
  double period_, omega_, t_fit_;
  std::vector<double> z_;
  // normal equations of the fit per node: sums of basis products and data products
  std::vector<std::array<double, 3>> rhs_;
  double gram_[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};

}  // namespace wavetank::models_exp
