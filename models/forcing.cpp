#include "models/forcing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "models/grid.hpp"

namespace wavetank {

GaussianTable sample_gaussian(const ModelParams& p, const DisturbanceSpec& d) {
  GaussianTable t;
  if (d.radius <= 0) {
    int i = static_cast<int>(std::lround(d.center[0] / p.h));
    int j = static_cast<int>(std::lround(d.center[1] / p.h));
    i = std::clamp(i, 0, p.nx - 1);
    j = std::clamp(j, 0, p.ny - 1);
    t.nodes.push_back(node_index(p, i, j));
    t.weights.push_back(d.amplitude);
    return t;
  }
  const double reach = d.cutoff * d.radius;
  const double inv2r2 = 1.0 / (2.0 * d.radius * d.radius);
  for (int j = 0; j < p.ny; ++j)
    for (int i = 0; i < p.nx; ++i) {
      double dx = i * p.h - d.center[0], dy = j * p.h - d.center[1];
      // periodic axes: nearest image
      const double Lx = p.nx * p.h, Ly = p.ny * p.h;
      if (p.periodic_x()) dx -= Lx * std::round(dx / Lx);
      if (p.periodic_y()) dy -= Ly * std::round(dy / Ly);
      const double r2 = dx * dx + dy * dy;
      if (r2 > reach * reach) continue;
      t.nodes.push_back(node_index(p, i, j));
      t.weights.push_back(d.amplitude * std::exp(-r2 * inv2r2));
    }
  return t;
}

GaussianTable sample_step(const ModelParams& p, const DisturbanceSpec& d) {
  GaussianTable t;
  for (int j = 0; j < p.ny; ++j)
    for (int i = 0; i < p.nx; ++i) {
      const double s = i * p.h - d.center[0];
      double w = s >= 0 ? 1.0 : 0.0;
      if (d.radius > 0) {
        if (s < -d.cutoff * d.radius) continue;
        w = 0.5 * std::erfc(-s / (std::sqrt(2.0) * d.radius));
      }
      if (w == 0) continue;
      t.nodes.push_back(node_index(p, i, j));
      t.weights.push_back(d.amplitude * w);
    }
  return t;
}

GaussianTable sample_noise(const ModelParams& p, const DisturbanceSpec& d) {
  GaussianTable t;
  if (d.radius > 0) {
    t = sample_gaussian(p, d);  // the reach only; the weights are replaced
  } else {
    for (int k = 0; k < p.nodes(); ++k) t.nodes.push_back(k);
    t.weights.assign(t.nodes.size(), d.amplitude);
  }
  std::mt19937_64 rng(static_cast<std::uint64_t>(d.seed));
  t.per_component.resize(3 * t.nodes.size());
  for (double& w : t.per_component) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), 53 random bits
    w = d.amplitude * (2 * u - 1);
  }
  return t;
}

Forcing::Forcing(const ModelParams& p, const Scene& scene) {
  for (const auto& d : scene.disturbances) {
    Item it{d, d.kind == DisturbanceKind::step    ? sample_step(p, d)
               : d.kind == DisturbanceKind::noise ? sample_noise(p, d)
                                                  : sample_gaussian(p, d)};
    if (d.kind == DisturbanceKind::force) forces.push_back(std::move(it));
    else impulses.push_back(std::move(it));
  }
}

bool Forcing::any_force_active(double t) const {
  for (const auto& f : forces)
    if (t >= f.spec.t && t < f.spec.t + f.spec.duration) return true;
  return false;
}

}  // namespace wavetank
