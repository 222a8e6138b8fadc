// The three work-precision problems and their references.
//  lattice   (a) linearised pre-tensioned lattice (s = 0.8, periodic, kick
//            amplitude A = 1e-5): exact reference LinearReference kind
//            lattice (closed-form per mode, docs/theory.md s.2-3) at any time.
//            The model's cubic nonlinearity is measured against kind scheme
//            (exact for symplectic Euler on the linear lattice): it scales as
//            A^2 and sets this problem's error floor.
//  paper     (b) the paper's scene reduced (s = 1, Table 1, fixed edges,
//            velocity kick 1): reference gsl_rk8pd at rtol 1e-12, cross-
//            checked by arkode_erk_fehlberg at rtol 1e-12; their difference
//            is the stated error floor.
//  obstacles (c) vertical-only edges, a fixed island (disc) and a moving
//            sphere: same kind of reference. Objects make the driver re-impose
//            constraints every scene dt (0.4), so every method solves the
//            same piecewise-smooth problem: smooth ODE between projections on
//            the 0.4 grid; fixed-step dt ladders divide 0.4.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "experiments/common/experiment.hpp"
#include "models/scene.hpp"
#include "reference/linear_reference.hpp"

namespace wavetank::wp {

struct Problem {
  std::string name, description, reference;
  Scene scene;                              // time.dt = sync grid; snapshots at k t_end / n
  std::vector<std::vector<double>> ref_z;   // reference heights at each snapshot
  double floor_rel_l2 = 0;                  // estimated error of the reference (final rel L2)
  double floor_time_max = 0;                // same, max over snapshots
  std::string floor_how;
  double y_scale = 1;                       // atol = rtol * y_scale
  std::shared_ptr<LinearReference> exact;   // (a): for the best-fit time shift
};

struct Sizes {
  int n = 16;          // grid nx = ny
  double t_end = 20;
  int snapshots = 10;
};

// Scenes (no reference yet); integrator-independent.
// scenes/lattice.toml, paper.toml, obstacles.toml at these sizes
Scene lattice_scene(const exp::Args& a, const Sizes& s, double amplitude);
Scene paper_scene(const exp::Args& a, const Sizes& s);
Scene obstacle_scene(const exp::Args& a, const Sizes& s);

// Heights at the scene's snapshot times from one run (empty on failure,
// message in *why).
std::vector<std::vector<double>> run_heights(const Scene& sc, const std::string& integ, double dt, double rtol,
                                             double atol, std::string* why);

Problem make_lattice_problem(const exp::Args& a, const Sizes& s, double amplitude);
// reference by tight adaptive runs; the second method gives the floor
Problem make_tight_problem(const std::string& name, const std::string& description, const Scene& sc);

// Relative L2 of the model's nonlinearity at amplitude A: symplectic Euler
// at dt against the exact-for-the-scheme linear reference, final snapshot.
double nonlinear_rel_error(const exp::Args& a, const Sizes& s, double amplitude, double dt);

double rel_l2(const std::vector<double>& a, const std::vector<double>& ref);
double rel_max(const std::vector<double>& a, const std::vector<double>& ref);

}  // namespace wavetank::wp
