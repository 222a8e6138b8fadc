#include "models/water.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "models/grid.hpp"

namespace wavetank {

std::vector<double> depth_field(const Scene& sc) {
  const ModelParams& p = sc.params;
  const BathymetrySpec& b = sc.bathymetry;
  std::vector<double> d(static_cast<std::size_t>(p.nodes()), b.depth);
  for (int j = 0; j < p.ny; ++j)
    for (int i = 0; i < p.nx; ++i) {
      const double x = i * p.h;
      double v = b.depth;
      switch (b.kind) {
        case BathymetryKind::flat: break;
        case BathymetryKind::slope: {
          const double w = std::clamp((x - b.x_start) / (b.x_end - b.x_start), 0.0, 1.0);
          v = b.depth + w * (b.shallow - b.depth);
          break;
        }
        case BathymetryKind::bar: {
          const double u = std::abs(x - b.center) / b.width;
          if (u < 1) v = b.depth + (b.shallow - b.depth) * 0.5 * (1 + std::cos(std::numbers::pi * u));
          break;
        }
        case BathymetryKind::map: {
          const std::size_t k = static_cast<std::size_t>(node_index(p, i, j));
          v = b.depth + (k < b.map.size() ? b.map[k] : 0.0) * (b.shallow - b.depth);
          break;
        }
      }
      d[static_cast<std::size_t>(node_index(p, i, j))] = v;
    }
  return d;
}

bool has_absorbing_edge(const ModelParams& p) {
  for (auto e : p.edges)
    if (e == EdgeKind::absorbing) return true;
  return false;
}

std::vector<double> sponge_rate_field(const Scene& sc) {
  const ModelParams& p = sc.params;
  if (!has_absorbing_edge(p)) return {};
  std::vector<double> r(static_cast<std::size_t>(p.nodes()), 0.0);
  const double X = (p.nx - 1) * p.h, Y = (p.ny - 1) * p.h, w = sc.sponge.width;
  for (int j = 0; j < p.ny; ++j)
    for (int i = 0; i < p.nx; ++i) {
      const double x = i * p.h, y = j * p.h;
      const double dist[4] = {x, X - x, y, Y - y};  // west, east, south, north
      double rate = 0;
      for (int q = 0; q < 4; ++q) {
        if (p.edges[static_cast<std::size_t>(q)] != EdgeKind::absorbing || dist[q] >= w) continue;
        const double u = 1 - dist[q] / w;
        rate = std::max(rate, sc.sponge.rate * u * u);
      }
      r[static_cast<std::size_t>(node_index(p, i, j))] = rate;
    }
  return r;
}

Wavemaker::Wavemaker(const ModelParams& p, const WavemakerSpec& spec, const std::function<double(double)>& k_of_omega)
    : spec_(spec) {
  omega_ = 2 * std::numbers::pi / spec.period;
  const double k = k_of_omega(omega_);
  ks_ = std::isfinite(k) ? k * std::sin(spec.angle_deg * std::numbers::pi / 180) : 0.0;
  const bool vertical_edge = spec.edge == Side::west || spec.edge == Side::east;
  const int n = vertical_edge ? p.ny : p.nx;
  for (int q = 0; q < n; ++q) {
    const int i = vertical_edge ? (spec.edge == Side::west ? 0 : p.nx - 1) : q;
    const int j = vertical_edge ? q : (spec.edge == Side::south ? 0 : p.ny - 1);
    nodes_.push_back(node_index(p, i, j));
    s_.push_back(q * p.h);
  }
}

double Wavemaker::ramp(double t) const {
  const double u = t - spec_.t_start;
  if (u <= 0) return 0;
  if (spec_.ramp <= 0 || u >= spec_.ramp) return 1;
  return 0.5 * (1 - std::cos(std::numbers::pi * u / spec_.ramp));
}

double Wavemaker::ramp_dot(double t) const {
  const double u = t - spec_.t_start;
  if (u <= 0 || spec_.ramp <= 0 || u >= spec_.ramp) return 0;
  return 0.5 * std::numbers::pi / spec_.ramp * std::sin(std::numbers::pi * u / spec_.ramp);
}

double Wavemaker::eta(double t, std::size_t q) const {
  return spec_.amplitude * ramp(t) * std::sin(omega_ * (t - spec_.t_start) - ks_ * s_[q]);
}

double Wavemaker::eta_dot(double t, std::size_t q) const {
  const double ph = omega_ * (t - spec_.t_start) - ks_ * s_[q];
  return spec_.amplitude * (ramp_dot(t) * std::sin(ph) + ramp(t) * omega_ * std::cos(ph));
}

}  // namespace wavetank
