// The models experiment's absorbing-edge measurement: how much of a plane
// wave a sponge layer (models/water.hpp, docs/theory.md s.9) sends back,
// against the layer's width, for every model that has absorbing edges.
//
// Scene sponge.toml: a wave maker on the west edge, a flat channel, the
// layer on the east edge. Each node's harmonic amplitude at the wave's
// angular frequency omega, C(x) = a + i b from a least-squares fit of
// a cos(omega t) + b sin(omega t) + c over the last fit_periods periods, is
// in linear theory the sum of two plane waves, C(x) = A+ e^{ikx} + A- e^{-ikx}
// (the incident and the reflected; whatever the wave maker's edge does with
// the returning wave only changes A+). Such a field obeys
// C(x + D) + C(x - D) = 2 cos(k D) C(x) for any D, so k is a one-parameter
// least-squares fit over the nodes in front of the layer (independent of the
// model's dispersion, and checked against it), and then A+ and A- a linear
// least-squares fit; |R| = |A-| / |A+|, the reflected energy fraction |R|^2.
// The fit's relative residual says whether the field is two plane waves at
// all (a model with no linear waves, or a transient not yet gone, is not).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "experiments/common/experiment.hpp"
#include "models/model.hpp"
#include "models/scene.hpp"

namespace wavetank::models_exp {

class SpongeProbe {
 public:
  // x_from, x_to: the part of the channel (metres) the two waves are fitted
  // on; t_from, t_to: the samples the harmonic fit takes.
  SpongeProbe(const Scene& sc, double x_from, double x_to, double t_from, double t_to);
  double sample_dt() const { return period_ / 16; }
  void sample(double t, const Model<double>& m, const double* y);
  struct Result {
    double k_fit = 0;             // rad / m, from the field
    double r_abs = 0;             // |A-| / |A+|
    double r_phase = 0;           // arg(A- / A+) referred to the layer's inner edge, rad
    double residual = 0;          // || C - fit || / || C || over the fitted nodes
    double a_incident = 0;        // |A+|, metres
  };
  // x_ref: where the phase of R is referred to (the layer's inner edge).
  Result result(double x_ref) const;

 private:
  double period_, omega_, t_from_, t_to_, h_;
  int i0_, i1_;
  std::vector<double> z_;
  std::vector<std::array<double, 3>> rhs_;  // per node: sums of basis x data
  double gram_[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};

// The measurement over every setup of reference/model_advice's table at grid
// step h (metres) and each layer width (in wavelengths of water at the
// period), through the sweep engine's plan: rows into `tab` (columns
// sponge_columns()). Checks: the fitted k equals the model's own k(omega)
// (the method), and for each model that carries the waves, the widest layer
// reflects less than the narrowest (the physics).
std::vector<std::string> sponge_columns();
void measure_sponges(const exp::Args& a, const std::string& scene_path, double h,
                     const std::vector<double>& widths_wavelengths, exp::Table& tab, exp::Checks& check);
}  // namespace wavetank::models_exp
