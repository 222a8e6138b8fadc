// The shallow-water model: the clear scalar implementation, line by line
// (every row for the x faces, every column for the y faces), with the face
// and cell formulas of models/shallow_water_flux.hpp.
#include "models/shallow_water.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <omp.h>

#include "models/grid.hpp"

namespace wavetank {

namespace {
std::vector<Key<Scene>> shallow_water_keys();
// A [model] key's value, or its declared default when the scene was not read
// with this model (a Scene built in code).
template <class V>
V option(const Scene& sc, const std::string& key) {
  const auto it = sc.model_options.find(key);
  if (it != sc.model_options.end()) return std::get<V>(it->second);
  for (const auto& k : shallow_water_keys())
    if (k.name == key) return std::get<V>(k.def);
  return V{};
}
}  // namespace

template <class T>
ShallowWaterModel<T>::ShallowWaterModel(const Scene& scene) : Model<T>(scene) {
  g_ = scene.water.g;
  tol_ = option<double>(scene, "dry_tolerance");
  const std::string lim = option<std::string>(scene, "limiter");
  limiter_ = lim == "mc" ? swe::Limiter::mc : lim == "first_order" ? swe::Limiter::first_order : swe::Limiter::minmod;
  flux_ = option<std::string>(scene, "flux") == "rusanov" ? swe::Flux::rusanov : swe::Flux::hll;
  b_ = depth_field(scene);
  for (auto& v : b_) v = -v;
  still_.resize(b_.size());
  for (std::size_t k = 0; k < b_.size(); ++k) still_[k] = std::max(0.0, b_[k]);
  sponge_ = sponge_rate_field(scene);
  area_.resize(b_.size());
  for (int j = 0; j < scene.params.ny; ++j)
    for (int i = 0; i < scene.params.nx; ++i)
      area_[static_cast<std::size_t>(node_index(scene.params, i, j))] = mass_factor(scene.params, i, j);
  // wall cells are outside the fluid: no area (mass, energy, momentum) and
  // reflecting faces (the sweep)
  if (this->constraints_.has_walls()) {
    wall_.assign(b_.size(), 0);
    for (std::size_t k = 0; k < b_.size(); ++k)
      if (this->constraints_.wall(static_cast<int>(k))) wall_[k] = 1, area_[k] = 0;
  }
  for (std::size_t w = 0; w < this->wavemakers_.size(); ++w)
    wavemaker_of_[static_cast<std::size_t>(this->wavemakers_[w].spec().edge)] = static_cast<int>(w);
  for (double v : b_) bt_.push_back(static_cast<T>(v));
  for (double v : still_) stillt_.push_back(static_cast<T>(v));
  for (double v : sponge_) sponget_.push_back(static_cast<T>(v));
}

template <class T>
void ShallowWaterModel<T>::rhs(double t, const T* y, T* ydot) const {
  fast_rhs(t, y, ydot, threads_for(this->nodes()));
}

template <class T>
void ShallowWaterModel<T>::reference_rhs(double t, const T* y, T* ydot) const {
  sweeps(t, y, ydot);
}

template <class T>
int ShallowWaterModel<T>::threads_for(std::size_t nodes) {
  return nodes >= kThreadedNodes ? omp_get_max_threads() : 1;
}

// The rows, then the columns, one line at a time: the clear order every
// cell's sum follows (the x faces' terms, then the y faces', then the sponge).
template <class T>
void ShallowWaterModel<T>::sweeps(double t, const T* y, T* ydot) const {
  const std::size_t n = this->nodes();
  const int nx = this->params_.nx, ny = this->params_.ny;
  std::fill(ydot, ydot + 3 * n, T(0));
  for (int j = 0; j < ny; ++j) sweep(t, y, ydot, true, j);
  for (int i = 0; i < nx; ++i) sweep(t, y, ydot, false, i);
  if (sponge_.empty()) return;
  for (std::size_t k = 0; k < n; ++k) {  // relaxation to the still state
    const T r = static_cast<T>(sponge_[k]);
    ydot[k] -= r * (std::max(y[k], static_cast<T>(b_[k])) - static_cast<T>(still_[k]));
    ydot[n + k] -= r * y[n + k];
    ydot[2 * n + k] -= r * y[2 * n + k];
  }
}

namespace {
// the central-difference step for a direction w at y
template <class T>
double fd_step(const T* y, const T* w, std::size_t m) {
  double ymax = 0, wmax = 0;
  for (std::size_t d = 0; d < m; ++d) {
    ymax = std::max(ymax, std::abs(double(y[d])));
    wmax = std::max(wmax, std::abs(double(w[d])));
  }
  return wmax > 0 ? std::cbrt(double(std::numeric_limits<T>::epsilon())) * (1 + ymax) / wmax : 0.0;
}
}  // namespace

template <class T>
void ShallowWaterModel<T>::rhs_jac_vec(double t, const T* y, const T* w, T* out) const {
  const std::size_t m = state_size();
  const double e = fd_step(y, w, m);
  if (e == 0) return std::fill(out, out + m, T(0));
  std::vector<T> yp(m), ym(m), fm(m);
  for (std::size_t d = 0; d < m; ++d) {
    yp[d] = static_cast<T>(y[d] + e * w[d]);
    ym[d] = static_cast<T>(y[d] - e * w[d]);
  }
  rhs(t, yp.data(), out);
  rhs(t, ym.data(), fm.data());
  for (std::size_t d = 0; d < m; ++d) out[d] = static_cast<T>((double(out[d]) - fm[d]) / (2 * e));
}

template <class T>
void ShallowWaterModel<T>::rhs_jacobian_triplets(double t, const T* y, std::vector<Eigen::Triplet<double>>& trip) const {
  trip.clear();
  const ModelParams& p = this->params_;
  const std::size_t n = this->nodes(), m = state_size();
  // cells sx apart along x (sy along y) never reach a common cell's rhs
  const int sx = p.periodic_x() && p.nx % 5 ? p.nx : 5, sy = p.periodic_y() && p.ny % 5 ? p.ny : 5;
  std::vector<T> w(m), d(m);
  std::vector<int> rows;
  for (int comp = 0; comp < 3; ++comp)
    for (int cy = 0; cy < std::min(sy, p.ny); ++cy)
      for (int cx = 0; cx < std::min(sx, p.nx); ++cx) {
        std::fill(w.begin(), w.end(), T(0));
        for (int j = cy; j < p.ny; j += sy)
          for (int i = cx; i < p.nx; i += sx) w[comp * n + static_cast<std::size_t>(node_index(p, i, j))] = T(1);
        rhs_jac_vec(t, y, w.data(), d.data());
        for (int j = cy; j < p.ny; j += sy)
          for (int i = cx; i < p.nx; i += sx) {
            rows.clear();
            for (int s = -2; s <= 2; ++s) {
              const int ii = p.periodic_x() ? (i + s + p.nx) % p.nx : i + s;
              const int jj = p.periodic_y() ? (j + s + p.ny) % p.ny : j + s;
              if (ii >= 0 && ii < p.nx) rows.push_back(node_index(p, ii, j));
              if (s != 0 && jj >= 0 && jj < p.ny) rows.push_back(node_index(p, i, jj));
            }
            std::sort(rows.begin(), rows.end());
            rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
            const int col = comp * static_cast<int>(n) + node_index(p, i, j);
            for (int r : rows)
              for (int c2 = 0; c2 < 3; ++c2) {
                const double v = d[c2 * n + static_cast<std::size_t>(r)];
                if (v != 0) trip.emplace_back(c2 * static_cast<int>(n) + r, col, v);
              }
          }
      }
}

template <class T>
void ShallowWaterModel<T>::project(double, T* y) const {
  const std::size_t n = this->nodes();
  for (std::size_t k = 0; k < n; ++k) {
    const T b = static_cast<T>(b_[k]);
    if (y[k] < b) y[k] = b;  // no negative depth: dry land at its bottom
    if (y[k] - b <= static_cast<T>(tol_)) y[n + k] = y[2 * n + k] = T(0);
  }
}

template <class T>
void ShallowWaterModel<T>::apply_impulse(std::size_t idx, T* y) const {
  const auto& it = this->forcing_.impulses.at(idx);
  const std::size_t n = this->nodes();
  const auto& dir = it.spec.direction;
  for (std::size_t q = 0; q < it.table.nodes.size(); ++q) {
    const std::size_t k = static_cast<std::size_t>(it.table.nodes[q]);
    if (!wall_.empty() && wall_[k]) continue;  // outside the fluid
    const double w = it.table.weights[q];
    if (it.spec.kind == DisturbanceKind::velocity) {  // the horizontal velocity
      const double h = depth(y, k);
      y[n + k] += static_cast<T>(h * w * dir[0]);
      y[2 * n + k] += static_cast<T>(h * w * dir[1]);
    } else {  // position, step: the surface, never below the bottom
      y[k] = static_cast<T>(std::max(double(y[k]) + w * dir[2], b_[k]));
    }
  }
}

template <class T>
double ShallowWaterModel<T>::depth(const T* y, std::size_t k) const {
  return std::max(double(y[k]) - b_[k], 0.0);
}

template <class T>
double ShallowWaterModel<T>::mass(const T* y) const {
  double s = 0;
  for (std::size_t k = 0; k < this->nodes(); ++k) s += area_[k] * depth(y, k);
  return s * this->params_.h * this->params_.h;
}

template <class T>
double ShallowWaterModel<T>::max_signal_speed(const T* y) const {
  const std::size_t n = this->nodes();
  double s = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double h = depth(y, k), c = std::sqrt(g_ * h);
    const double u = h > tol_ ? y[n + k] / h : 0, v = h > tol_ ? y[2 * n + k] / h : 0;
    s = std::max(s, std::max(std::abs(u), std::abs(v)) + 2 * c);
  }
  return s;
}

template <class T>
Energy ShallowWaterModel<T>::energy(const T* y) const {
  const std::size_t n = this->nodes();
  Energy e;
  for (std::size_t k = 0; k < n; ++k) {
    const double h = depth(y, k), eta = b_[k] + h;
    if (h > tol_)
      e.kinetic += area_[k] * 0.5 * (double(y[n + k]) * y[n + k] + double(y[2 * n + k]) * y[2 * n + k]) / h;
    e.potential += area_[k] * 0.5 * g_ * (eta * eta - still_[k] * still_[k]);
  }
  const double dA = this->params_.h * this->params_.h;
  e.kinetic *= dA;
  e.potential *= dA;
  return e;
}

template <class T>
Momentum ShallowWaterModel<T>::momentum(const T* y) const {
  const ModelParams& p = this->params_;
  const std::size_t n = this->nodes();
  Momentum mo;
  const double dA = p.h * p.h;
  for (int j = 0; j < p.ny; ++j)
    for (int i = 0; i < p.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(node_index(p, i, j));
      const double qx = y[n + k] * dA * area_[k], qy = y[2 * n + k] * dA * area_[k];
      mo.linear[0] += qx;
      mo.linear[1] += qy;
      mo.angular[2] += i * p.h * qy - j * p.h * qx;
    }
  return mo;
}

template <class T>
void ShallowWaterModel<T>::heights(const T* y, double* z) const {
  for (std::size_t k = 0; k < this->nodes(); ++k) z[k] = b_[k] + depth(y, k);
}

template <class T>
void ShallowWaterModel<T>::positions(const T* y, double* p3) const {
  const ModelParams& p = this->params_;
  for (int j = 0; j < p.ny; ++j)
    for (int i = 0; i < p.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(node_index(p, i, j));
      p3[3 * k] = i * p.h;
      p3[3 * k + 1] = j * p.h;
      p3[3 * k + 2] = b_[k] + depth(y, k);
    }
}

template <class T>
void ShallowWaterModel<T>::velocities(double t, const T* y, double* v3) const {
  std::vector<T> ydot(state_size());  // once per snapshot frame, not per step
  rhs(t, y, ydot.data());
  for (std::size_t k = 0; k < this->nodes(); ++k) {
    v3[3 * k] = v3[3 * k + 1] = 0.0;
    v3[3 * k + 2] = depth(y, k) > 0 ? static_cast<double>(ydot[k]) : 0.0;
  }
}

template class ShallowWaterModel<float>;
template class ShallowWaterModel<double>;

// ------------------------------------------------------------ registry row
namespace {

std::vector<Key<Scene>> shallow_water_keys() {
  return {
      model_key("limiter", KeyType::choice, std::string("minmod"), any_value(),
                "MUSCL slope limiter of eta, h and the velocities: minmod, mc (monotonised central) or "
                "first_order (no reconstruction)",
                {"minmod", "mc", "first_order"}),
      model_key("flux", KeyType::choice, std::string("hll"), any_value(),
                "numerical flux at the faces: hll (dry-bed wave speeds) or rusanov (local Lax-Friedrichs)",
                {"hll", "rusanov"}),
      model_key("dry_tolerance", KeyType::number, 1e-6, positive(),
                "a cell with depth at most this (length units) is dry: velocity 0, no reconstruction"),
  };
}

// Refusals beyond the feature list: what each disturbance kind moves.
void check_shallow_water(const Scene& sc) {
  for (std::size_t q = 0; q < sc.disturbances.size(); ++q) {
    const auto& d = sc.disturbances[q];
    const std::string key = "disturbance[" + std::to_string(q) + "].direction";
    if (d.kind == DisturbanceKind::velocity && d.direction[2] != 0)
      throw SceneError(key, "model 'shallow_water' has no vertical velocity: a velocity disturbance needs "
                            "direction (x, y, 0) (it adds to the depth-averaged horizontal velocity)");
    if (d.kind != DisturbanceKind::velocity && (d.direction[0] != 0 || d.direction[1] != 0))
      throw SceneError(key, "model 'shallow_water' moves the surface vertically only: the direction must be (0, 0, z)");
  }
  for (std::size_t q = 0; q < sc.wavemakers.size(); ++q)
    for (std::size_t r = 0; r < q; ++r)
      if (sc.wavemakers[q].edge == sc.wavemakers[r].edge)
        throw SceneError("wavemaker[" + std::to_string(q) + "].edge",
                         "model 'shallow_water' drives an edge by one wave maker only");
}

// Linear long waves over the scene's (deep-side) depth: omega = sqrt(g d) |k|.
double shallow_water_omega(const Scene& sc, double kx, double ky) {
  return std::sqrt(sc.water.g * sc.bathymetry.depth) * std::hypot(kx, ky);
}

}  // namespace

ModelInfo shallow_water_model_info() {
  ModelInfo m = model_row<ShallowWaterModel>(
      "shallow_water",
      "nonlinear shallow-water equations (h, hu, hv) on the depth field: well-balanced, positive "
      "finite volumes (hydrostatic reconstruction, MUSCL, HLL), wet/dry fronts; first-order y' = F");
  m.second_order = false;
  m.features = {.edges = {EdgeKind::vertical, EdgeKind::periodic, EdgeKind::half_cell, EdgeKind::absorbing},
                .fixed_constraints = false,
                .vertical_constraints = false,
                .wall_constraints = true,
                .objects = false,
                .disturbances = {DisturbanceKind::velocity, DisturbanceKind::position, DisturbanceKind::step},
                .bathymetry = true,
                .wavemakers = true};
  m.keys = shallow_water_keys();
  m.check = check_shallow_water;
  m.omega = shallow_water_omega;
  // no bottom friction: the linearised equations are undamped (the scheme's
  // own numerical dissipation is an error, not a parameter)
  m.damping = [](const Scene&) { return 0.0; };
  return m;
}

}  // namespace wavetank
