// dispersion: omega(k) measured from standing modes of the spring-mass model
// against the pre-tensioned lattice theory (docs/theory.md s.2), its membrane
// limit and real water (docs/theory.md s.6) mapped to grid units at one
// wavelength; and, for the paper's s = 1, the amplitude dependence that rules
// out any linear dispersion relation (docs/theory.md s.1).
// Method: periodic nx x nx grid, initial position u_z = A cos(kx X + ky Y), at
// rest, gamma = 0; the mode amplitude q(t) = sum u_z cos(k.X) / sum cos^2 is
// recorded every step; Omega = pi (n - 1) / (t_n - t_1) from its n zero
// crossings (linear interpolation). Symplectic Euler turns omega into
// 2 asin(omega dt / 2) / dt (reference/dispersion.hpp).
#include <cmath>
#include <numbers>

#include "experiments/common/direct_run.hpp"
#include "experiments/common/session.hpp"
#include "experiments/dispersion/crossings.hpp"
#include "experiments/dispersion/parts.hpp"
#include "io/scene_io.hpp"
#include "reference/dispersion.hpp"

using namespace wavetank;

namespace {

constexpr double kPi = std::numbers::pi;

struct ModeCase {
  int n = 32;
  int p = 1, q = 0;          // kx = 2 pi p / n, ky = 2 pi q / n
  double s = 0.8, amplitude = 1e-3, dt = 0.05;
  bool diagonals = true;
  double periods = 20;       // run length in periods of the lattice theory
  double t_max = 2000;       // cap (s = 1 has no theory to size the run)
};

struct ModeResult {
  double omega = NAN;
  long crossings = 0;
  double t_run = 0;
  std::string status = "ok", message;
};

Scene mode_scene(const exp::Args& a, const ModeCase& c, double t_end) {
  return exp::own_scene(a, "mode.toml",
                        {{"grid.nx", static_cast<long long>(c.n)},
                         {"grid.ny", static_cast<long long>(c.n)},
                         {"grid.diagonals", c.diagonals},
                         {"model.s", c.s},
                         {"time.dt", c.dt},
                         {"time.t_end", t_end}});
}

ModeResult measure_mode(const exp::Args& a, const ModeCase& c, double omega_guess) {
  ModeResult r;
  const double t_end = std::min(c.t_max, c.periods * 2 * kPi / omega_guess);
  r.t_run = t_end;
  const long steps = static_cast<long>(std::ceil(t_end / c.dt - 1e-9));
  std::vector<double> times;
  for (long st = 1; st <= steps; ++st) times.push_back(st * c.dt);
  exp::DirectRun run(mode_scene(a, c, t_end), times);
  const int n = c.n;
  const double kx = 2 * kPi * c.p / n, ky = 2 * kPi * c.q / n;
  std::vector<double> w(run.nodes());
  double ww = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * n + i;
      w[k] = std::cos(kx * i + ky * j);
      ww += w[k] * w[k];
      run.uz(k) = c.amplitude * w[k];
    }
  run.start();
  std::vector<double> z;
  auto project = [&]() {
    run.heights(z);
    double s = 0;
    for (std::size_t k = 0; k < z.size(); ++k) s += z[k] * w[k];
    return s / ww;
  };
  exp::ZeroCrossings zc(project(), c.dt);
  for (long st = 1; st <= steps; ++st) {
    const double t = st * c.dt;
    if (!run.advance_to(t)) {
      r.status = "unstable";
      r.message = run.error();
      return r;
    }
    zc.push(st, project());
  }
  r.crossings = zc.count();
  if (r.crossings < 2) {
    r.status = "too_few_crossings";
    r.message = std::to_string(r.crossings) + " zero crossings in t = " + std::to_string(t_end);
    return r;
  }
  r.omega = zc.omega();
  return r;
}

ModelParams lattice(const ModeCase& c) {
  ModelParams L = default_scene().params;
  L.s = c.s;
  L.diagonals = c.diagonals;
  return L;
}

int run(int argc, char** argv) {
  exp::Session session(argc, argv, "dispersion",
                       "omega(k) of standing lattice modes vs lattice theory, membrane and water; s = 1 "
                       "amplitude dependence (symplectic Euler, periodic 32 x 32)");
  auto& [a, out, check] = session;
  const int n = a.quick ? 16 : 32;
  const double periods = a.quick ? 6 : 20;
  // Water mapping: metres per h and depth chosen for a small tank; seconds per
  // time unit fixed by matching the lattice (with diagonals, s = 0.8, axis) to
  // water at one wavelength.
  const double metres_per_h = 0.05, match_wavelength_h = 8.0;
  const WaterConstants water;
  const double depth_m = 0.1;
  ModelParams ref = default_scene().params;
  ref.s = 0.8;
  const double k_match = 2 * kPi / match_wavelength_h;  // rad per h
  const double seconds_per_time_unit =
      water_omega(k_match / metres_per_h, depth_m, water) > 0
          ? lattice_omega(ref, k_match, 0) / water_omega(k_match / metres_per_h, depth_m, water)
          : NAN;
  auto water_grid = [&](double k_h) { return water_omega(k_h / metres_per_h, depth_m, water) * seconds_per_time_unit; };

  // ---- 1. modes along the axis and the diagonal, with and without diagonal springs
  exp::Table modes({"direction", "diagonals", "s", "amplitude", "dt", "n", "p", "q", "kx_h", "ky_h", "k_h",
                    "omega_measured", "omega_lattice", "omega_lattice_se", "omega_membrane", "omega_water",
                    "rel_err_vs_lattice", "rel_err_vs_lattice_se", "rel_err_membrane", "rel_err_water", "crossings",
                    "t_run", "status", "message"});
  double worst_se = 0, worst_lat = 0, worst_bound = 0;
  int failed = 0;
  std::vector<int> ps;
  for (int p = 1; p <= n / 2; ++p)
    if (!a.quick || p == 1 || p == n / 4 || p == n / 2) ps.push_back(p);
  int done = 0;
  const int total = 4 * static_cast<int>(ps.size());
  for (bool diag : {true, false})
    for (const char* dir : {"axis", "diagonal"})
      for (int p : ps) {
        ModeCase c;
        c.n = n;
        c.p = p;
        c.q = std::string(dir) == "diagonal" ? p : 0;
        c.diagonals = diag;
        c.periods = periods;
        const auto L = lattice(c);
        const double kx = 2 * kPi * c.p / n, ky = 2 * kPi * c.q / n, kk = std::hypot(kx, ky);
        const double om = lattice_omega(L, kx, ky), om_se = symplectic_euler_omega(om, c.dt);
        const double om_mem = membrane_omega(L, kk), om_w = water_grid(kk);
        ++done;
        exp::progress("dispersion", "mode " + std::to_string(done) + "/" + std::to_string(total) + ": " + dir +
                                        " p = " + std::to_string(p) + (diag ? "" : " (no diagonals)"));
        const ModeResult r = measure_mode(a, c, om);
        const double e_lat = r.omega / om - 1, e_se = r.omega / om_se - 1;
        modes.row().add(dir).add(diag ? "true" : "false").add(c.s).add(c.amplitude).add(c.dt).add(n).add(c.p)
            .add(c.q).add(kx).add(ky).add(kk).add(r.omega).add(om).add(om_se).add(om_mem).add(om_w).add(e_lat)
            .add(e_se).add(om_mem / om - 1).add(diag ? om_w / om - 1 : NAN).add(r.crossings).add(r.t_run)
            .add(r.status).add(r.message);
        if (r.status != "ok") {
          ++failed;
          continue;
        }
        worst_se = std::max(worst_se, std::abs(e_se));
        worst_lat = std::max(worst_lat, std::abs(e_lat));
        worst_bound = std::max(worst_bound, std::pow(om * c.dt, 2) / 24);
      }
  modes.write(out.path("modes.csv"));
  check(failed == 0, "every s = 0.8 mode runs stably and crosses zero at least twice");
  // A single lattice mode of the linear periodic lattice is an exact eigenmode of
  // the scheme, so the only errors left are the O(A^2 / (1-s)) nonlinearity
  // (~1e-6 at A = 1e-3) and the zero-crossing timing (linear interpolation of a
  // sampled cosine: error << dt over >= 6 periods): 1e-4 is a safe bound.
  check(worst_se < 1e-4, "measured omega within 1e-4 of symplectic Euler's discrete lattice frequency (worst " +
                             std::to_string(worst_se) + ")");
  // Against the continuous-time lattice theory the scheme adds (omega dt)^2 / 24.
  check(worst_lat < 1.2 * worst_bound + 1e-4, "measured omega within (omega dt)^2/24 + 1e-4 of the lattice theory (worst " +
                                                  std::to_string(worst_lat) + ", bound " +
                                                  std::to_string(worst_bound) + ")");

  // ---- 2. time-step sweep: the O((omega dt)^2) shift and its correction
  exp::Table dts({"dt", "p", "k_h", "omega_measured", "omega_lattice", "omega_lattice_se", "rel_err_vs_lattice",
                  "rel_err_vs_lattice_se", "predicted_shift", "status"});
  for (double dt : {0.4, 0.2, 0.1, 0.05, 0.025}) {
    ModeCase c;
    c.n = n;
    c.p = n / 4;
    c.dt = dt;
    c.periods = periods;
    const auto L = lattice(c);
    const double kx = 2 * kPi * c.p / n, om = lattice_omega(L, kx, 0);
    const double om_se = symplectic_euler_omega(om, dt);
    exp::progress("dispersion", "dt sweep: dt = " + std::to_string(dt));
    const ModeResult r = measure_mode(a, c, om);
    dts.row().add(dt).add(c.p).add(kx).add(r.omega).add(om).add(om_se).add(r.omega / om - 1)
        .add(r.omega / om_se - 1).add(om_se / om - 1).add(r.status);
    if (dt == 0.4) {
      check(r.status == "ok" && std::abs(r.omega / om_se - 1) < 1e-4,
            "at the paper's dt = 0.4 the measured omega equals 2 asin(omega dt/2)/dt within 1e-4");
      check(r.status == "ok" && r.omega / om - 1 > 0.5 * (om_se / om - 1),
            "at dt = 0.4 symplectic Euler raises the frequency by about (omega dt)^2/24");
    }
  }
  dts.write(out.path("dt_sweep.csv"));

  // ---- 3. amplitude dependence: s = 1 (no linear vertical stiffness) vs s = 0.8
  exp::Table amp({"s", "amplitude", "p", "k_h", "dt", "omega_measured", "omega_lattice", "crossings", "t_run",
                  "status", "message"});
  const std::vector<double> amps = a.quick ? std::vector<double>{0.1, 0.4} : std::vector<double>{0.1, 0.2, 0.4, 0.8, 1.6};
  std::vector<double> om1;
  double om08_lo = NAN, om08_hi = NAN;
  for (double s : {1.0, 0.8})
    for (double A : amps) {
      ModeCase c;
      c.n = n;
      c.p = n / 8;  // k h = pi / 4
      c.s = s;
      c.amplitude = A;
      c.dt = 0.1;
      c.periods = periods;
      c.t_max = a.quick ? 300 : 1000;
      const auto L = lattice(c);
      const double kx = 2 * kPi * c.p / n;
      const double om = s < 1 ? lattice_omega(L, kx, 0) : NAN;
      exp::progress("dispersion", "amplitude: s = " + std::to_string(s) + ", A = " + std::to_string(A));
      // s = 1: size the run by t_max (no linear frequency exists)
      const ModeResult r = measure_mode(a, c, s < 1 ? om : 2 * kPi * periods / c.t_max);
      amp.row().add(s).add(A).add(c.p).add(kx).add(c.dt).add(r.omega).add(om).add(r.crossings).add(r.t_run)
          .add(r.status).add(r.message);
      if (s == 1.0) om1.push_back(r.omega);
      if (s == 0.8 && A == amps.front()) om08_lo = r.omega;
      if (s == 0.8 && A == amps[1]) om08_hi = r.omega;
    }
  amp.write(out.path("amplitude.csv"));
  // s = 1: the restoring force is cubic, so the 'frequency' grows ~ linearly with
  // A; over a factor 2+ in amplitude it must change by far more than any
  // numerical error (> 50 %). s = 0.8 at A <= 0.1..0.4 (kA <= 0.2): the
  // nonlinear shift is O((kA)^2 / (1-s)) but must stay below 25 % where s = 1 doubles.
  check(om1.size() >= 2 && std::isfinite(om1[0]) && std::isfinite(om1[1]) && om1[1] / om1[0] > 1.5,
        "s = 1: the measured frequency grows with amplitude (ratio > 1.5 for a 2x-4x larger amplitude)");
  check(std::isfinite(om08_lo) && std::isfinite(om08_hi) && std::abs(om08_hi / om08_lo - 1) < 0.25,
        "s = 0.8: the frequency changes by < 25 % over the same amplitudes");

  // ---- 4. water: GSL fit of the lattice, circular waves in metres and seconds, ocean synthesis
  nlohmann::json water_meta = nlohmann::json::object();
  const exp::WaterMatch wm = exp::run_water_fit(a.quick, out, check, water_meta);
  exp::run_circular(a, wm, out, check, water_meta);
  exp::run_ocean(a, wm, out, check, water_meta);

  nlohmann::json extra = {
      {"checks", check.json()},
      {"model", {{"kind", "spring_mass (full 3-D)"}, {"m", 4.0}, {"c", 7.0}, {"gamma", 0.0}, {"inv_sqrt", "exact"},
                 {"boundary", "periodic"}, {"n", n}}},
      {"integrator", "symplectic_euler"},
      {"precision", "double"},
      {"water_mapping", {{"metres_per_h", metres_per_h}, {"depth_m", depth_m},
                         {"match_wavelength_h", match_wavelength_h}, {"match_direction", "axis"},
                         {"matched_lattice", "s = 0.8, diagonals"}, {"seconds_per_time_unit", seconds_per_time_unit},
                         {"g", water.g}, {"sigma", water.sigma}, {"rho", water.rho}}}};
  extra.update(water_meta);
  exp::write_meta(a, out, extra);
  return exp::finish(a, out, check);
}

}  // namespace

int main(int argc, char** argv) { return exp::guarded_main("dispersion", argc, argv, run); }
