#include "experiments/models/diffraction.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "reference/maccamy_fuchs.hpp"
#include "reference/water_waves.hpp"

namespace wavetank::models_exp {

DiffractionProbe::DiffractionProbe(const Scene& sc) {
  if (sc.wavemakers.size() != 1 || sc.wavemakers[0].edge != Side::west || sc.wavemakers[0].angle_deg != 0)
    throw SceneError("wavemaker[0]", "the diffraction scene needs one wave maker on the west edge, at normal incidence");
  const ConstraintSpec* wall = nullptr;
  for (const auto& c : sc.constraints)
    if (c.kind == ConstraintKind::wall && c.shape == ShapeKind::disc) wall = &c;
  if (!wall || sc.constraints.size() != 1)
    throw SceneError("constraint[0]", "the diffraction scene needs one [[constraint]] kind = \"wall\", shape = \"disc\"");
  if (sc.bathymetry.kind != BathymetryKind::flat)
    throw SceneError("bathymetry.kind", "the diffraction reference is for a flat bottom");
  period_ = sc.wavemakers[0].period;
  omega_ = 2 * M_PI / period_;
  t_fit_ = sc.time.t_end - 2 * period_ - 1e-9;
  a0_ = sc.wavemakers[0].amplitude;
  radius_ = wall->radius;
  WaterConstants wc;
  wc.g = sc.water.g;
  wc.sigma = sc.water.sigma_over_rho * wc.rho;
  k_ = water_wavenumber(omega_, sc.bathymetry.depth, wc);
  const double lambda = 2 * M_PI / k_, cx = wall->center[0], cy = wall->center[1];
  const double h = sc.params.h;
  const int nx = sc.params.nx, ny = sc.params.ny;
  auto add = [&](const std::string& where, double coord, double x, double y) {
    Sampled s;
    s.p.where = where;
    s.p.coord = coord;
    s.p.exact = std::abs(maccamy_fuchs_eta_xy(k_, radius_, x, y, cx, cy));
    const int i = static_cast<int>(std::floor(x / h)), j = static_cast<int>(std::floor(y / h));
    if (i < 0 || j < 0 || i + 1 >= nx || j + 1 >= ny)
      throw SceneError("grid.nx", "the diffraction probe's point (" + std::to_string(x) + ", " + std::to_string(y) +
                                      ") lies outside the grid");
    const double fx = x / h - i, fy = y / h - j;
    s.node = {static_cast<std::size_t>(j) * nx + i, static_cast<std::size_t>(j) * nx + i + 1,
              static_cast<std::size_t>(j + 1) * nx + i, static_cast<std::size_t>(j + 1) * nx + i + 1};
    s.w = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
    pts_.push_back(s);
  };
  const double ring = radius_ + 0.25 * lambda;
  for (int q = 0; q <= 36; ++q) {
    const double th = q * M_PI / 36;
    add("ring", th, cx + ring * std::cos(th), cy + ring * std::sin(th));
  }
  for (double dx = ring; dx <= lambda + 1e-9; dx += lambda / 24) add("behind", dx, cx + dx, cy);
  z_.resize(sc.params.nodes());
}

void DiffractionProbe::sample(double t, const Model<double>& m, const double* y) {
  if (t < t_fit_) return;
  m.heights(y, z_.data());
  const double b[3] = {std::cos(omega_ * t), std::sin(omega_ * t), 1.0};
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) gram_[p][q] += b[p] * b[q];
  for (auto& s : pts_) {
    double z = 0;
    for (int c = 0; c < 4; ++c) z += s.w[static_cast<std::size_t>(c)] * z_[s.node[static_cast<std::size_t>(c)]];
    for (int p = 0; p < 3; ++p) s.rhs[static_cast<std::size_t>(p)] += b[p] * z;
  }
}

DiffractionProbe::Result DiffractionProbe::result() const {
  Result r;
  r.a0 = a0_;
  r.k = k_;
  r.radius = radius_;
  r.ka = k_ * radius_;
  Eigen::Matrix3d G;
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) G(p, q) = gram_[p][q];
  const auto lu = G.fullPivLu();
  double s2 = 0;
  for (const auto& s : pts_) {
    const Eigen::Vector3d c = lu.solve(Eigen::Vector3d(s.rhs[0], s.rhs[1], s.rhs[2]));
    Point p = s.p;
    p.amplitude = std::hypot(c(0), c(1)) / a0_;
    const double e = std::abs(p.amplitude - p.exact);
    r.err_max = std::max(r.err_max, e);
    s2 += e * e * a0_ * a0_;
    if (p.where == "ring" && std::abs(p.coord - M_PI) < 1e-12) r.err_front_m = e * a0_;
    r.points.push_back(p);
  }
  r.err_rms_m = std::sqrt(s2 / static_cast<double>(pts_.size()));
  return r;
}

}  // namespace wavetank::models_exp
