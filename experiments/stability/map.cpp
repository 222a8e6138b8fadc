// Part 3 of the stability experiment: a stability map over (dt, c) of each
// newer method, beside the paper's symplectic Euler. Each cell is two runs:
// a stability trial from the probe's noise start (every mode seeded) and an
// accuracy run from a smooth Gaussian kick to a fixed time, compared with a
// tight RK4 reference. A cell is accurate (stable, error at most the paper's:
// symplectic Euler at dt = 0.4, Table 1, on the same accuracy run), inaccurate
// (stable, larger error), unstable, or failed / refused, with the reason.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "experiments/stability/sections.hpp"
#include "experiments/stability/trials.hpp"
#include "integrators/registry.hpp"
#include "run/sweep_plan.hpp"

namespace wavetank::stability {

namespace {

using exp::fmt;

// Relative L2 difference of the displacements x (the first ndof values).
double rel_l2(const AlignedVector<double>& y, const AlignedVector<double>& ref, std::size_t ndof) {
  double num = 0, den = 0;
  for (std::size_t d = 0; d < ndof; ++d) {
    num += (y[d] - ref[d]) * (y[d] - ref[d]);
    den += ref[d] * ref[d];
  }
  return std::sqrt(num / den);
}

}  // namespace

void stability_maps(const exp::Args& a, exp::Output& out, exp::Checks& check, nlohmann::json& meta) {
  // the methods added after the paper's, and the paper's own as the baseline
  const std::vector<std::string> methods = {"symplectic_euler", "xpbd", "xpbd_jacobi", "local_global", "yoshida4",
                                            "blanes_moan4", "gautschi", "arkode_imex_ark436_fixed", "ssp_rk2",
                                            "ssp_rk3"};
  // the accuracy time is a power of two times every dt of the map, so every
  // run ends exactly at it; log-spaced dt (factor 2) and c (about factor 3)
  const double t_acc = 6.4;
  const std::vector<int> dt_exp = a.quick ? std::vector<int>{2, 4, 6} : std::vector<int>{1, 2, 3, 4, 5, 6, 7};
  const std::vector<double> cs = a.quick ? std::vector<double>{1, 7, 60} : std::vector<double>{1, 3, 7, 20, 60};
  const long stab_steps = a.quick ? 100 : 200;
  const int ref_exp = 11;  // reference dt = t_acc / 2^11

  exp::progress(kName, "stability maps over (dt, c): references and the paper's error level");
  std::map<double, AlignedVector<double>> refs;
  std::map<double, double> floors;
  std::size_t ndof = 0;
  for (double c : cs) {
    const Scene acc = exp::own_scene(a, "map_accuracy.toml", {{"model.c", c}});
    ndof = make_second_order_model<double>(acc)->ndof();
    AlignedVector<double> fine, half;
    const Trial tf = run_trial(acc, "rk4", t_acc / std::ldexp(1.0, ref_exp), 1L << ref_exp, &fine);
    const Trial th = run_trial(acc, "rk4", t_acc / std::ldexp(1.0, ref_exp - 1), 1L << (ref_exp - 1), &half);
    check(tf.stable() && th.stable(), "RK4 reference at c = " + fmt(c) + " completed");
    refs[c] = fine;
    floors[c] = rel_l2(half, fine, ndof);  // the error of the coarser one: the finer's is ~16 x smaller
  }
  double level = NAN;
  {
    const Scene acc = exp::own_scene(a, "map_accuracy.toml", {{"model.c", 7.0}});
    AlignedVector<double> y;
    if (!refs.count(7.0)) throw std::logic_error("the map's c values must include Table 1's c = 7");
    if (run_trial(acc, "symplectic_euler", 0.4, long(std::lround(t_acc / 0.4)), &y).stable())
      level = rel_l2(y, refs[7.0], ndof);
  }
  check(std::isfinite(level), "the paper's error level (symplectic Euler, dt = 0.4, c = 7) is measured: " + fmt(level));
  double worst_floor = 0;
  for (const auto& [c, f] : floors) worst_floor = std::max(worst_floor, f);
  // the classification compares errors with `level`: the reference's own
  // error (below the coarser reference's difference) must be far below it
  check(worst_floor < 1e-3 * level, "the RK4 reference's error bound " + fmt(worst_floor) +
                                        " is below 1e-3 of the paper's error level");

  exp::Table t({"integrator", "c", "dt", "cell", "reason", "stability_steps", "accuracy_t", "error_rel_l2",
                "error_level", "reference_floor", "message"});
  std::map<std::string, std::map<std::string, int>> tally;
  // the map as data: method x c x dt, expanded by the sweep engine (the
  // first axis slowest); a method this build lacks is left off its axis
  std::vector<std::string> built;
  for (const auto& m : methods)
    if (find_integrator(m)) built.push_back(m);
  std::vector<double> dts;
  for (int k : dt_exp) dts.push_back(t_acc / std::ldexp(1.0, k));
  const std::vector<sweep::Run> runs =
      built.empty() ? std::vector<sweep::Run>{}
                    : sweep::expand({}, {sweep::Axis::of("time.integrator", built), sweep::Axis::of("model.c", cs),
                                         sweep::Axis::of("time.dt", dts)},
                                    std::string(kName) + " stability_map");
  std::string last_m;
  double last_c = NAN;
  Scene probe, acc;
  for (const auto& run : runs) {
    const std::string m = run.text("time.integrator");
    const double c = run.number("model.c"), dt = run.number("time.dt");
    if (m != last_m) exp::progress(kName, "  map of " + m);
    if (m != last_m || c != last_c) {  // the two scenes of this c (the axes keep c fixed over the dt ladder)
      probe = exp::own_scene(a, "probe.toml", {{"model.c", c}});
      acc = exp::own_scene(a, "map_accuracy.toml", {{"model.c", c}});
    }
    last_m = m, last_c = c;
    const long acc_steps = std::lround(t_acc / dt);  // 2^k: dt = t_acc / 2^k exactly (a power-of-two division)
    const Trial st = run_trial(probe, m, dt, stab_steps);
    AlignedVector<double> y;
    const Trial at = st.stable() ? run_trial(acc, m, dt, acc_steps, &y) : st;
    const double err = at.stable() ? rel_l2(y, refs[c], ndof) : NAN;
    std::string cell;
    if (at.stable()) cell = err <= level ? "accurate" : "inaccurate";
    else if (at.stop == Stop::non_finite || at.stop == Stop::energy_growth) cell = "unstable";
    else cell = at.stop == Stop::refused ? "refused" : "failed";
    ++tally[m][cell];
    t.row().add(m).add(c).add(dt).add(cell).add(to_string(at.stop)).add(stab_steps).add(t_acc).add(err)
        .add(level).add(floors[c]).add(at.message);
  }
  t.write(out.path("stability_map.csv"));
  // symplectic Euler's own cell at (0.4, 7) is the level itself: accurate by
  // definition unless the classification is broken
  if (tally.count("symplectic_euler"))
    check(tally["symplectic_euler"]["accurate"] > 0, "symplectic Euler's map has accurate cells (its dt = 0.4, c = 7 "
                                                     "defines the level)");
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [m, cells] : tally) j[m] = cells;
  meta["stability_map"] = {{"accuracy_time", t_acc}, {"error_level", level}, {"stability_steps", stab_steps},
                           {"cells", j}};
}

}  // namespace wavetank::stability
