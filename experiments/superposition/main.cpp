// superposition: two Gaussian velocity kicks whose rings cross. Runs A, B and
// A+B and measures the linearity residual on the heights (docs/theory.md s.7)
//   R(t) = ||z_AB - z_A - z_B||_2 / ||z_A + z_B||_2
// against time and kick amplitude for
//   (a) the paper's full model, s = 1;
//   (b) s = 1, vertical-only on ALL nodes (the paper's Fig. 6 setting; the
//       heights-only model, equal to the full model under that constraint);
//   (c) the pre-tensioned full model, s = 0.9: linear at leading order, the
//       first correction is cubic in the heights, so R ~ A^2 as A -> 0.
// s = 1 has no linear part: under u -> lambda u the cubic forces scale as
// lambda^3, so a velocity kick A evolves as sqrt(A) U(t sqrt(A)) (undamped,
// small A). R then depends on t sqrt(A) only and does NOT vanish with A: the
// s = 1 runs end at the same rescaled time tau = t sqrt(A), the s < 1 runs
// at the same t. Heights only: in the full model the in-plane displacement
// is itself quadratic in A (no linear part), so its residual is O(1) always.
#include <cmath>
#include <sstream>

#include "experiments/common/session.hpp"
#include "experiments/common/field_run.hpp"
#include "experiments/common/fit.hpp"
#include "experiments/propagation/front.hpp"
#include "io/npy.hpp"
#include "io/scene_io.hpp"

using namespace wavetank;

namespace {

const char* kName = "superposition";

struct Case {
  std::string name, what;
  double s;
  bool all_vertical;
  std::vector<double> amps;
  bool scale_time;  // s = 1: end at fixed tau = t sqrt(A)
};

struct Setup {
  int n = 81;
  double half_sep = 8;   // sources at centre +- half_sep along x
  double sigma = 2;
  double tau_end = 80;   // s = 1: t_end = tau_end / sqrt(A)
  double t_lin = 40;     // s < 1: t_end
  int samples = 200;
  double travel = 24;    // "equal travel": ring A's front this far from its source (3 half_sep)
};

// Run A (which = 1: the kick west of the centre), B (2: east) or A+B (3):
// the kick files of the case's shape with its grid, model, end and kicks.
Scene kick_scene(const exp::Args& a, const Setup& S, const Case& c, double amp, double gamma, double t_end,
                 int which) {
  const double mid = 0.5 * (S.n - 1);
  Overrides ov = {{"name", std::string(kName) + "_" + c.name},
                  {"grid.nx", static_cast<long long>(S.n)},
                  {"grid.ny", static_cast<long long>(S.n)},
                  {"model.s", c.s},
                  {"model.gamma", gamma},
                  {"time.t_end", t_end}};
  int k = 0;
  for (int src = 0; src < 2; ++src) {
    if (!(which & (1 << src))) continue;
    const std::string d = "disturbance." + std::to_string(k++) + ".";
    ov.push_back({d + "center", std::vector<double>{mid + (src ? 1 : -1) * S.half_sep, mid}});
    ov.push_back({d + "radius", S.sigma});
    ov.push_back({d + "amplitude", amp});
  }
  const std::string file = std::string(which == 3 ? "kicks_2" : "kicks_1") + (c.all_vertical ? "_all_vertical" : "");
  return exp::own_scene(a, file + ".toml", ov);
}

using Frames = std::vector<std::vector<double>>;

// Heights and vertical velocities of every sample (the state is component-major:
// [x; v], the vertical component last, or the only one in the heights-only model).
struct Fields {
  Frames z, vz;
};

exp::FieldRunResult run_one(const Scene& sc, double sample_dt, double t_end, Fields& fr,
                            const std::function<void(std::size_t)>& also = {}) {
  std::vector<double> z(static_cast<std::size_t>(sc.params.nodes()));
  return exp::run_fields<double>(sc, sample_dt, t_end, [&](double, const Model<double>& m, const double* x) {
    m.heights(x, z.data());
    fr.z.push_back(z);
    const auto* so = m.second_order();
    const std::size_t n = m.nodes(), off = so->ndof() + (so->components() == 1 ? 0 : 2 * n);
    fr.vz.emplace_back(x + off, x + off + n);
    if (also) also(fr.z.size() - 1);
    return true;
  });
}

// ||ab - a - b|| / ||a + b|| over the nodes (i, j) with |i - c| <= w and |j - c| <= w
// (w < 0: every node); NaN where a + b vanishes there.
double residual(const std::vector<double>& ab, const std::vector<double>& a, const std::vector<double>& b, int n,
                double c, double w) {
  double num = 0, den = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (w >= 0 && (std::abs(i - c) > w || std::abs(j - c) > w)) continue;
      const std::size_t q = static_cast<std::size_t>(j) * n + i;
      const double lin = a[q] + b[q];
      num += (ab[q] - lin) * (ab[q] - lin);
      den += lin * lin;
    }
  return den > 0 ? std::sqrt(num / den) : NAN;
}

int run(int argc, char** argv) {
  exp::Session session(argc, argv, kName,
                       "linearity residual ||z_AB - z_A - z_B|| / ||z_A + z_B|| of two crossing kicks "
                       "against time and amplitude: s = 1 full, s = 1 all vertical-only (Fig. 6), s = 0.9",
                       /*print_passes=*/true);
  auto& [a, out, check] = session;
  const Setup S =
      a.quick ? Setup{.n = 51, .half_sep = 6, .tau_end = 50, .t_lin = 25, .samples = 60, .travel = 18} : Setup{};
  std::vector<double> a1 = {0.01, 0.03, 0.1, 0.3, 1.0}, a09 = {1e-3, 3e-3, 0.01, 0.03, 0.1, 0.3, 1.0};
  if (a.quick) {
    a1 = {0.03, 0.1, 0.3};
    a09 = {1e-3, 1e-2, 0.1};
  }
  const std::vector<Case> cases = {
      {"full_s1", "(a) full model, s = 1 (paper)", 1.0, false, a1, true},
      {"all_vertical_s1", "(b) s = 1, all nodes vertical-only (paper Fig. 6)", 1.0, true, a1, true},
      {"full_s0.9", "(c) full model, s = 0.9 (pre-tensioned)", 0.9, false, a09, false}};
  const std::vector<double> gammas = {0.0, 0.05};
  // residual: heights, whole grid; residual_overlap: heights in the window |x - c|, |y - c| <= half_sep
  // between the sources, where the rings cross; residual_velocity: vertical velocities, whole grid
  exp::Table series({"case", "gamma", "amplitude", "t", "tau", "residual", "norm_sum", "residual_overlap",
                     "residual_velocity"});
  exp::Table summary({"case", "description", "s", "model", "gamma", "amplitude", "integrator", "dt", "grid", "status",
                      "message", "t_end", "tau_end", "steps_ab", "residual_end", "residual_max", "t_residual_max",
                      "travel", "t_travel", "residual_travel", "residual_overlap_travel",
                      "residual_velocity_travel"});
  exp::Table slopes({"case", "gamma", "n_amplitudes", "amplitude_max_fitted", "slope", "slope_se"});
  exp::Table snapmeta({"case", "frame", "t"});
  struct End {
    std::string c;
    double g, amp, r_end, rw_trav;
    bool ok;
  };
  std::vector<End> ends;
  int k_case = 0, n_case = 0;
  for (const auto& c : cases) n_case += static_cast<int>(c.amps.size() * gammas.size());
  for (const auto& c : cases) {
    for (double g : gammas) {
      for (double amp : c.amps) {
        ++k_case;
        std::ostringstream pm;
        pm << "case " << k_case << "/" << n_case << ": " << c.name << " gamma " << g << " A " << amp;
        exp::progress(kName, pm.str());
        const double t_end = c.scale_time ? S.tau_end / std::sqrt(amp) : S.t_lin;
        const double sdt = 0.4 * std::max(1.0, std::round(t_end / S.samples / 0.4));  // on the step grid
        Fields A, B, AB;
        const auto ra = run_one(kick_scene(a, S, c, amp, g, t_end, 1), sdt, t_end, A);
        const auto rb = run_one(kick_scene(a, S, c, amp, g, t_end, 2), sdt, t_end, B);
        double r_end = NAN, r_max = 0, t_max = NAN;
        // at equal travel: the first sample where ring A's front (10 % of A's max |z|, along +x from
        // its source) has travelled S.travel from its source, past source B
        double t_trav = NAN, r_trav = NAN, rw_trav = NAN, rv_trav = NAN;
        const double mid = 0.5 * (S.n - 1), win = S.half_sep;
        const int ia = static_cast<int>(std::lround(mid - S.half_sep)), jm = static_cast<int>(std::lround(mid));
        const bool snaps = g == 0 && amp == c.amps[c.amps.size() / 2];
        const auto rab = run_one(
            kick_scene(a, S, c, amp, g, t_end, 3), sdt, t_end, AB, [&](std::size_t k) {
              if (k >= A.z.size() || k >= B.z.size() || k == 0) return;  // k = 0: heights still zero
              const auto& z = AB.z[k];
              const double r = residual(z, A.z[k], B.z[k], S.n, mid, -1);
              const double rw = residual(z, A.z[k], B.z[k], S.n, mid, win);
              const double rv = residual(AB.vz[k], A.vz[k], B.vz[k], S.n, mid, -1);
              double den = 0;
              for (std::size_t q = 0; q < z.size(); ++q) den += std::pow(A.z[k][q] + B.z[k][q], 2);
              const double t = k * sdt;
              series.row().add(c.name).add(g).add(amp).add(t).add(t * std::sqrt(amp)).add(r).add(std::sqrt(den))
                  .add(rw).add(rv);
              r_end = r;
              if (r > r_max) {
                r_max = r;
                t_max = t;
              }
              if (std::isnan(t_trav)) {
                double mx = 0;
                for (double v : A.z[k]) mx = std::max(mx, std::abs(v));
                const double fr = exp::front_radius(A.z[k], S.n, S.n, ia, jm, exp::Ray{1, 0, "axis"}, 1.0, 0.1 * mx);
                if (fr >= S.travel) {
                  t_trav = t;
                  r_trav = r;
                  rw_trav = rw;
                  rv_trav = rv;
                }
              }
            });
        std::string status = "completed", msg;
        for (const auto* r : {&ra, &rb, &rab})
          if (r->status != "completed") {
            status = r->status;
            msg = (r == &ra ? "run A: " : r == &rb ? "run B: " : "run A+B: ") + r->message;
          }
        if (status != "completed") r_end = NAN;
        if (snaps && status == "completed") {  // A+B and the residual field at 4 times
          std::vector<double> flat;
          for (int f = 1; f <= 4; ++f) {
            const std::size_t k = std::min(AB.z.size() - 1, AB.z.size() * f / 5);
            for (std::size_t q = 0; q < AB.z[k].size(); ++q) flat.push_back(AB.z[k][q]);
            for (std::size_t q = 0; q < AB.z[k].size(); ++q) flat.push_back(AB.z[k][q] - A.z[k][q] - B.z[k][q]);
            snapmeta.row().add(c.name).add(f - 1).add(k * sdt);
          }
          write_npy(out.path("snapshots_" + c.name + ".npy"),
                    {4, 2, static_cast<std::size_t>(S.n), static_cast<std::size_t>(S.n)}, flat.data());
        }
        summary.row()
            .add(c.name).add(c.what).add(c.s).add(c.all_vertical ? "height (all vertical-only)" : "spring_mass")
            .add(g).add(amp).add("symplectic_euler").add(0.4).add(std::to_string(S.n) + "x" + std::to_string(S.n))
            .add(status).add(msg).add(t_end).add(c.scale_time ? S.tau_end : NAN).add(rab.steps).add(r_end)
            .add(status == "completed" ? r_max : NAN).add(t_max).add(S.travel).add(t_trav).add(r_trav)
            .add(rw_trav).add(rv_trav);
        ends.push_back({c.name, g, amp, r_end, rw_trav, status == "completed"});
      }
    }
  }
  series.write(out.path("residual_series.csv"));
  summary.write(out.path("summary.csv"));
  snapmeta.write(out.path("snapshots.csv"));

  // slope of log R_end against log A for s < 1 at small amplitude (A <= 0.1, where the
  // A^2 leading term dominates; A = 1 is outside the weakly nonlinear regime)
  for (double g : gammas) {
    std::vector<double> la, lr;
    for (const auto& e : ends)
      if (e.c == "full_s0.9" && e.g == g && e.ok && e.amp <= 0.1 + 1e-12) {
        la.push_back(std::log(e.amp));
        lr.push_back(std::log(e.r_end));
      }
    const auto f = exp::fit_line(la, lr);
    slopes.row().add("full_s0.9").add(g).add(static_cast<long>(f.n)).add(0.1).add(f.slope).add(f.slope_se);
    std::ostringstream what;
    // leading residual ~ A^2 (cubic term), next ~ A^4: over A <= 0.1 the slope may drift from 2 by
    // about 2 x (relative A^2 correction at 0.1); 0.2 allowed
    what << "s = 0.9, gamma = " << g << ": residual ~ A^" << f.slope << " over A <= 0.1, |slope - 2| < 0.2";
    check(f.ok() && std::abs(f.slope - 2) < 0.2, what.str());
  }
  slopes.write(out.path("slopes.csv"));
  for (const auto& name : {"full_s1", "all_vertical_s1"}) {
    double r_small = NAN, a_small = 1e9, rw_small = NAN;
    for (const auto& e : ends)
      if (e.c == name && e.g == 0 && e.ok && e.amp < a_small) {
        a_small = e.amp;
        r_small = e.r_end;
        rw_small = e.rw_trav;
      }
    {  // the same in the overlap window at equal travel, where the plateaus cannot dilute it: O(1) by the
       // same scale invariance; 0.05 is three orders above the s = 0.9 lattice's window residual at a
       // comparable amplitude (the A^2 law, ~1e-5 at A = 0.03)
      std::ostringstream w;
      w << name << ", gamma = 0: overlap-window residual at equal travel, A = " << a_small << ", is " << rw_small
        << " >= 0.05";
      check(std::isfinite(rw_small) && rw_small >= 0.05, w.str());
    }
    std::ostringstream what;
    // O(1): at the smallest amplitude the s = 1 residual is at least 10% (the s = 0.9 lattice at a
    // comparable amplitude is at the 1e-4 level); scale invariance forbids it from vanishing
    what << name << ", gamma = 0: residual at the smallest amplitude A = " << a_small << " is " << r_small
         << " >= 0.1 (does not vanish)";
    check(std::isfinite(r_small) && r_small >= 0.1, what.str());
  }
  exp::write_meta(a, out,
                  {{"checks", check.json()},
                   {"setup",
                    {{"grid", S.n}, {"half_separation", S.half_sep}, {"sigma", S.sigma}, {"tau_end", S.tau_end},
                     {"t_end_linear", S.t_lin}, {"integrator", "symplectic_euler"}, {"dt", 0.4}, {"m", 4.0},
                     {"c", 7.0}, {"h", 1.0}, {"norm", "L2 over all node heights"},
                     {"overlap_window", "|x - centre|, |y - centre| <= half_separation"},
                     {"travel", S.travel},
                     {"disturbance", "two Gaussian velocity kicks of equal amplitude"}}}});
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main(kName, argc, argv, run); }
