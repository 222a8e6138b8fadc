// large_steps: which method keeps the error of the paper's dt = 0.4 run
// while taking the biggest steps for the least time? On (a) the linearised
// pre-tensioned lattice (exact reference), (b) the paper's scene and (c, d)
// the same scene with stiff springs (c = 1000 and 10^4, the same kick;
// tight-tolerance references), every method below runs at fixed dt from the
// paper's 0.4 up by factors of 2 (the explicit ones also below 0.4, down to
// their stability limit on the stiff scenes), scored by its error against
// the reference and its cost per simulated second. (e) The artificial
// damping of the large-step methods: the energy one standing mode of the
// undamped lattice loses per period, against omega dt.
// Problems, references and the scoring of one case are work_precision's
// (problems.hpp, sweep.hpp).
#include <algorithm>
#include <cmath>

#include "experiments/common/direct_run.hpp"
#include "experiments/common/session.hpp"
#include "experiments/work_precision/problems.hpp"
#include "experiments/work_precision/sweep.hpp"
#include "integrators/registry.hpp"
#include "reference/dispersion.hpp"

using namespace wavetank;

namespace {

const char* kName = "large_steps";
constexpr double kPi = 3.14159265358979323846;

using exp::fmt;

// One line of the sweep: a registry method with [integrator] keys. The
// explicit ones (a stability limit) also run below the paper's dt; the rest
// take the paper's dt and larger steps only. XPBD also with substeps, its
// remedy for large steps (Macklin et al. 2019, "small steps").
struct Method {
  std::string label, integrator;
  Options options;
  bool is_explicit = false;
};
const std::vector<Method> kMethods = {
    {"symplectic_euler", "symplectic_euler", {}, true},
    {"velocity_verlet", "velocity_verlet", {}, true},
    {"yoshida4", "yoshida4", {}, true},
    {"blanes_moan4", "blanes_moan4", {}, true},
    {"xpbd", "xpbd", {}},
    {"xpbd_8_substeps", "xpbd", {{"substeps", 8LL}, {"iterations", 4LL}}},
    {"xpbd_jacobi", "xpbd_jacobi", {}},
    {"local_global", "local_global", {}},
    {"gautschi", "gautschi", {}},
    {"backward_euler", "backward_euler", {}},
    {"implicit_midpoint", "implicit_midpoint", {}},
    {"arkode_imex_ark436_fixed", "arkode_imex_ark436_fixed", {}},
};
// the methods whose artificial damping (e) measures, and controls that have none
const std::vector<std::string> kDamping = {"xpbd",     "xpbd_jacobi",  "local_global", "backward_euler",
                                           "gautschi", "blanes_moan4", "implicit_midpoint"};

// "key=value ..." of integer options (the only kind the sweep sets)
std::string options_text(const Options& o) {
  std::string s;
  for (const auto& [k, v] : o) s += (s.empty() ? "" : " ") + k + "=" + std::to_string(std::get<long long>(v));
  return s;
}

struct Row {
  std::string problem, integrator;  // the Method's label
  double dt;
  wp::CaseResult res;
};

// The paper's scene at these sizes, with spring stiffness c (file stiff.toml
// for c != 7): snapshots at t_end k / n, a series row at each.
Scene paper_like(const exp::Args& a, const wp::Sizes& s, double c) {
  std::vector<double> snaps;
  for (int k = 1; k <= s.snapshots; ++k) snaps.push_back(k * s.t_end / s.snapshots);
  const double mid = 0.5 * (s.n - 1);
  Overrides ov = {{"grid.nx", static_cast<long long>(s.n)},
                  {"grid.ny", static_cast<long long>(s.n)},
                  {"time.t_end", s.t_end},
                  {"record.series_dt", s.t_end / s.snapshots},
                  {"record.snapshots", snaps},
                  {"disturbance.0.center", std::vector<double>{mid, mid}}};
  if (c != 7.0) ov.push_back({"model.c", c});
  return exp::own_scene(a, c == 7.0 ? "paper.toml" : "stiff.toml", ov);
}

struct DampingResult {
  std::string status = "ok", message;
  double omega = 0, periods = 0, energy_ratio = NAN, loss_per_period = NAN;
};

// (e) One standing mode cos(kx i), kx = 2 pi p / n, of the undamped periodic
// lattice, amplitude A: its wave energy E (total minus the rest state's)
// after `periods` periods of the lattice theory, as loss per period
// 1 - (E(T) / E(0))^(1 / periods). T is a multiple of dt (the state is read
// at a step end).
DampingResult damping(const exp::Args& a, const std::string& integ, double dt, int n, int p, double A, double periods) {
  DampingResult r;
  Scene sc = exp::own_scene(a, "damping_mode.toml",
                            {{"grid.nx", static_cast<long long>(n)},
                             {"grid.ny", static_cast<long long>(n)},
                             {"time.dt", dt},
                             {"time.integrator", integ}});
  const double kx = 2 * kPi * p / n;
  r.omega = lattice_dispersion(sc.params).omega(kx, 0);
  const double T = dt * std::ceil(periods * 2 * kPi / r.omega / dt - 1e-9);
  r.periods = T * r.omega / (2 * kPi);
  sc.time.t_end = T;
  exp::DirectRun run(sc, {T});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) run.uz(static_cast<std::size_t>(j) * n + i) = A * std::cos(kx * i);
  const std::size_t nd = run.model().ndof();
  AlignedVector<double> rest(2 * nd, 0.0);
  const double e_rest = run.model().energy(rest.data(), rest.data() + nd).total();
  auto wave_energy = [&] {
    const double* y = run.displacements();
    return run.model().energy(y, y + nd).total() - e_rest;
  };
  run.start();
  const double e0 = wave_energy();
  if (!run.advance_to(T)) {
    r.status = "unstable";
    r.message = run.error();
    return r;
  }
  r.energy_ratio = wave_energy() / e0;
  r.loss_per_period = 1 - std::pow(r.energy_ratio, 1 / r.periods);
  return r;
}

int run(int argc, char** argv) {
  exp::Session session(argc, argv, kName,
                       "error and cost per simulated second against dt on the lattice, the paper's scene "
                       "and stiff scenes; artificial damping of the large-step methods",
                       /*print_passes=*/true);
  auto& [a, out, check] = session;

  // dt = 0.4 * 2^j; t_end a multiple of the largest dt, snapshots on every dt's grid
  const wp::Sizes sz = a.quick ? wp::Sizes{12, 12.8, 4} : wp::Sizes{16, 25.6, 4};
  const int j_min = -5, j_max = a.quick ? 3 : 4;
  const double amp = 1e-5;  // (a): the model's nonlinearity ~A^2, far below every error here
  const std::string n_s = std::to_string(sz.n) + "x" + std::to_string(sz.n);

  std::vector<wp::Problem> probs;
  exp::progress(kName, "problem (a): the lattice, exact reference");
  probs.push_back(wp::make_lattice_problem(a, sz, amp));
  for (const double c : {7.0, 1000.0, 10000.0}) {
    const std::string name = c == 7.0 ? "paper" : "stiff_c" + fmt(c);
    exp::progress(kName, "problem " + name + ": tight reference");
    probs.push_back(wp::make_tight_problem(
        name, n_s + " fixed edges, s = 1, m 4, c " + fmt(c) + ", gamma 0.05, central velocity kick 1 radius 2, t_end " +
                  fmt(sz.t_end),
        paper_like(a, sz, c)));
  }

  // ---- the sweep ------------------------------------------------------------
  std::vector<Row> rows;
  for (const auto& p0 : probs) {
    for (const auto& m : kMethods) {
      if (!find_integrator(m.integrator))
        throw std::runtime_error("large_steps: integrator '" + m.integrator + "' is not registered");
      for (int j = m.is_explicit ? j_min : 0; j <= j_max; ++j) {
        const double dt = 0.4 * std::ldexp(1.0, j);
        wp::Problem p = p0;
        p.scene.time.dt = dt;
        p.scene.time.integrator = m.integrator;
        p.scene.integrator_options = m.options;
        wp::CaseConfig cfg;
        cfg.dt = dt;
        cfg.max_steps = 1'000'000;
        Row r{p.name, m.label, dt, wp::run_case(p, m.integrator, cfg)};
        exp::progress(kName, "  " + p.name + " " + m.label + " dt " + fmt(dt) + ": " + r.res.status +
                                 (r.res.status == "ok" ? " err " + fmt(r.res.err_final_l2) + " wall " +
                                                             fmt(r.res.wall_min) + " s"
                                                       : " " + r.res.message.substr(0, 80)));
        rows.push_back(r);
      }
    }
  }
  exp::Table t({"problem", "method", "integrator", "options", "order", "implicit", "symplectic", "dt", "dt_over_paper", "status",
                "message", "steps", "rhs_evals", "jac_evals", "reps", "wall_s_min", "wall_per_simulated_s",
                "err_final_rel_l2", "err_time_max_rel_l2", "reference", "reference_floor_rel_l2", "paper_run"});
  for (const auto& r : rows) {
    const wp::Problem* p = nullptr;
    for (const auto& pp : probs) if (pp.name == r.problem) p = &pp;
    const Method* m = nullptr;
    for (const auto& mm : kMethods) if (mm.label == r.integrator) m = &mm;
    const IntegratorInfo* info = find_integrator(m->integrator);
    const bool ok = r.res.status == "ok";
    t.row().add(r.problem).add(r.integrator).add(m->integrator).add(options_text(m->options)).add(info->order).add(info->implicit ? "yes" : "no")
        .add(info->symplectic ? "yes" : "no").add(r.dt).add(r.dt / 0.4).add(r.res.status).add(r.res.message)
        .add(r.res.steps).add(r.res.rhs).add(r.res.jac).add(r.res.reps).add(r.res.reps ? r.res.wall_min : NAN)
        .add(r.res.reps ? r.res.wall_min / p->scene.time.t_end : NAN).add(ok ? r.res.err_final_l2 : NAN)
        .add(ok ? r.res.err_time_max : NAN).add(p->reference).add(p->floor_rel_l2)
        .add(r.integrator == "symplectic_euler" && r.dt == 0.4 ? "yes" : "no");
  }
  t.write(out.path("large_steps.csv"));
  exp::Table tp({"problem", "description", "reference", "floor_rel_l2_final", "t_end"});
  for (const auto& p : probs)
    tp.row().add(p.name).add(p.description).add(p.reference).add(p.floor_rel_l2).add(p.scene.time.t_end);
  tp.write(out.path("problems.csv"));

  // ---- (e) artificial damping ------------------------------------------------
  exp::progress(kName, "(e) artificial damping: energy loss per period of one lattice mode");
  const int mode_p = 2;
  const double mode_A = 1e-3, mode_periods = a.quick ? 4 : 8;
  const int j_damp = -3;  // from omega dt well below 1, where the dissipative methods' loss starts to fall
  exp::Table td({"integrator", "dt", "mode_p", "omega", "omega_dt", "periods", "status", "message",
                 "energy_ratio", "energy_loss_per_period"});
  std::vector<std::pair<std::string, std::vector<double>>> losses;  // per method, over dt
  double be_omega = NAN;
  for (const auto& m : kDamping) {
    std::vector<double> l;
    for (int j = j_damp; j <= j_max; ++j) {
      const double dt = 0.4 * std::ldexp(1.0, j);
      const DampingResult d = damping(a, m, dt, sz.n, mode_p, mode_A, mode_periods);
      td.row().add(m).add(dt).add(mode_p).add(d.omega).add(d.omega * dt).add(d.periods).add(d.status)
          .add(d.message).add(d.energy_ratio).add(d.loss_per_period);
      l.push_back(d.loss_per_period);
      be_omega = d.omega;
      exp::progress(kName, "  " + m + " dt " + fmt(dt) + ": loss per period " + fmt(d.loss_per_period));
    }
    losses.push_back({m, l});
  }
  td.write(out.path("damping.csv"));

  // ---- invariants ----------------------------------------------------------------
  auto row_at = [&](const std::string& p, const std::string& m, double dt) -> const Row* {
    for (const auto& r : rows)
      if (r.problem == p && r.integrator == m && std::abs(r.dt - dt) < 1e-12) return &r;
    return nullptr;
  };
  // the stability experiment's hard case: c = 1000 at the paper's dt is past symplectic Euler's limit
  for (const std::string p : {"stiff_c1000", "stiff_c10000"})
    check(row_at(p, "symplectic_euler", 0.4)->res.status == "unstable",
          p + ": the paper's symplectic Euler is unstable at dt = 0.4");
  // local-global factorises its system once per dt: one factorisation a run
  for (const auto& r : rows)
    if (r.integrator == "local_global" && r.res.status == "ok")
      check(r.res.jac == 1, r.problem + ": local_global factorised once at dt " + fmt(r.dt) + " (" +
                                std::to_string(r.res.jac) + ")");
  // gautschi is exact in time on the linear lattice: what is left is the
  // model's nonlinearity (relative ~A^2 = 1e-10) times the O(dt^2) error of
  // its nonlinear part, far below the paper's run there at every dt
  {
    const double paper_err = row_at("lattice", "symplectic_euler", 0.4)->res.err_final_l2;
    double worst = 0;
    for (const auto& r : rows)
      if (r.problem == "lattice" && r.integrator == "gautschi")
        worst = std::max(worst, r.res.status == "ok" ? r.res.err_final_l2 : INFINITY);
    check(worst < 1e-3 * paper_err, "lattice: gautschi's error at every dt (worst " + fmt(worst) +
                                        ") is below 1e-3 x the paper's run (" + fmt(paper_err) + ")");
  }
  // (e) on one linear mode (its nonlinearity is relative A^2 = 1e-6): the
  // trigonometric method and the implicit midpoint rule (symplectic,
  // A-stable) lose no energy; backward Euler's amplification in the scaled
  // variables (omega q, v) is the normal matrix (I - dt A)^-1, A skew, so the
  // mode's energy falls by exactly (1 + (omega dt)^2) a step, i.e. by
  // (1 + (omega dt)^2)^(-2 pi / (omega dt)) a period; local-global converges
  // to backward Euler and the Jacobi XPBD sweep is dissipative: both lose
  // energy at every dt. The closed form is checked to 1e-3: the final wave
  // energy is a difference of rest-state energies some 1e6 times larger,
  // whose roundoff is ~1e-4 of it once backward Euler has damped the mode.
  for (const auto& [m, l] : losses) {
    bool all_finite = true, all_lose = true;
    double worst = 0;
    for (double v : l) {
      all_finite = all_finite && std::isfinite(v);
      all_lose = all_lose && v > 0;
      worst = std::max(worst, std::abs(v));
    }
    if (m == "gautschi" || m == "implicit_midpoint")
      check(all_finite && worst < 1e-4, "(e) " + m + " loses no energy per period (worst |loss| " + fmt(worst) + ")");
    if (m == "local_global" || m == "xpbd_jacobi")
      check(all_finite && all_lose, "(e) " + m + " loses energy at every dt (" + fmt(l.front()) + " ... " +
                                        fmt(l.back()) + " per period)");
    if (m == "backward_euler") {
      const double th = be_omega * 0.4;
      const double want = 1 - std::pow(1 + th * th, -2 * kPi / th);
      const double at_paper = l[static_cast<std::size_t>(-j_damp)];  // dt = 0.4
      check(std::abs(at_paper / want - 1) < 1e-3, "(e) backward Euler at dt 0.4 loses " + fmt(at_paper) +
                                                       " per period, its closed form " + fmt(want));
    }
  }

  nlohmann::json methods_json = nlohmann::json::array();
  for (const auto& m : kMethods)
    methods_json.push_back({{"method", m.label}, {"integrator", m.integrator}, {"options", options_text(m.options)},
                            {"below_paper_dt", m.is_explicit}});
  nlohmann::json jp = nlohmann::json::array();
  for (const auto& p : probs)
    jp.push_back({{"name", p.name}, {"description", p.description}, {"reference", p.reference},
                  {"floor_rel_l2", p.floor_rel_l2}});
  exp::write_meta(a, out,
                  {{"checks", check.json()}, {"problems", jp}, {"dt_ladder", "0.4 * 2^j, j = " + std::to_string(j_min) +
                                                                                  " (explicit) or 0 .. " +
                                                                                  std::to_string(j_max)},
                   {"methods", methods_json},
                   {"accuracy_target", "err_final_rel_l2 of symplectic_euler at dt = 0.4 on the paper's scene"},
                   {"damping_mode", {{"p", mode_p}, {"amplitude", mode_A}, {"periods", mode_periods},
                                     {"scene", "experiments/large_steps/scenes/damping_mode.toml"}}},
                   {"timing", "wall_s = driver time inside advance_to; up to 3 repetitions for runs under 0.25 s"},
                   {"precision", "double"}, {"model", "spring_mass (full 3-D), diagonals, exact 1/l, stable stretch"}});
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main(kName, argc, argv, run); }
