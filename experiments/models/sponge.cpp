#include "experiments/models/sponge.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <map>

#include "experiments/common/field_run.hpp"
#include "models/registry.hpp"
#include "reference/model_advice.hpp"
#include "reference/water_waves.hpp"
#include "run/check.hpp"
#include "run/sweep_plan.hpp"

namespace wavetank::models_exp {

SpongeProbe::SpongeProbe(const Scene& sc, double x_from, double x_to, double t_from, double t_to)
    : t_from_(t_from - 1e-9), t_to_(t_to + 1e-9), h_(sc.params.h) {
  if (sc.wavemakers.empty()) throw SceneError("wavemaker[0]", "the sponge scene needs a wave maker");
  period_ = sc.wavemakers[0].period;
  omega_ = 2 * M_PI / period_;
  i0_ = std::max(0, static_cast<int>(std::ceil(x_from / h_)));
  i1_ = std::min(sc.params.nx - 1, static_cast<int>(std::floor(x_to / h_)));
  z_.resize(sc.params.nodes());
  rhs_.assign(static_cast<std::size_t>(sc.params.nx), {0, 0, 0});
}

void SpongeProbe::sample(double t, const Model<double>& m, const double* y) {
  if (t < t_from_ || t > t_to_) return;
  m.heights(y, z_.data());
  const double b[3] = {std::cos(omega_ * t), std::sin(omega_ * t), 1.0};
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) gram_[p][q] += b[p] * b[q];
  for (int i = i0_; i <= i1_; ++i)  // row 0: the channel's waves are plane
    for (int p = 0; p < 3; ++p) rhs_[static_cast<std::size_t>(i)][static_cast<std::size_t>(p)] += b[p] * z_[i];
}

SpongeProbe::Result SpongeProbe::result(double x_ref) const {
  using C = std::complex<double>;
  Result r;
  Eigen::Matrix3d G;
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) G(p, q) = gram_[p][q];
  const auto lu = G.fullPivLu();
  // C(x) = a + i b: z = a cos(wt) + b sin(wt) = Re[C e^{-i w t}], so a wave
  // travelling towards +x, Re[A e^{i(kx - wt)}], has C = A e^{ikx}
  std::vector<C> c;
  for (int i = i0_; i <= i1_; ++i) {
    const auto& v = rhs_[static_cast<std::size_t>(i)];
    const Eigen::Vector3d s = lu.solve(Eigen::Vector3d(v[0], v[1], v[2]));
    c.emplace_back(s(0), s(1));
  }
  const int n = static_cast<int>(c.size());
  // the shift D: a quarter of the field's length scale, at least one node;
  // 2 cos(k D) = Re sum (C(x+D) + C(x-D)) conj C(x) / sum |C(x)|^2 (exact for
  // two plane waves; the least-squares value of the real factor otherwise)
  double num = 0, den = 0;
  const int shift = std::max(1, n / 8);
  for (int i = shift; i + shift < n; ++i) {
    num += std::real((c[static_cast<std::size_t>(i + shift)] + c[static_cast<std::size_t>(i - shift)]) *
                     std::conj(c[static_cast<std::size_t>(i)]));
    den += std::norm(c[static_cast<std::size_t>(i)]);
  }
  const double half = num / (2 * den);
  if (!(std::abs(half) < 1) || n < 3 * shift) {  // not an oscillation of one real k
    r.k_fit = r.r_abs = r.r_phase = r.a_incident = NAN;
    r.residual = INFINITY;
    return r;
  }
  // the smallest k with cos(k D) = half; D must then be below half a
  // wavelength (k D < pi), which n / 8 of a channel a few wavelengths long is
  r.k_fit = std::acos(half) / (shift * h_);
  Eigen::MatrixXcd A(n, 2);
  Eigen::VectorXcd b(n);
  for (int q = 0; q < n; ++q) {
    const double x = (i0_ + q) * h_;
    A(q, 0) = std::exp(C(0, r.k_fit * x));
    A(q, 1) = std::exp(C(0, -r.k_fit * x));
    b(q) = c[static_cast<std::size_t>(q)];
  }
  const Eigen::Vector2cd ab = A.colPivHouseholderQr().solve(b);
  r.residual = (A * ab - b).norm() / b.norm();
  r.a_incident = std::abs(ab(0));
  r.r_abs = std::abs(ab(1)) / std::abs(ab(0));
  // R at x_ref: the reflected over the incident wave there
  r.r_phase = std::arg(ab(1) * std::exp(C(0, -r.k_fit * x_ref)) / (ab(0) * std::exp(C(0, r.k_fit * x_ref))));
  return r;
}

// ---- the measurement over the models and widths

namespace {
constexpr double kInterior = 6.0;    // metres of channel in front of the layer (about two wavelengths)
constexpr double kFitFrom = 1.0;     // the fit starts 1 m from the wave maker
constexpr int kWindowPeriods = 4;    // periods per harmonic fit window
constexpr int kRoundTrips = 4;       // cavity round trips before the first window
// a fit that leaves more than this fraction of the field is not two plane waves
constexpr double kPlaneResidual = 0.05;
}  // namespace

std::vector<std::string> sponge_columns() {
  return {"variant", "model", "integrator", "h", "dt", "step_rule", "width_m", "width_wavelengths", "sponge_rate",
          "period_s", "t_end", "k_fit", "k_model", "k_water", "r_abs", "r_energy", "r_phase_rad", "fit_residual",
          "r_abs_change", "incident_amplitude_m", "status", "reason"};
}

void measure_sponges(const exp::Args& a, const std::string& path, double h, const std::vector<double>& widths_wl,
                     exp::Table& tab, exp::Checks& check) {
  const Scene base = exp::own_scene(a, "sponge.toml");
  const double period = base.wavemakers.at(0).period, omega = 2 * M_PI / period;
  WaterConstants wc;
  wc.g = base.water.g;
  wc.sigma = base.water.sigma_over_rho * wc.rho;
  const double d = base.bathymetry.depth;
  const double k_water = water_wavenumber(omega, d, wc), lambda = 2 * M_PI / k_water;
  // the slowest energy speed: water's group speed (the wave equation's c is faster)
  const double kd = k_water * d, cg = 0.5 * omega / k_water * (1 + 2 * kd / std::sinh(2 * kd));
  std::vector<std::string> labels;
  for (const auto& w : water_setups()) labels.push_back(w.label);
  const auto plan = sweep::expand(
      {}, {sweep::Axis::of("sponge_wavelengths", widths_wl), sweep::Axis::of("setup", labels)}, "models sponge");
  std::map<std::string, std::map<double, double>> r_by;  // setup -> width -> |R| (plane-wave fits only)
  for (const auto& pr : plan) {
    const double wl = pr.number("sponge_wavelengths"), width = wl * lambda;
    const WaterSetup& v = water_setup(pr.text("setup"));
    exp::progress("models", "sponge: " + v.label + ", width " + exp::fmt(wl) + " wavelengths (" + exp::fmt(width) +
                                " m), h = " + exp::fmt(h) + " m");
    const double L = kInterior + width;
    const double t_window = kWindowPeriods * period;
    const double t_end = base.wavemakers[0].ramp + L / cg + kRoundTrips * 2 * L / cg + 2 * t_window;
    auto& row = tab.row();
    row.add(v.label).add(v.model).add(v.integrator).add(h);
    const double nan = std::nan("");
    auto refuse = [&](const std::string& status, const std::string& why) {
      row.add(nan).add("").add(width).add(wl).add(base.sponge.rate).add(period).add(t_end);
      for (int q = 0; q < 9; ++q) row.add(nan);
      row.add(status).add(why);
      exp::progress("models", "  " + status + ": " + why);
    };
    Scene sc;
    std::string rule;
    double dt = 0;
    try {
      const long nx = std::lround(L / h) + 1;
      sc = setup_scene(path, v, h, {{"grid.nx", nx}, {"boundary.sponge_width", width}, {"time.t_end", t_end}},
                       a.set);
      check_runnable(sc);
      dt = stable_dt(sc, v, period / 16, &rule);
      use_step(sc, dt);
    } catch (const SceneError& e) {
      refuse("cannot_run", e.what());
      continue;
    }
    const double x_layer = (sc.params.nx - 1) * h - width;
    SpongeProbe late(sc, kFitFrom, x_layer, t_end - t_window, t_end);
    SpongeProbe early(sc, kFitFrom, x_layer, t_end - 2 * t_window, t_end - t_window);
    const auto run = exp::run_fields<double>(sc, late.sample_dt(), t_end,
                                             [&](double t, const Model<double>& m, const double* y) {
                                               late.sample(t, m, y);
                                               early.sample(t, m, y);
                                               return true;
                                             });
    const double k_model = k_of_omega(sc, require_model(sc), omega);
    row.add(dt).add(rule).add(width).add(wl).add(sc.sponge.rate).add(period).add(t_end);
    if (run.status != "completed") {
      for (int q = 0; q < 9; ++q) row.add(nan);
      row.add(run.status).add(run.message);
      check(run.status == "unstable", "sponge " + v.label + " width " + exp::fmt(wl) + " ran (" + run.message + ")");
      continue;
    }
    const auto r = late.result(x_layer), r0 = early.result(x_layer);
    const bool plane = r.residual < kPlaneResidual;
    row.add(r.k_fit).add(k_model).add(k_water).add(r.r_abs).add(r.r_abs * r.r_abs).add(r.r_phase).add(r.residual)
        .add(std::abs(r.r_abs - r0.r_abs)).add(r.a_incident).add(plane ? "completed" : "no_plane_wave")
        .add(plane ? "" : "the field in front of the layer is not two plane waves of one k (fit residual " +
                              exp::fmt(r.residual) + ")");
    exp::progress("models", "  |R| " + exp::fmt(r.r_abs) + ", k " + exp::fmt(r.k_fit) + " (model " +
                                exp::fmt(k_model) + "), residual " + exp::fmt(r.residual));
    if (!plane) continue;
    r_by[v.label][wl] = r.r_abs;
    // the method: the field's own k is the model's (its discrete dispersion);
    // the fit's k has the harmonic fit's error, O(residual)
    check(std::abs(r.k_fit - k_model) < std::max(0.01, r.residual) * k_model,
          "sponge " + v.label + " width " + exp::fmt(wl) + ": fitted k " + exp::fmt(r.k_fit) +
              " equals the model's k(omega) " + exp::fmt(k_model));
  }
  for (const auto& [label, by_w] : r_by)
    if (by_w.size() >= 2)
      check(by_w.rbegin()->second < by_w.begin()->second,
            "sponge " + label + ": the widest layer reflects less than the narrowest (|R| " +
                exp::fmt(by_w.rbegin()->second) + " against " + exp::fmt(by_w.begin()->second) + ")");
}

}  // namespace wavetank::models_exp
