// The models experiment's findings (findings.hpp).
#include "experiments/models/findings.hpp"

#include <algorithm>
#include <cmath>

namespace wavetank::models_exp {

using exp::fmt;

void check_invariants(const ErrorsByH& err_by_h, const std::vector<Ran>& ran, exp::Checks& check) {
  auto errs = [&](const std::string& s, const std::string& v) {
    const auto it = err_by_h.find({s, v});
    return it == err_by_h.end() ? std::vector<double>{} : it->second;
  };
  auto decreasing = [](const std::vector<double>& e) {
    for (std::size_t q = 1; q < e.size(); ++q)
      if (!(e[q] < e[q - 1])) return false;
    return e.size() >= 2;
  };
  // no linear vertical stiffness at s = 1: the hump does not spread as water does
  for (const char* s : {"open_water", "basin"})
    if (const auto e = errs(s, "spring-mass s=1 (paper)"); !e.empty())
      check(e.back() > 0.5, std::string(s) + ": the paper's s = 1 lattice misses the linear waves (error " +
                                fmt(e.back()) + " > 0.5)");
  // exact dispersion in space (the walled basin's cosine modes included):
  // spectral iWave converges to water as h (and dt with it) falls
  for (const char* s : {"open_water", "basin"})
    if (const auto e = errs(s, "iWave spectral"); !e.empty())
      check(decreasing(e), std::string(s) + ": iWave spectral error falls as h falls");
  // the prediction is exact for a linear model stepped by these integrators
  // (reference/model_advice): what remains is the nonlinearity, of relative
  // size amplitude / depth (1e-3 in both scenes), and the sampled hump's
  // aliasing (below exp(-pi^2 R^2 / (2 h^2)) ~ 3e-9); a model whose stated
  // omega is not the one it steps fails this
  for (const auto& r : ran)
    if (r.label.rfind("shallow water", 0) != 0 && std::isfinite(r.predicted))
      check(std::abs(r.measured - r.predicted) <= 0.01 * r.predicted + 1e-3,
            r.scene + " " + r.label + " h " + fmt(r.h) + ": measured error " + fmt(r.measured) +
                " equals the prediction from its dispersion relation " + fmt(r.predicted));
  // the dam breaks: a consistent, positive scheme converges in L1 to the
  // weak solution (first order at the shock or dry front: the error falls)
  for (const char* s : {"dam_break_wet", "dam_break_dry"})
    if (const auto e = errs(s, "shallow water"); !e.empty())
      check(decreasing(e), std::string(s) + ": the shallow-water L1 error falls as h falls");
  // dispersive scene: a non-dispersive model cannot match exact dispersion
  {
    const auto we = errs("open_water", "wave equation 5-pt"), iw = errs("open_water", "iWave spectral");
    if (!we.empty() && !iw.empty())
      check(iw.back() < we.back(), "open_water: iWave (exact dispersion) beats the wave equation at the finest h");
  }
}

void write_cheapest(const std::vector<std::string>& scenes, const std::vector<Ran>& ran, exp::Output& out,
                    exp::Checks& check) {
  // The prediction (reference/model_advice: what `wavetank advise` uses)
  // leaves out nonlinearity and the splitting methods' start-up phase, so a
  // pick may differ where an error lies within a factor kBand of the level:
  // such cases are listed as borderline, any other disagreement fails.
  constexpr double kBand = 2.0;
  const std::vector<double> levels = {0.3, 0.1, 0.03, 0.01, 0.003};
  exp::Table cheap({"scene", "error_level_rel_l2", "variant", "h", "err_rel_l2", "cost_s_per_sim_s"});
  exp::Table agree({"scene", "h", "error_level_rel_l2", "measured_pick", "predicted_pick", "agree", "borderline"});
  auto pick = [&](const std::string& scene, const double* h, double level, bool predicted) -> const Ran* {
    const Ran* best = nullptr;
    for (const auto& r : ran)
      if (r.scene == scene && (!h || r.h == *h) && (predicted ? r.predicted : r.measured) <= level &&
          (!best || r.cost < best->cost))
        best = &r;
    return best;
  };
  std::vector<std::pair<std::string, double>> scene_h;
  for (const auto& r : ran)
    if (std::find(scene_h.begin(), scene_h.end(), std::make_pair(r.scene, r.h)) == scene_h.end())
      scene_h.emplace_back(r.scene, r.h);
  for (const auto& scene : scenes) {
    for (double lv : levels) {
      const Ran* c = pick(scene, nullptr, lv, false);
      cheap.row().add(scene).add(lv).add(c ? c->label : "none reaches it").add(c ? c->h : std::nan(""))
          .add(c ? c->measured : std::nan("")).add(c ? c->cost : std::nan(""));
    }
  }
  for (const auto& [scene, h] : scene_h) {
    // a scene the prediction does not cover (absorbing edges, wave makers, bathymetry): nothing to agree on
    const bool predicted = std::any_of(ran.begin(), ran.end(), [&, sc = scene, hh = h](const Ran& r) {
      return r.scene == sc && r.h == hh && std::isfinite(r.predicted);
    });
    if (!predicted) continue;
    for (double lv : levels) {
      const Ran *m = pick(scene, &h, lv, false), *p = pick(scene, &h, lv, true);
      const bool same = m == p;
      auto near = [&](const Ran* r) {
        return r && ((r->measured > lv / kBand && r->measured < lv * kBand) ||
                     (r->predicted > lv / kBand && r->predicted < lv * kBand));
      };
      // a disagreement is borderline when a model between the picks sits near the level
      bool border = false;
      for (const auto& r : ran)
        if (r.scene == scene && r.h == h && near(&r) && (r.measured <= lv) != (r.predicted <= lv)) border = true;
      agree.row().add(scene).add(h).add(lv).add(m ? m->label : "none").add(p ? p->label : "none")
          .add(same ? "yes" : "no").add(border ? "yes" : "no");
      check(same || border, scene + " h " + fmt(h) + " level " + fmt(lv) + ": advise's pick (" +
                                (p ? p->label : "none") + ") agrees with the measured cheapest (" +
                                (m ? m->label : "none") + ")");
    }
  }
  cheap.write(out.path("cheapest.csv"));
  agree.write(out.path("advise_agreement.csv"));
}

}  // namespace wavetank::models_exp
