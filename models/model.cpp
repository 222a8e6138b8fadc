// The parts every model shares: the grid, its held nodes and objects, the
// disturbance tables; vertex normals from positions(); the factories, which
// go through the model registry.
#include "models/model.hpp"

#include <cmath>
#include <limits>

#include "models/registry.hpp"
#include "models/second_order_model.hpp"

namespace wavetank {

// (models/registry.hpp)
double k_of_omega(const Scene& sc, const ModelInfo& info, double omega) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!info.omega) return nan;
  // the first of 64 steps across [0, pi / h] where omega(k) reaches omega
  // brackets it (a truncated operator's omega can turn NaN before pi / h:
  // its symbol goes negative there), then bisection inside the bracket
  const double kmax = 3.141592653589793 / sc.params.h;
  double lo = 0, hi = 0;
  for (int j = 1; j <= 64; ++j) {
    const double k = kmax * j / 64, w = info.omega(sc, k, 0);
    if (!std::isfinite(w)) return nan;
    if (w >= omega) {
      hi = k;
      break;
    }
    lo = k;
  }
  if (hi == 0) return nan;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (info.omega(sc, mid, 0) < omega ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

template <class T>
Model<T>::Model(const Scene& scene)
    : params_(scene.params), constraints_(scene.params, scene), forcing_(scene.params, scene) {
  if (scene.wavemakers.empty()) return;
  const ModelInfo& info = require_model(scene);
  for (const auto& w : scene.wavemakers)
    wavemakers_.emplace_back(params_, w, [&](double omega) { return k_of_omega(scene, info, omega); });
}

void grid_normals(const ModelParams& params, const double* p3, double* n3) {
  const int nx = params.nx, ny = params.ny;
  const double Lx = nx * params.h, Ly = ny * params.h;
  auto at = [&](int i, int j, int c) { return p3[3 * static_cast<std::size_t>(j * nx + i) + c]; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double du[3], dv[3];
      int i0 = i - 1, i1 = i + 1, j0 = j - 1, j1 = j + 1;
      double shx0 = 0, shx1 = 0, shy0 = 0, shy1 = 0;  // periodic wrap offsets
      if (params.periodic_x()) {
        if (i0 < 0) { i0 += nx; shx0 = -Lx; }
        if (i1 >= nx) { i1 -= nx; shx1 = Lx; }
      } else {
        i0 = std::max(i0, 0);
        i1 = std::min(i1, nx - 1);
      }
      if (params.periodic_y()) {
        if (j0 < 0) { j0 += ny; shy0 = -Ly; }
        if (j1 >= ny) { j1 -= ny; shy1 = Ly; }
      } else {
        j0 = std::max(j0, 0);
        j1 = std::min(j1, ny - 1);
      }
      for (int c = 0; c < 3; ++c) {
        du[c] = at(i1, j, c) - at(i0, j, c);
        dv[c] = at(i, j1, c) - at(i, j0, c);
      }
      du[0] += shx1 - shx0;
      dv[1] += shy1 - shy0;
      double nn[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
      const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
      double* out = n3 + 3 * static_cast<std::size_t>(j * nx + i);
      for (int c = 0; c < 3; ++c) out[c] = len > 0 ? nn[c] / len : (c == 2 ? 1.0 : 0.0);
    }
}

template <class T>
void Model<T>::normals(const T* y, double* n3) const {
  std::vector<double> p(3 * nodes());
  positions(y, p.data());
  grid_normals(params_, p.data(), n3);
}

template <>
std::unique_ptr<Model<double>> make_model<double>(const Scene& scene) {
  return require_model(scene).make_double(scene);
}

template <>
std::unique_ptr<Model<float>> make_model<float>(const Scene& scene) {
  const ModelInfo& info = require_model(scene);
  if (!info.make_float) throw SceneError("model.precision", "model '" + info.name + "' runs in double precision only");
  return info.make_float(scene);
}

template <class T>
std::unique_ptr<SecondOrderModel<T>> make_second_order_model(const Scene& scene) {
  auto m = make_model<T>(scene);
  auto* so = const_cast<SecondOrderModel<T>*>(m->second_order());
  if (!so)
    throw SceneError("model.kind", "model '" + m->name() + "' is first-order; this needs a second-order (x, v) model");
  m.release();  // owned by the returned pointer (the same object)
  return std::unique_ptr<SecondOrderModel<T>>(so);
}

template class Model<float>;
template class Model<double>;
template std::unique_ptr<SecondOrderModel<float>> make_second_order_model<float>(const Scene&);
template std::unique_ptr<SecondOrderModel<double>> make_second_order_model<double>(const Scene&);

}  // namespace wavetank
