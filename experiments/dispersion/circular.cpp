// Circular waves from a Gaussian hump at rest (Cauchy-Poisson problem,
// docs/theory.md s.6) on a periodic n x n grid, s = 0.8, gamma 0: the spring-mass
// simulation (symplectic Euler), the exact linear lattice (LinearReference
// "lattice") and linear water (LinearReference "water", metres and seconds
// through the gravity_shallow fit: metres_per_h = L, seconds per unit T) on
// the same grid, the same front definition (outermost node on the +x axis
// with |z| >= 10 % of the grid's max |z|, front.hpp), compared in seconds.
// Then the open-water spectral synthesis (reference/ocean.hpp, Phillips
// spectrum, wind along x) through the same mapping: its axis modes' omega
// measured by the same zero-crossing method as the lattice modes, against
// water and the fitted lattice.
#include <algorithm>
#include <cmath>
#include <map>

#include "experiments/common/field_run.hpp"
#include "experiments/common/fit.hpp"
#include "experiments/dispersion/crossings.hpp"
#include "experiments/dispersion/parts.hpp"
#include "experiments/propagation/front.hpp"
#include "io/scene_io.hpp"
#include "reference/linear_reference.hpp"
#include "reference/ocean.hpp"

namespace wavetank::exp {

namespace {

struct Front {
  std::vector<double> t, r;
};

// first time the front reaches r (linear interpolation between samples); NaN if never
double arrival(const Front& f, double r) {
  for (std::size_t i = 1; i < f.t.size(); ++i)
    if (std::isfinite(f.r[i]) && f.r[i] >= r) {
      const double r0 = std::isfinite(f.r[i - 1]) ? f.r[i - 1] : 0.0;
      return f.t[i - 1] + (f.t[i] - f.t[i - 1]) * (r - r0) / std::max(f.r[i] - r0, 1e-300);
    }
  return NAN;
}

double front_of(const std::vector<double>& z, int n, double thr_frac) {
  double mx = 0;
  for (double v : z) mx = std::max(mx, std::abs(v));
  return front_radius(z, n, n, n / 2, n / 2, Ray{1, 0, "axis"}, 1.0, thr_frac * mx);
}

}  // namespace

void run_circular(const Args& a, const WaterMatch& wm, const Output& out, Checks& check, nlohmann::json& meta) {
  const int n = a.quick ? 61 : 121;
  const double R = 3.0, A = 1e-3, sample_dt = 0.8, r_lo = 6, r_stop = 0.4 * n, thr = 0.1;
  const Scene sc = own_scene(a, "circular.toml",
                             {{"grid.nx", static_cast<long long>(n)},
                              {"grid.ny", static_cast<long long>(n)},
                              {"model.s", wm.model_s},
                              {"disturbance.0.center", std::vector<double>{double(n / 2), double(n / 2)}},
                              {"disturbance.0.radius", R},
                              {"disturbance.0.amplitude", A}});
  const double c0 = membrane_speed(sc.params), t_max = 2.5 * r_stop / c0;
  const double T = wm.seconds_per_unit, L = wm.fit.metres_per_h;
  Table fronts({"source", "t", "t_s", "r_h", "r_m"});
  Table profiles({"source", "t", "t_s", "x_h", "x_m", "z"});
  std::map<std::string, Front> F;
  const double t_profile = std::floor(0.6 * r_stop / c0 / sample_dt) * sample_dt;
  auto record = [&](const std::string& src, double tt, const std::vector<double>& z) {
    const double r = front_of(z, n, thr);
    F[src].t.push_back(tt);
    F[src].r.push_back(r);
    fronts.row().add(src).add(tt).add(tt * T).add(r).add(r * L);
    if (std::abs(tt - t_profile) < 1e-9)
      for (int i = n / 2; i < n; ++i)
        profiles.row().add(src).add(tt).add(tt * T).add(double(i - n / 2)).add((i - n / 2) * L)
            .add(z[static_cast<std::size_t>(n / 2) * n + i]);
    return !(r >= r_stop);
  };
  progress("dispersion", "circular: spring-mass simulation");
  std::vector<double> z(static_cast<std::size_t>(n) * n), vz(z.size());
  const FieldRunResult run = run_fields<double>(sc, sample_dt, t_max, [&](double tt, const Model<double>& m,
                                                                          const double* x) {
    m.heights(x, z.data());
    return record("lattice_simulation", tt, z);
  });
  check(run.status == "completed", "circular: spring-mass run completes (" + run.status + ")");
  WaterMapping map;
  map.metres_per_h = L;
  map.seconds_per_unit = T;
  map.depth_m = wm.depth_m;
  map.water = wm.water;
  for (auto [kind, src] : {std::pair{ReferenceKind::lattice, "lattice_exact"}, {ReferenceKind::water, "water"}}) {
    progress("dispersion", std::string("circular: reference ") + src);
    LinearReference ref(sc, kind, map);
    const long ns = static_cast<long>(std::floor(t_max / sample_dt + 1e-9));
    for (long q = 0; q <= ns; ++q) {
      ref.state_at(q * sample_dt, z.data(), vz.data());
      if (!record(src, q * sample_dt, z)) break;
    }
  }
  fronts.write(out.path("circular_fronts.csv"));
  profiles.write(out.path("circular_profiles.csv"));
  Table sum({"source", "front_speed_h_per_unit", "front_speed_m_per_s", "speed_se", "n_fit", "arrival_r10_s",
             "arrival_r20_s", "arrival_r_stop_s", "r_stop_h", "status"});
  nlohmann::json js = nlohmann::json::object();
  std::map<std::string, double> speed, arr_stop;
  for (const char* src : {"lattice_simulation", "lattice_exact", "water"}) {
    const Front& f = F[src];
    std::vector<double> tt, rr;
    for (std::size_t i = 0; i < f.t.size(); ++i)
      if (std::isfinite(f.r[i]) && f.r[i] >= r_lo && f.r[i] <= r_stop) tt.push_back(f.t[i]), rr.push_back(f.r[i]);
    const LineFit lf = fit_line(tt, rr);
    const double a10 = arrival(f, 10) * T, a20 = arrival(f, 20) * T, as = arrival(f, r_stop) * T;
    speed[src] = lf.slope;
    arr_stop[src] = as;
    sum.row().add(src).add(lf.slope).add(lf.slope * L / T).add(lf.slope_se).add(static_cast<long>(lf.n)).add(a10)
        .add(a20).add(as).add(r_stop).add(lf.ok() && std::isfinite(as) ? "ok" : "front_not_resolved");
    js[src] = {{"front_speed_m_per_s", lf.slope * L / T}, {"arrival_r_stop_s", as}};
  }
  sum.write(out.path("circular_summary.csv"));
  // exact linear lattice vs simulation: A = 1e-3 keeps the cubic terms ~1e-6 relative and symplectic
  // Euler's phase error at the front's wavenumbers (k R <~ 2, omega dt <~ 0.3) is (omega dt)^2/24 <~ 0.4 %;
  // the 10 % front also moves by up to a sample interval: 2 % allowed on the arrival time.
  const double d_lat = arr_stop["lattice_simulation"] / arr_stop["lattice_exact"] - 1;
  check(std::isfinite(d_lat) && std::abs(d_lat) < 0.02,
        "circular: simulated front arrival at r_stop within 2 % of the exact lattice (" + std::to_string(d_lat) + ")");
  check(std::isfinite(arr_stop["water"]), "circular: the water front reaches r_stop");
  meta["circular"] = {{"grid", n}, {"hump_radius_h", R}, {"amplitude", A}, {"s", wm.model_s}, {"dt", 0.4},
                      {"integrator", "symplectic_euler"}, {"boundary", "periodic"}, {"front_threshold", thr},
                      {"metres_per_h", L}, {"seconds_per_unit", T}, {"depth_m", wm.depth_m},
                      {"t_profile", t_profile}, {"r_stop_h", r_stop}, {"sources", js},
                      {"arrival_rel_diff_sim_vs_exact", d_lat},
                      {"arrival_rel_diff_sim_vs_water", arr_stop["lattice_simulation"] / arr_stop["water"] - 1}};
}

void run_ocean(const Args& a, const WaterMatch& wm, const Output& out, Checks& check, nlohmann::json& meta) {
  const int n = a.quick ? 32 : 64;
  const Scene sc =
      own_scene(a, "ocean.toml", {{"grid.nx", static_cast<long long>(n)}, {"grid.ny", static_cast<long long>(n)}});
  OceanParams op;
  op.metres_per_h = wm.fit.metres_per_h;
  op.seconds_per_unit = wm.seconds_per_unit;
  op.depth_m = wm.depth_m;
  op.water = wm.water;
  op.wind_speed = 5.0;
  OceanSurface ocean(sc, op);
  const double L = op.metres_per_h, T = op.seconds_per_unit;
  // sampling: 40 samples per period of the fastest mode (k = pi / L), 8 periods of the slowest
  const double w_fast = water_omega(M_PI / L, wm.depth_m, wm.water) * T;
  const double w_slow = water_omega(2 * M_PI / (n * L), wm.depth_m, wm.water) * T;
  const double dt = 2 * M_PI / w_fast / 40, t_end = 8 * 2 * M_PI / w_slow;
  const long steps = static_cast<long>(std::ceil(t_end / dt));
  progress("dispersion", "ocean: " + std::to_string(steps) + " samples of the synthesis");
  const int P = n / 2;
  std::vector<double> z(static_cast<std::size_t>(n) * n), vz(z.size());
  auto project = [&](int p) {  // cos(k x) projection, summed over rows
    double s = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) s += z[static_cast<std::size_t>(j) * n + i] * std::cos(2 * M_PI * p * i / n);
    return s;
  };
  ocean.state_at(0, z.data(), vz.data());
  std::vector<ZeroCrossings> zc;
  for (int p = 1; p <= P; ++p) zc.emplace_back(project(p), dt);
  for (long st = 1; st <= steps; ++st) {
    ocean.state_at(st * dt, z.data(), vz.data());
    for (int p = 1; p <= P; ++p) zc[p - 1].push(st, project(p));
  }
  Table modes({"p", "k_rad_m", "lambda_m", "omega_ocean_rad_s", "omega_water_rad_s", "omega_lattice_fit_rad_s",
               "rel_err_ocean_vs_water", "rel_err_lattice_vs_water", "crossings", "status"});
  double worst = 0;
  for (int p = 1; p <= P; ++p) {
    const double k = 2 * M_PI * p / (n * L), ow = water_omega(k, wm.depth_m, wm.water);
    const double oo = zc[p - 1].omega() / T, ol = fitted_lattice_omega(wm.fit.kappa_per_s2, L, k);
    const bool ok = std::isfinite(oo);
    modes.row().add(p).add(k).add(2 * M_PI / k).add(oo).add(ow).add(ol).add(oo / ow - 1).add(ol / ow - 1)
        .add(zc[p - 1].count()).add(ok ? "ok" : "too_few_crossings");
    if (ok) worst = std::max(worst, std::abs(oo / ow - 1));
  }
  modes.write(out.path("ocean_modes.csv"));
  // each ocean mode is h0 e^{-iwt} + conj(h0(-k)) e^{iwt}: its projection is a sinusoid of frequency
  // w(k) exactly; the cubic crossing timing at 40 samples per period errs ~ (2 pi / 40)^5 ~ 1e-4 per
  // crossing, averaged over >= 8 periods: 1e-4 allowed.
  check(worst < 1e-4, "ocean synthesis: axis-mode omega equals the water dispersion within 1e-4 (worst " +
                          std::to_string(worst) + ")");
  meta["ocean"] = {{"grid", n}, {"spectrum", "phillips"}, {"wind_speed_m_s", op.wind_speed}, {"wind_dir_deg", 0},
                   {"metres_per_h", L}, {"seconds_per_unit", T}, {"depth_m", wm.depth_m}, {"sample_dt", dt},
                   {"t_end", t_end}, {"worst_rel_err_vs_water", worst}};
}

}  // namespace wavetank::exp
