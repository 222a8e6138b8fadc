// propagation, one case (main.cpp runs the cases and turns them into tables
// and checks): the case's scene, its run with the front of every sample
// (front.hpp: the outermost node above a fraction of the grid's max |height|,
// along an axis and a diagonal; the crest), the least-squares speed over the
// fit radii, and the exact linear lattice's front at the same times through
// the same definition.
#pragma once
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "experiments/common/experiment.hpp"
#include "experiments/common/field_run.hpp"
#include "experiments/common/fit.hpp"
#include "models/scene.hpp"

namespace wavetank::propagation {

inline constexpr char kName[] = "propagation";

struct Case {
  std::string group, name;
  double s = 1, amp = 1, gamma = 0.05;
  bool diag = true;
  std::string inv_sqrt = "exact", stretch = "stable", precision = "double";
  double t_max = 200;
  bool snapshots = false;
};

struct Setup {
  int n = 101;           // grid nodes per side
  double sigma = 2.0;    // Gaussian radius of the kick
  double r_lo = 10.0;    // fit radii [r_lo, r_stop]
  double r_stop = 40.0;  // stop before the front reaches the wall (at n/2)
  double threshold = 0.1;
  double sample_dt = 0.8;  // every 2 steps of dt = 0.4
};

// The case's scene: front.toml with the case's grid, model, run length and kick.
Scene case_scene(const exp::Args& a, const Setup& S, const Case& c);

// The front thresholds beside the headline 10 % one (threshold sensitivity),
// and the crest: where |height| peaks along the axis (the envelope's peak).
constexpr std::array<double, 3> kOtherThresholds = {0.05, 0.2, 0.5};

struct Sample {
  double t, r_axis, r_diag, max_abs;
  std::array<double, kOtherThresholds.size()> r_axis_thr{};  // axis fronts at kOtherThresholds
  double r_crest = NAN;                                         // axis radius of the largest |height|
  double min_z = NAN;                                           // lowest height on the grid (a trough?)
};

struct CaseResult {
  exp::FieldRunResult run;
  std::vector<Sample> samples;
  std::vector<std::vector<double>> frames;  // four height fields at 1/4 .. 4/4 of the run (c.snapshots)
  std::vector<double> frame_t;
  exp::LineFit axis, diag;  // the 10 % fronts' speeds
};

// The speed of one front measure over the fit radii: measure -2 the diagonal
// 10 % front, -1 the axis 10 % front, 0.. the axis front at
// kOtherThresholds[measure], kOtherThresholds.size() the crest.
exp::LineFit fit_measure(const std::vector<Sample>& s, int measure, const Setup& S);
exp::LineFit fit_front(const std::vector<Sample>& s, bool diagonal, const Setup& S);

// The simulation of the case in its precision (c.precision), sampled every
// S.sample_dt until a 10 % front reaches S.r_stop or c.t_max.
CaseResult run_case(const Scene& sc, const Setup& S, const Case& c);

// The exact linear lattice (LinearReference "lattice": per-mode closed form on
// the DST basis of the fixed box, same damping) at the simulation's sample
// times, through the same front definition.
std::vector<Sample> reference_fronts(const Scene& sc, const Setup& S, const std::vector<Sample>& at);

}  // namespace wavetank::propagation
