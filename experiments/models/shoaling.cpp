#include "experiments/models/shoaling.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "models/water.hpp"
#include "reference/water_waves.hpp"

namespace wavetank::models_exp {

ShoalingProbe::ShoalingProbe(const Scene& sc) : sc_(sc) {
  if (sc.wavemakers.empty()) throw SceneError("wavemaker[0]", "the shoaling scene needs a wave maker");
  period_ = sc.wavemakers[0].period;
  omega_ = 2 * M_PI / period_;
  t_fit_ = sc.time.t_end - 2 * period_ - 1e-9;
  z_.resize(sc.params.nodes());
  rhs_.assign(static_cast<std::size_t>(sc.params.nx), {0, 0, 0});
}

void ShoalingProbe::sample(double t, const Model<double>& m, const double* y) {
  if (t < t_fit_) return;
  m.heights(y, z_.data());
  const double b[3] = {std::cos(omega_ * t), std::sin(omega_ * t), 1.0};
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) gram_[p][q] += b[p] * b[q];
  for (int i = 0; i < sc_.params.nx; ++i)
    for (int p = 0; p < 3; ++p) rhs_[static_cast<std::size_t>(i)][static_cast<std::size_t>(p)] += b[p] * z_[i];
}

ShoalingProbe::Result ShoalingProbe::result() const {
  Result r;
  Eigen::Matrix3d G;
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) G(p, q) = gram_[p][q];
  const auto lu = G.fullPivLu();
  const double h = sc_.params.h;
  const auto depth = depth_field(sc_);
  WaterConstants wc;
  wc.g = sc_.water.g;
  wc.sigma = sc_.water.sigma_over_rho * wc.rho;
  const double d0 = sc_.bathymetry.depth, x0 = sc_.bathymetry.x_start;
  const double x_sponge = (sc_.params.nx - 1) * h - sc_.sponge.width;
  double inc = 0;
  int n_inc = 0;
  for (int i = 0; i < sc_.params.nx; ++i) {
    const auto& v = rhs_[static_cast<std::size_t>(i)];
    const Eigen::Vector3d c = lu.solve(Eigen::Vector3d(v[0], v[1], v[2]));
    const double x = i * h, a = std::hypot(c(0), c(1));
    r.x.push_back(x);
    r.amplitude.push_back(a);
    r.ks.push_back(shoaling_coefficient(omega_, d0, depth[static_cast<std::size_t>(i)], wc));
    if (x >= 1.5 && x <= x0 - 1.5) inc += a, ++n_inc;
  }
  r.a_inc = n_inc ? inc / n_inc : std::nan("");
  double s2 = 0;
  int n = 0;
  const double x_mid = 0.5 * (sc_.bathymetry.x_end + x_sponge);
  double best_mid = INFINITY;
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    if (r.x[i] < x0 || r.x[i] > x_sponge - 0.5) continue;
    const double rel = r.amplitude[i] / r.a_inc - r.ks[i];
    r.err_rel = std::max(r.err_rel, std::abs(rel) / r.ks[i]);
    const double dm = rel * r.a_inc;  // amplitude error in metres (models.csv err_rms_m)
    s2 += dm * dm;
    ++n;
    if (std::abs(r.x[i] - x_mid) < best_mid) {
      best_mid = std::abs(r.x[i] - x_mid);
      r.err_shelf_m = std::abs(r.amplitude[i] - r.a_inc * r.ks[i]);
    }
  }
  r.err_rms = n ? std::sqrt(s2 / n) : std::nan("");
  return r;
}

}  // namespace wavetank::models_exp
