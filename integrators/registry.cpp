// The registry: every integrator the testbed knows, in one table.
#include "integrators/registry.hpp"

#include "integrators/explicit_methods.hpp"
#include "integrators/fused/fused_symplectic_euler.hpp"
#include "integrators/gsl_adapters.hpp"
#include "integrators/implicit_methods.hpp"
#include "integrators/local_global.hpp"
#include "integrators/ssp_runge_kutta.hpp"
#include "integrators/sundials_adapters.hpp"
#include "integrators/symplectic_compositions.hpp"
#include "integrators/symplectic_euler.hpp"
#include "integrators/trigonometric.hpp"
#include "integrators/xpbd.hpp"

namespace wavetank {

const char* to_string(OutcomeStatus s) {
  switch (s) {
    case OutcomeStatus::ok: return "ok";
    case OutcomeStatus::step_limit: return "step_limit";
    case OutcomeStatus::convergence_failure: return "convergence_failure";
    case OutcomeStatus::non_finite: return "non_finite";
    case OutcomeStatus::library_error: return "library_error";
  }
  return "?";
}

template <class T>
Outcome Integrator<T>::steps(double, double, long) {
  return {OutcomeStatus::library_error, name() + " is adaptive: it advances to the driver's stops (advance_to)"};
}
template <class T>
Outcome Integrator<T>::advance_to(double) {
  return {OutcomeStatus::library_error, name() + " is a fixed-step method: the driver gives it its steps"};
}
template class Integrator<float>;
template class Integrator<double>;

namespace {
template <template <class> class M>
IntegratorInfo own(std::string name, int order, bool implicit, bool symplectic, bool second_order, std::string summary,
                   bool with_float = true) {
  IntegratorInfo info{std::move(name), order, implicit, false, symplectic, second_order, "wavetank", std::move(summary),
                      [] { return std::unique_ptr<Integrator<double>>(new M<double>()); }, {}, 0, {}};
  if (with_float) info.make_float = [] { return std::unique_ptr<Integrator<float>>(new M<float>()); };
  return info;
}
IntegratorInfo sundials(std::string name, int order, bool implicit, bool adaptive, std::string summary,
                        SundialsSpec spec) {
  spec.name = name;
  const std::size_t max_n = spec.linsol == SundialsLinSol::dense ? kDenseMaxUnknowns : 0;
  return {std::move(name), order, implicit, adaptive, false, false, "sundials", std::move(summary),
          [spec] { return make_sundials(spec); }, {}, max_n, {}};
}

// The options of the new methods: keys of the scene's [integrator] table.
Options& options(Scene& s) { return s.integrator_options; }
Key<Scene> int_option(const std::string& name, long long def, KeyRange range, const std::string& doc) {
  return option_key<Scene>(name, KeyType::integer, options, def, range, doc);
}
Key<Scene> number_option(const std::string& name, double def, KeyRange range, const std::string& doc) {
  return option_key<Scene>(name, KeyType::number, options, def, range, doc);
}
std::vector<Key<Scene>> xpbd_keys() {
  return {int_option("substeps", XpbdDefaults::substeps, closed(1, 1e6), "substeps of dt / substeps per step"),
          int_option("iterations", XpbdDefaults::iterations, closed(1, 1e6), "constraint sweeps per substep"),
          number_option("spring_damping", XpbdDefaults::spring_damping, non_negative(),
                        "XPBD damping beta along each spring (0: only the model's gamma, which enters as m + h gamma)")};
}
std::vector<Key<Scene>> trig_keys() {
  return {option_key<Scene>("filter", KeyType::choice, options, std::string(TrigDefaults::filter), {},
                            "filter pair (psi, phi) of the Gautschi-type method",
                            {"hochbruck_lubich", "gautschi", "garcia_archilla", "hairer_lubich", "deuflhard"}),
          option_key<Scene>("route", KeyType::choice, options, std::string(TrigDefaults::route), {},
                            "matrix functions: auto (FFTW transforms where the edges allow, else Lanczos) or krylov",
                            {"auto", "krylov"}),
          number_option("krylov_tol", TrigDefaults::krylov_tol, {0, 1, true, true},
                        "Lanczos: relative change between checks at which it stops"),
          int_option("krylov_max", TrigDefaults::krylov_max, closed(4, 10000),
                     "Lanczos: most steps per application (more is a failure)")};
}

// ERKStep with a named table: adaptive (embedded pair) and fixed-step variants
void add_erk(std::vector<IntegratorInfo>& t, const std::string& name, int order, const std::string& table) {
  const int id = arkode_erk_table(table);
  t.push_back(sundials("arkode_erk_" + name, order, false, true, "ARKODE ERKStep " + table + ", error-controlled",
                       {"", SundialsKind::arkode_erk, SundialsLinSol::spgmr, id, false}));
  t.push_back(sundials("arkode_erk_" + name + "_fixed", order, false, false,
                       "ARKODE ERKStep " + table + ", fixed step dt (no error control)",
                       {"", SundialsKind::arkode_erk, SundialsLinSol::spgmr, id, true}));
}

std::vector<IntegratorInfo> build_table() {
  std::vector<IntegratorInfo> t = {
      own<ForwardEuler>("forward_euler", 1, false, false, false, "explicit Euler on y = [x; v]: y += dt f(y)"),
      own<SymplecticEuler>("symplectic_euler", 1, false, true, true,
                           "the paper's step: v += a dt, then x += v dt (kick-drift)"),
      own<FusedSymplecticEulerIntegrator>("symplectic_euler_fused", 1, false, true, true,
                                          "symplectic_euler by the fused one-pass kernel (same values); "
                                          "refuses objects and force disturbances"),
      own<VelocityVerlet>("velocity_verlet", 2, false, true, true,
                          "kick-drift-kick; damping split off exactly (Strang), so 2nd order with gamma > 0"),
      own<RungeKutta4>("rk4", 4, false, false, false, "classic 4-stage Runge-Kutta on y = [x; v]"),
      own<SspRk2>("ssp_rk2", 2, false, false, false,
                  "strong-stability-preserving RK2 (Heun, Shu-Osher form): keeps what forward Euler keeps"),
      own<SspRk3>("ssp_rk3", 3, false, false, false,
                  "strong-stability-preserving RK3 of Shu and Osher: convex forward-Euler stages, SSP coefficient 1"),
      own<BackwardEuler>("backward_euler", 1, true, false, true,
                         "Newton on v1 with sparse LDLT of M + dt gamma - dt^2 K (Eigen, pattern analysed once)"),
      own<ImplicitMidpoint>("implicit_midpoint", 2, true, true, true,
                            "Newton on the midpoint velocity, sparse LDLT of M + dt/2 gamma - dt^2/4 K (Eigen)"),
      own<Yoshida4>("yoshida4", 4, false, true, true,
                    "Yoshida / Forest-Ruth triple jump of Verlet, w1 = 1/(2 - 2^(1/3)); damping an exact "
                    "drift-damping sub-flow; 3 forces a step"),
      own<BlanesMoan4>("blanes_moan4", 4, false, true, true,
                       "Blanes-Moan 2002 optimised RKN splitting SRKN_6^b; damping an exact drift-damping "
                       "sub-flow; 6 forces a step"),
      sundials("cvode_adams", 12, true, true,
               "CVODE Adams-Moulton, variable order 1-12 (order = max); Newton + matrix-free SPGMR, exact J v",
               {"", SundialsKind::cvode_adams, SundialsLinSol::spgmr, -1, false}),
      sundials("cvode_bdf", 5, true, true,
               "CVODE BDF, variable order 1-5 (order = max); Newton + matrix-free SPGMR, exact J v",
               {"", SundialsKind::cvode_bdf, SundialsLinSol::spgmr, -1, false}),
      sundials("cvode_bdf_dense", 5, true, true,
               "CVODE BDF 1-5, Newton + dense LU of the exact Jacobian: small grids only (<= " +
                   std::to_string(kDenseMaxUnknowns) + " unknowns)",
               {"", SundialsKind::cvode_bdf, SundialsLinSol::dense, -1, false}),
      sundials("cvode_bdf_klu", 5, true, true,
               "CVODE BDF 1-5, Newton + sparse direct LU (SUNDIALS' KLU, SuiteSparse, AMD order) of the exact "
               "Jacobian in CSR: no size limit, but LU of a 2-D grid fills to its bandwidth (about a second a "
               "factorisation at 50 x 50 full model here)",
               {"", SundialsKind::cvode_bdf, SundialsLinSol::klu, -1, false}),
  };
  {  // the same BDF with the velocity Schur complement: half the unknowns, symmetric, no pivoting
    IntegratorInfo r = sundials("cvode_bdf_schur", 5, true, true,
                                "CVODE BDF 1-5, Newton through the velocity Schur complement M + gamma Gamma - "
                                "gamma^2 K of the exact Jacobian, sparse LDLT (Eigen, AMD order, pattern analysed "
                                "once): any grid; second-order models",
                                {"", SundialsKind::cvode_bdf, SundialsLinSol::schur, -1, false});
    r.second_order = true;
    t.push_back(std::move(r));
  }
  // real-time graphics: XPBD and the local-global solver of fast mass-spring / projective dynamics
  const std::string xpbd_limit =
      "; as iterations -> inf: C + alpha~ lambda = 0 with M'(x - x~) = sum of grad C dlambda at the iterates, "
      "i.e. backward Euler up to the bonds' turning during the iteration, O(hs^4) per substep (exact for linear "
      "constraints)";
  t.push_back(own<XpbdGaussSeidel>("xpbd", 1, true, false, true,
                                   "XPBD, Gauss-Seidel over the springs, compliance 1/c, gamma as XPBD damping "
                                   "(m + h gamma)" + xpbd_limit));
  t.back().keys = xpbd_keys();
  t.push_back(own<XpbdJacobi>("xpbd_jacobi", 1, true, false, true,
                              "XPBD, Jacobi (all springs from the same x, denominators at their Gershgorin bound), "
                              "compliance 1/c, gamma as XPBD damping (m + h gamma)" + xpbd_limit));
  t.back().keys = xpbd_keys();
  {
    IntegratorInfo lg{"local_global", 1, true, false, false, true, "wavetank",
                      "fast mass-spring / projective dynamics (Liu et al. 2013): local spring projections, "
                      "global M' + h^2 L by sparse Cholesky factorised once per dt; as iterations -> inf exactly "
                      "backward Euler",
                      [] { return std::unique_ptr<Integrator<double>>(new LocalGlobal()); }, {}, 0, {}};
    lg.keys = {int_option("iterations", LocalGlobalDefaults::iterations, closed(1, 1e6),
                          "local-global iterations per step")};
    t.push_back(std::move(lg));
  }
  // numerical analysis for oscillatory problems: the trigonometric method
  {
    IntegratorInfo tr{"gautschi", 2, false, false, false, true, "wavetank",
                      "Gautschi-type trigonometric method (Hochbruck-Lubich filters) for x'' = -L x + g(x), L the "
                      "lattice at rest by FFTW transforms or Lanczos, damping exact: exact in time for the linear "
                      "lattice at any dt",
                      [] { return std::unique_ptr<Integrator<double>>(new Trigonometric()); }, {}, 0, {}};
    tr.keys = trig_keys();
    tr.exact_linear = true;
    t.push_back(std::move(tr));
  }
  // IMEX: ARKStep additive Runge-Kutta, springs implicit (sparse Jacobian, KLU), damping and forcing explicit
  for (bool fixed : {false, true}) {
    const std::string name = std::string("arkode_imex_ark436") + (fixed ? "_fixed" : "");
    SundialsSpec spec{name, SundialsKind::arkode_imex, SundialsLinSol::klu,
                      arkode_dirk_table("ARKODE_ARK436L2SA_DIRK_6_3_4"), fixed,
                      arkode_erk_table("ARKODE_ARK436L2SA_ERK_6_3_4")};
    IntegratorInfo r = sundials(name, 4, true, !fixed,
                                std::string("ARKODE ARKStep IMEX ARK4(3)6L: springs implicit (Newton, sparse CSR "
                                            "Jacobian, KLU), damping and external forces explicit") +
                                    (fixed ? ", fixed step dt" : ", error-controlled"),
                                spec);
    r.second_order = true;
    t.push_back(std::move(r));
  }
  add_erk(t, "heun_euler", 2, "ARKODE_HEUN_EULER_2_1_2");
  add_erk(t, "bogacki_shampine", 3, "ARKODE_BOGACKI_SHAMPINE_4_2_3");
  add_erk(t, "zonneveld", 4, "ARKODE_ZONNEVELD_5_3_4");
  add_erk(t, "dormand_prince", 5, "ARKODE_DORMAND_PRINCE_7_4_5");
  add_erk(t, "fehlberg", 8, "ARKODE_FEHLBERG_13_7_8");
  t.push_back(sundials("arkode_dirk_sdirk534", 4, true, true,
                       "ARKODE ARKStep implicit-only ARKODE_SDIRK_5_3_4 (L-stable), Newton + SPGMR, exact J v",
                       {"", SundialsKind::arkode_dirk, SundialsLinSol::spgmr, arkode_dirk_table("ARKODE_SDIRK_5_3_4"),
                        false}));
  auto gsl = [&](const std::string& n, GslStepper st, int order, bool implicit, bool jac, bool fixed,
                 const std::string& summary) {
    const GslSpec spec{"gsl_" + n, st, fixed, jac};
    t.push_back({"gsl_" + n, order, implicit, !fixed, false, false, "gsl",
                 summary + (jac ? "; dense Jacobian: small grids only (<= " + std::to_string(kDenseMaxUnknowns) +
                                      " unknowns)"
                                : ""),
                 [spec] { return make_gsl(spec); }, {}, jac ? kDenseMaxUnknowns : 0, {}});
  };
  gsl("rk4", GslStepper::rk4, 4, false, false, true, "GSL odeiv2 classic RK4, fixed step dt");
  gsl("rkf45", GslStepper::rkf45, 5, false, false, false, "GSL odeiv2 Runge-Kutta-Fehlberg 4(5), adaptive");
  gsl("rkck", GslStepper::rkck, 5, false, false, false, "GSL odeiv2 Cash-Karp 4(5), adaptive");
  gsl("rk8pd", GslStepper::rk8pd, 8, false, false, false, "GSL odeiv2 Prince-Dormand 8(9), adaptive");
  gsl("rk2imp", GslStepper::rk2imp, 2, true, true, false, "GSL odeiv2 implicit Gauss RK2 (midpoint), adaptive");
  gsl("rk4imp", GslStepper::rk4imp, 4, true, true, false, "GSL odeiv2 implicit Gauss RK4, adaptive");
  gsl("bsimp", GslStepper::bsimp, 6, true, true, false,
      "GSL odeiv2 Bader-Deuflhard semi-implicit extrapolation (order = its typical 6), adaptive");
  gsl("msadams", GslStepper::msadams, 12, true, false, false,
      "GSL odeiv2 variable-order Adams 1-12 (order = max), functional iteration, adaptive");
  gsl("msbdf", GslStepper::msbdf, 5, true, true, false, "GSL odeiv2 variable-order BDF 1-5 (order = max), adaptive");
  return t;
}
}  // namespace

const std::vector<IntegratorInfo>& integrator_registry() {
  static const std::vector<IntegratorInfo> table = build_table();
  return table;
}

const IntegratorInfo* find_integrator(const std::string& name) {
  for (const auto& i : integrator_registry())
    if (i.name == name) return &i;
  return nullptr;
}

std::string integrator_names() {
  std::string s;
  for (const auto& i : integrator_registry()) s += (s.empty() ? "" : ", ") + i.name;
  return s;
}

void check_integrator_for(const IntegratorInfo* info, const std::string& name, const Scene& sc,
                          std::size_t state_size, bool second_order_model) {
  if (!info) throw SceneError("time.integrator", "unknown integrator '" + name + "'; known: " + integrator_names());
  if (sc.precision == Precision::float32 && !info->make_float)
    throw SceneError("model.precision", "integrator '" + info->name + "' runs in double precision only");
  if (info->second_order && !second_order_model)
    throw SceneError("time.integrator", "'" + info->name + "' needs a second-order (x, v) model; model '" + sc.model +
                                            "' is first-order (use a general method such as rk4 or cvode_bdf)");
  if (info->max_unknowns && state_size > info->max_unknowns)
    throw SceneError("time.integrator", "'" + info->name + "' needs a dense " + std::to_string(state_size) + "^2 matrix (" +
                                            std::to_string(state_size * state_size * 8 / (1 << 20)) +
                                            " MiB): small grids only (<= " + std::to_string(info->max_unknowns) +
                                            " unknowns; this scene has " + std::to_string(state_size) +
                                            "); the implicit methods with sparse solvers run it: cvode_bdf_schur, cvode_bdf_klu, "
                                            "backward_euler, implicit_midpoint, arkode_imex_ark436");
}

template <>
std::unique_ptr<Integrator<double>> make_integrator<double>(const std::string& name) {
  const auto* info = find_integrator(name);
  if (!info) throw std::invalid_argument("unknown integrator '" + name + "'; known: " + integrator_names());
  return info->make_double();
}

template <>
std::unique_ptr<Integrator<float>> make_integrator<float>(const std::string& name) {
  const auto* info = find_integrator(name);
  if (!info) throw std::invalid_argument("unknown integrator '" + name + "'; known: " + integrator_names());
  if (!info->make_float) throw std::invalid_argument("integrator '" + name + "' runs in double precision only");
  return info->make_float();
}

}  // namespace wavetank
