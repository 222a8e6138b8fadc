// reduced_models: model only what a scene needs. For each scene, the reduced
// model it allows against the full model, speed gained (wall time, best of
// repetitions, same run) against error paid:
//   1. the paper's Fig. 6 scene (every node vertical-only): the height-only
//      model (1 component) against the full 3-component model; equal to
//      round-off by construction (expected: bitwise);
//   2. the paper's Fig. 4 scene displayed every step: normals not computed
//      when nothing renders (record.normals false) against true; heights equal;
//   3. long waves (pre-tensioned s = 0.8, periodic, Gaussian kick of radius
//      6): a 48 x 48 grid with h = 2 against 96 x 96 with h = 1, the same
//      domain, mass per area (m x 4), tension (c unchanged: c0 = h sqrt(3 c
//      (1-s) / m) is then the same) and damping rate (gamma x 4); dt x 2 at
//      the same omega_max dt. Heights compared at the common nodes (the
//      coarse nodes are the even fine nodes: no interpolation needed), and
//      both against the exact linear references (reference/linear_reference.hpp).
#include <chrono>
#include <cmath>
#include <functional>

#include "experiments/common/session.hpp"
#include "experiments/common/field_run.hpp"
#include "integrators/registry.hpp"
#include "run/driver.hpp"
#include "io/scene_io.hpp"
#include "reference/dispersion.hpp"
#include "reference/linear_reference.hpp"

using namespace wavetank;

namespace {

const char* kName = "reduced_models";

using exp::fmt;

double best_wall(int reps, const std::function<void()>& fn) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

class NullSink final : public ResultSink {  // a display that draws nothing: the driver's output cost only
 public:
  void series(const SeriesRow&) override {}
  void snapshot(double, long, const double*, const double*, const double* n) override {
    if (n) checksum += n[0];
  }
  double checksum = 0;
};

// heights of every node at every sample_dt
std::vector<std::vector<double>> height_history(const Scene& sc, double sample_dt, std::string* status) {
  std::vector<std::vector<double>> out;
  const auto r = exp::run_fields<double>(sc, sample_dt, sc.time.t_end, [&](double, const Model<double>& m, const double* x) {
    out.emplace_back(m.nodes());
    m.heights(x, out.back().data());
    return true;
  });
  *status = r.status;
  return out;
}

// stepping only (one sample at t_end)
double time_run(const Scene& sc, int reps) {
  return best_wall(reps, [&] {
    exp::run_fields<double>(sc, sc.time.t_end, sc.time.t_end, [](double, const Model<double>&, const double*) {
      return true;
    });
  });
}

// One grid of the long-wave case: the scene file's fine grid with this
// grid's size, spacing, mass and damping per node, step, end and kick.
Scene long_wave_scene(const exp::Args& a, int n, double h, double m, double gamma, double dt, double t_end,
                      double amp) {
  const double c = 0.5 * n * h;
  return exp::own_scene(a, "long_waves.toml",
                        {{"name", "long_waves_" + std::to_string(n)},
                         {"grid.nx", static_cast<long long>(n)},
                         {"grid.ny", static_cast<long long>(n)},
                         {"grid.h", h},
                         {"model.m", m},
                         {"model.gamma", gamma},
                         {"time.dt", dt},
                         {"time.t_end", t_end},
                         {"disturbance.0.center", std::vector<double>{c, c}},
                         {"disturbance.0.amplitude", amp}});
}

int run(int argc, char** argv) {
  exp::Session session(argc, argv, kName,
                       "reduced models a scene allows (height-only, no normals, coarser grid for long "
                       "waves) against the full model: speed gained, error paid");
  auto& [a, out, check] = session;
  const int reps = a.quick ? 2 : 5;
  exp::Table tab({"case", "scene", "variant", "model", "nx", "h", "dt", "integrator", "precision", "nodes", "ndof",
                  "wall_s_best", "repetitions", "speedup_vs_full", "err_max_abs", "err_rel_l2", "error_against",
                  "status"});

  // ---- 1. Fig. 6: all nodes vertical-only -> height-only model --------------
  exp::progress(kName, "Fig. 6 scene: height-only against full model");
  {
    Overrides ov;
    if (a.quick) ov = {{"time.t_end", 16.0}, {"record.snapshots", std::vector<double>{0.0, 16.0}}};
    const Scene full = exp::shared_scene(a, "paper_fig6_crossing.toml", ov);
    ov.push_back({"model.kind", std::string("height")});
    const Scene red = exp::shared_scene(a, "paper_fig6_crossing.toml", ov);
    std::string s1, s2;
    const auto hf = height_history(full, 4.0, &s1), hr = height_history(red, 4.0, &s2);
    double dmax = 0, nrm = 0, dl2 = 0;
    for (std::size_t q = 0; q < std::min(hf.size(), hr.size()); ++q)
      for (std::size_t k = 0; k < hf[q].size(); ++k) {
        dmax = std::max(dmax, std::abs(hf[q][k] - hr[q][k]));
        dl2 += (hf[q][k] - hr[q][k]) * (hf[q][k] - hr[q][k]);
        nrm += hf[q][k] * hf[q][k];
      }
    const bool same_len = hf.size() == hr.size() && !hf.empty();
    const double wf = time_run(full, reps), wr = time_run(red, reps);
    const auto mf = make_second_order_model<double>(full), mr = make_second_order_model<double>(red);
    tab.row().add("all_vertical").add("paper_fig6_crossing").add("full").add("spring_mass").add(50).add(1.0)
        .add(full.time.dt).add("symplectic_euler").add("double").add(long(mf->nodes())).add(long(mf->ndof()))
        .add(wf).add(reps).add(1.0).add(0.0).add(0.0).add("itself").add(s1);
    tab.row().add("all_vertical").add("paper_fig6_crossing").add("height_only").add("height").add(50).add(1.0)
        .add(red.time.dt).add("symplectic_euler").add("double").add(long(mr->nodes())).add(long(mr->ndof()))
        .add(wr).add(reps).add(wf / wr).add(dmax).add(nrm > 0 ? std::sqrt(dl2 / nrm) : std::nan(""))
        .add("full model, every node, every 4.0 to t_end").add(s2);
    exp::progress(kName, "  max |z_height - z_full| = " + fmt(dmax) + ", speedup " + fmt(wf / wr));
    // the height model performs the full model's z operations with in-plane
    // displacements exactly 0 (ux = uy = 0 is held), so the values are equal
    check(same_len && s1 == "completed" && s2 == "completed" && dmax == 0.0,
          "height-only model equals the full model bitwise under all-vertical (max diff " + fmt(dmax) + ")");
  }

  // ---- 2. Fig. 4 displayed every step: normals only when rendering ----------
  exp::progress(kName, "Fig. 4 scene, a frame every step: normals off against on");
  {
    const double t_end = a.quick ? 8.0 : 40.0;
    auto scene = [&](bool normals) {
      std::vector<double> snaps;  // a frame every step of 0.4 (q 4 / 10: the decimal q x 0.4, correctly rounded)
      const int frames = static_cast<int>(t_end / 0.4 + 0.5);
      for (int q = 0; q <= frames; ++q) snaps.push_back(std::min(q * 4 / 10.0, t_end));
      return exp::shared_scene(a, "paper_fig4.toml",
                               {{"time.t_end", t_end}, {"record.snapshots", snaps}, {"record.normals", normals}});
    };
    double w[2] = {0, 0};
    AlignedVector<double> y[2];
    std::string st[2];
    for (int nm = 0; nm < 2; ++nm) {
      const Scene sc = scene(nm == 1);
      w[nm] = best_wall(reps, [&] {
        auto model = make_second_order_model<double>(sc);
        auto integ = make_integrator<double>(sc.time.integrator);
        NullSink sink;
        const auto rep = run_scene(sc, *model, *integ, integrator_config(sc), &sink, &y[nm]);
        st[nm] = to_string(rep.status);
      });
    }
    double dmax = 0;
    for (std::size_t d = 0; d < y[0].size(); ++d) dmax = std::max(dmax, std::abs(y[0][d] - y[1][d]));
    const Scene s0 = scene(false);
    const auto m0 = make_second_order_model<double>(s0);
    for (int nm = 1; nm >= 0; --nm)
      tab.row().add("display_every_step").add("paper_fig4").add(nm ? "normals_on" : "normals_off").add("spring_mass")
          .add(50).add(1.0).add(0.4).add("symplectic_euler").add("double").add(long(m0->nodes()))
          .add(long(m0->ndof())).add(w[nm]).add(reps).add(w[1] / w[nm]).add(nm ? 0.0 : dmax).add(0.0)
          .add(nm ? "itself" : "normals-on run, final state").add(st[nm]);
    exp::progress(kName, "  normals on " + fmt(w[1]) + " s, off " + fmt(w[0]) + " s");
    check(dmax == 0.0 && st[0] == "completed" && st[1] == "completed",
          "switching normals off leaves the simulated state bitwise unchanged");
  }

  // ---- 3. long waves: a coarser grid -----------------------------------------
  exp::progress(kName, "long waves: 48 x 48, h = 2 against 96 x 96, h = 1");
  const int nf = a.quick ? 48 : 96, nc = nf / 2;
  const double t_end = a.quick ? 20.0 : 40.0, amp = 0.02, sample = 4.0;
  const Scene fine = long_wave_scene(a, nf, 1.0, 4.0, 0.05, 0.2, t_end, amp);
  const Scene coarse = long_wave_scene(a, nc, 2.0, 16.0, 0.2, 0.4, t_end, amp);
  const double c0f = membrane_speed(fine.params), c0c = membrane_speed(coarse.params);
  std::string sf, sc;
  const auto hf = height_history(fine, sample, &sf), hc = height_history(coarse, sample, &sc);
  LinearReference schf(fine, ReferenceKind::scheme), schc(coarse, ReferenceKind::scheme);
  LinearReference latf(fine, ReferenceKind::lattice), memf(fine, ReferenceKind::membrane);
  exp::Table lw({"t", "err_coarse_vs_fine_rel_l2", "pred_scheme_coarse_vs_fine_rel_l2", "err_coarse_vs_membrane_rel_l2",
                 "err_fine_vs_membrane_rel_l2", "err_fine_vs_lattice_rel_l2", "err_fine_vs_scheme_rel_l2",
                 "max_abs_z_fine"});
  std::vector<double> zsf(fine.params.nodes()), zsc(coarse.params.nodes()), zl(fine.params.nodes()),
      zm(fine.params.nodes()), vz(fine.params.nodes());
  double e_end = 0, p_end = 0, e_mem_c = 0, e_mem_f = 0, nl_f = 0;
  auto rel = [&](const std::function<double(int, int)>& a_, const std::function<double(int, int)>& b_) {
    double num = 0, den = 0;  // over the common nodes (fine 2i, 2j = coarse i, j)
    for (int j = 0; j < nc; ++j)
      for (int i = 0; i < nc; ++i) {
        const double u = a_(i, j), w = b_(i, j);
        num += (u - w) * (u - w);
        den += w * w;
      }
    return den > 0 ? std::sqrt(num / den) : 0.0;
  };
  exp::Table prof({"x", "z_fine", "z_coarse", "z_membrane", "z_lattice_fine"});
  const bool ran = sf == "completed" && sc == "completed" && hf.size() == hc.size();
  for (std::size_t q = 0; ran && q < hf.size(); ++q) {
    const double t = q * sample;
    schf.state_at(t, zsf.data(), vz.data());
    std::vector<double> vzc(zsc.size());
    schc.state_at(t, zsc.data(), vzc.data());
    latf.state_at(t, zl.data(), vz.data());
    memf.state_at(t, zm.data(), vz.data());
    auto F = [&](const std::vector<double>& z) { return [&z, nf](int i, int j) { return z[(2 * j) * nf + 2 * i]; }; };
    auto C = [&](const std::vector<double>& z) { return [&z, nc](int i, int j) { return z[j * nc + i]; }; };
    const double e = rel(C(hc[q]), F(hf[q])), p = rel(C(zsc), F(zsf));
    const double ecm = rel(C(hc[q]), F(zm)), efm = rel(F(hf[q]), F(zm)), efl = rel(F(hf[q]), F(zl)),
                 efs = rel(F(hf[q]), F(zsf));
    double zmax = 0;
    for (double z : hf[q]) zmax = std::max(zmax, std::abs(z));
    lw.row().add(t).add(e).add(p).add(ecm).add(efm).add(efl).add(efs).add(zmax);
    if (q + 1 == hf.size()) {
      e_end = e, p_end = p, e_mem_c = ecm, e_mem_f = efm, nl_f = efs;
      const int jc = nc / 2;
      for (int i = 0; i < nc; ++i)
        prof.row().add(2.0 * i).add(hf[q][(2 * jc) * nf + 2 * i]).add(hc[q][jc * nc + i]).add(zm[(2 * jc) * nf + 2 * i])
            .add(zl[(2 * jc) * nf + 2 * i]);
    }
  }
  lw.write(out.path("long_waves_error.csv"));
  prof.write(out.path("long_waves_profile.csv"));
  const double wf = time_run(fine, reps), wc = time_run(coarse, reps);
  const auto mf = make_second_order_model<double>(fine), mc = make_second_order_model<double>(coarse);
  tab.row().add("long_waves").add("pretensioned_periodic_R6").add("fine").add("spring_mass").add(nf).add(1.0).add(0.2)
      .add("symplectic_euler").add("double").add(long(mf->nodes())).add(long(mf->ndof())).add(wf).add(reps).add(1.0)
      .add(0.0).add(e_mem_f).add("membrane reference (rel l2 at common nodes, t_end)").add(sf);
  tab.row().add("long_waves").add("pretensioned_periodic_R6").add("coarse_h2").add("spring_mass").add(nc).add(2.0)
      .add(0.4).add("symplectic_euler").add("double").add(long(mc->nodes())).add(long(mc->ndof())).add(wc).add(reps)
      .add(wf / wc).add(std::nan("")).add(e_end).add("fine grid (rel l2 at common nodes, t_end)").add(sc);
  tab.write(out.path("reduced_models.csv"));
  exp::progress(kName, "  coarse vs fine " + fmt(e_end) + " (predicted by the linear schemes " + fmt(p_end) +
                           "), speedup " + fmt(wf / wc));
  check(ran, "long-wave runs completed");
  check(std::abs(c0f - c0c) <= 1e-12 * c0f, "same long-wave speed c0 on both grids (" + fmt(c0f) + ")");
  // The coarse grid's error is the coarse lattice's dispersion (and its
  // symplectic Euler phase error) against the fine one: the exact linear
  // solutions of both schemes (reference kind "scheme") predict it, p_end.
  // The simulation adds only the nonlinearity at amplitude 0.02 (fine vs its
  // scheme reference: nl_f, ~1e-3 relative); 10% of p_end covers it.
  check(ran && e_end <= 1.1 * p_end + nl_f,
        "coarse-grid error " + fmt(e_end) + " within the linear dispersion prediction " + fmt(p_end) +
            " x 1.1 + nonlinearity " + fmt(nl_f));

  exp::write_meta(a, out,
                  {{"checks", check.json()},
                   {"repetitions", reps},
                   {"timing", "wall time (steady_clock), best of the repetitions, same run, 1 thread"},
                   {"long_waves",
                    {{"fine", scene_to_json(fine)},
                     {"coarse", scene_to_json(coarse)},
                     {"c0", c0f},
                     {"t_end", t_end},
                     {"coarse_vs_membrane_rel_l2_end", e_mem_c},
                     {"fine_vs_membrane_rel_l2_end", e_mem_f},
                     {"coarse_vs_fine_predicted_rel_l2_end", p_end},
                     {"kick_radius", 6.0},
                     {"scaling", "h x2, m x4 (mass per area), c x1 (tension per length c(1-s)), gamma x4 (same "
                                 "rate gamma/m), dt x2 (same omega_max dt)"}}}});
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main(kName, argc, argv, run); }
