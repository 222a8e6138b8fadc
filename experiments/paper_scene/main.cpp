// paper_scene: the paper's own settings (Figs. 4-6) run with the paper's
// integrator, written as result directories plus a summary table: the fixed
// shore with a velocity kick (Fig. 4), the large "underwater explosion"
// (Fig. 5, non-single-valued) and all-nodes vertical-only crossing waves
// (Fig. 6). The plot script draws height maps and centre profiles.
#include <cmath>

#include "experiments/common/session.hpp"
#include "integrators/registry.hpp"
#include "io/result_writer.hpp"
#include "models/folding.hpp"
#include "run/driver.hpp"
#include "run/meta.hpp"

using namespace wavetank;

namespace {

const char* kName = "paper_scene";

// Per-snapshot folding and the largest horizontal displacement (zero
// wherever nodes are vertical-only), and the extremes and energies of the
// series rows: what the summary table needs beside the result files.
struct Tracker {
  ModelParams p;
  long max_folded = 0;
  double first_fold_t = -1;
  double max_horizontal = 0;
  double zmax = -1e300, zmin = 1e300, e0 = NAN, e1 = NAN;
  // Symplectic Euler (kick, then drift) conserves the modified energy
  // H~ = H + (dt/2) v . f(x) to O(dt^2), not H (docs/theory.md s.4): H
  // oscillates by O(dt) about it. Tracked beside H at every series row (the
  // driver evaluates it, run/modified_energy.hpp).
  double em0 = NAN, e_rise = 0, em_rise = 0;
  exp::Table* energy = nullptr;  // t, H, H~ per series row
  // which triangles folded at each snapshot (so a figure can show them):
  // t, cell (i, j), lower/upper, the triangle's centroid (x, y, z) and its
  // projected signed area
  exp::Table* folds = nullptr;
  std::vector<double> z, pos;
  bool observe(const Sample<double>& s) {
    if (s.what & (kSeries | kEnd)) {
      z.resize(s.model.nodes());
      s.model.heights(s.y, z.data());
      const auto [mn, mx] = std::minmax_element(z.begin(), z.end());
      zmax = std::max(zmax, *mx);
      zmin = std::min(zmin, *mn);
      if (std::isnan(e0)) e0 = s.energy.total();
      e1 = s.energy.total();
      if (!std::isnan(s.modified_energy)) {
        const double em = s.modified_energy;
        if (std::isnan(em0)) em0 = em;
        e_rise = std::max(e_rise, e1 / e0 - 1);
        em_rise = std::max(em_rise, em / em0 - 1);
        if (energy) energy->row().add(s.t).add(e1).add(em);
      }
    }
    if (!(s.what & kSnapshot)) return true;
    pos.resize(3 * s.model.nodes());
    s.model.positions(s.y, pos.data());
    long f = 0;
    for_each_folded_triangle(p, pos.data(), [&](int i, int j, bool upper, double area) {
      ++f;
      if (!folds) return;
      const int c[3][2] = {{i, j + upper}, {i + 1, j}, {upper ? i + 1 : i, j + 1}};
      double g[3] = {0, 0, 0};
      for (const auto& n : c)
        for (int q = 0; q < 3; ++q) g[q] += pos[3 * (static_cast<std::size_t>(n[1]) * p.nx + n[0]) + q] / 3;
      folds->row().add(s.t).add(i).add(j).add(upper ? "upper" : "lower").add(g[0]).add(g[1]).add(g[2]).add(area);
    });
    if (f > 0 && first_fold_t < 0) first_fold_t = s.t;
    max_folded = std::max(max_folded, f);
    for (int j = 0; j < p.ny; ++j)
      for (int i = 0; i < p.nx; ++i) {
        const double* q = pos.data() + 3 * (static_cast<std::size_t>(j) * p.nx + i);
        max_horizontal = std::max({max_horizontal, std::abs(q[0] - i * p.h), std::abs(q[1] - j * p.h)});
      }
    return true;
  }
};

int run(int argc, char** argv) {
  exp::Session session(argc, argv, kName, "the paper's Figs. 4-6 with its integrator (symplectic Euler, Table 1)");
  auto& [a, out, check] = session;
  struct Case {
    std::string name, file, figure;
  };
  const std::vector<Case> cases = {{"fig4_fixed_shore", "paper_fig4.toml", "Fig. 4"},
                                   {"fig5_explosion", "paper_fig5_explosion.toml", "Fig. 5"},
                                   {"fig6_all_vertical", "paper_fig6_crossing.toml", "Fig. 6"}};
  exp::Table table({"case", "figure", "integrator", "precision", "dt", "status", "message", "steps", "wall_step_s",
                    "ms_per_step", "max_height", "min_height", "energy_initial", "energy_final",
                    "max_folded_triangles", "first_fold_t", "max_horizontal_displacement",
                    "energy_max_rise", "modified_energy_max_rise"});
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto& cs = cases[c];
    Overrides ov;
    if (a.quick) ov = {{"time.t_end", 12.0}, {"record.snapshots", std::vector<double>{0.0, 4.0, 8.0, 12.0}}};
    const Scene sc = exp::shared_scene(a, cs.file, ov);
    exp::progress(kName, "case " + std::to_string(c + 1) + "/" + std::to_string(cases.size()) + ": " + cs.name +
                             " (" + cs.figure + ")");
    auto model = make_model<double>(sc);
    auto integ = make_integrator<double>(sc.time.integrator);
    const auto cfg = integrator_config(sc);
    // a result directory of its own inside this run's partial directory
    ResultWriter w(io::OutputDir(out.path(cs.name), false), sc.params, sc.record.probes.size());
    ResultRecorder<double> rec(sc, *model, w);
    Tracker tr;
    tr.p = sc.params;
    exp::Table energy({"t", "energy", "modified_energy"});
    tr.energy = &energy;
    exp::Table folds({"t", "i", "j", "triangle", "x", "y", "z", "projected_area"});
    tr.folds = &folds;
    CallbackObserver<double> track([&](const Sample<double>& s) { return tr.observe(s); });
    Tee<double> both({&rec, &track});
    const RunReport rep = run_observed<double>(sc, *model, *integ, cfg, &both);
    w.commit(run_meta(sc, *model, rep, cfg));
    table.row()
        .add(cs.name).add(cs.figure).add(sc.time.integrator).add("double").add(sc.time.dt)
        .add(to_string(rep.status)).add(rep.message).add(rep.steps).add(rep.wall_step_s)
        .add(rep.steps ? 1e3 * rep.wall_step_s / rep.steps : NAN)
        .add(tr.zmax).add(tr.zmin).add(tr.e0).add(tr.e1).add(tr.max_folded).add(tr.first_fold_t)
        .add(tr.max_horizontal).add(tr.e_rise).add(tr.em_rise);
    energy.write(out.path("energy_" + cs.name + ".csv"));
    folds.write(out.path("folds_" + cs.name + ".csv"));
    check(rep.status == RunStatus::completed, cs.name + " completes at the paper's dt = 0.4");
    if (cs.name == "fig4_fixed_shore") {
      check(tr.max_folded == 0, "Fig. 4 disturbance keeps the surface single-valued");
      check(tr.e1 < tr.e0, "Fig. 4 energy decays under damping gamma = 0.05");
    }
    if (cs.name == "fig5_explosion")
      check(tr.max_folded > 0, "Fig. 5 explosion folds the surface (non-single-valued)");
    if (cs.name == "fig6_all_vertical")
      check(tr.max_horizontal == 0.0, "Fig. 6 all-vertical: no horizontal motion");
  }
  table.write(out.path("summary.csv"));
  exp::write_meta(a, out, {{"checks", check.json()}, {"cases", cases.size()}});
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main(kName, argc, argv, run); }
