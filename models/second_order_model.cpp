// Shared parts of every second-order model: the equation of motion around
// the conservative forces, constraints, rigid objects, disturbances, energy
// and momentum.
#include "models/second_order_model.hpp"

#include <cmath>

#include "models/grid.hpp"

namespace wavetank {

template <class T>
SecondOrderModel<T>::SecondOrderModel(const Scene& scene) : Model<T>(scene) {
  const ModelParams& p = this->params_;
  if (has_half_cell(p)) {
    mass_factor_.resize(this->nodes());
    for (int j = 0; j < p.ny; ++j)
      for (int i = 0; i < p.nx; ++i) mass_factor_[node_index(p, i, j)] = wavetank::mass_factor(p, i, j);
  }
  sponge_ = sponge_rate_field(scene);
}

template <class T>
bool SecondOrderModel<T>::comp_free(int comp, int k) const {
  const NodeKind kd = constraints_.kind(k);
  if (kd == NodeKind::fixed) return false;
  if (kd == NodeKind::vertical) return components() == 1 || comp == 2;
  return true;
}

template <class T>
bool SecondOrderModel<T>::is_free(std::size_t d) const {
  const int comp = static_cast<int>(d / nodes());
  const int k = static_cast<int>(d % nodes());
  return comp_free(components() == 1 ? 2 : comp, k);
}

template <class T>
double SecondOrderModel<T>::damping_rate(std::size_t d) const {
  if (!is_free(d)) return 0.0;
  // half-cell nodes carry half mass AND half damping; the sponge adds its rate
  const double r = params_.gamma / params_.m;
  return sponge_.empty() ? r : r + sponge_[d % nodes()];
}

template <class T>
void SecondOrderModel<T>::add_external_forces(double t, T* f) const {
  const int nc = components();
  const std::size_t n = nodes();
  for (const auto& it : forcing_.forces) {
    if (!(t >= it.spec.t && t < it.spec.t + it.spec.duration)) continue;
    const auto& dir = it.spec.direction;
    for (std::size_t q = 0; q < it.table.nodes.size(); ++q) {
      const int k = it.table.nodes[q];
      const double w = it.table.weights[q];
      if (nc == 3) {
        f[k] += static_cast<T>(w * dir[0]);
        f[n + k] += static_cast<T>(w * dir[1]);
        f[2 * n + k] += static_cast<T>(w * dir[2]);
      } else {
        f[k] += static_cast<T>(w * dir[2]);
      }
    }
  }
}

template <class T>
void SecondOrderModel<T>::accel(double t, const T* x, const T* v, T* a) const {
  spring_forces(x, a);
  add_external_forces(t, a);
  const std::size_t n = nodes();
  const int nc = components();
  const T gamma = static_cast<T>(params_.gamma);
  if (mass_factor_.empty()) {
    const T inv_m = static_cast<T>(1.0 / params_.m);
    const std::size_t nd = ndof();  // hoisted: ndof() is virtual, in the condition it blocks SIMD
    for (std::size_t d = 0; d < nd; ++d) a[d] = (a[d] - gamma * v[d]) * inv_m;
  } else {
    for (int c = 0; c < nc; ++c)
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t d = c * n + k;
        // a half-cell edge node is half a node of the mirrored lattice: half
        // its mass and half its damping, so the rate gamma/m stays uniform
        const int kk = static_cast<int>(k);
        a[d] = (a[d] - static_cast<T>(params_.gamma * mass_factor(kk)) * v[d]) / static_cast<T>(node_mass(kk));
      }
  }
  if (!sponge_.empty())  // absorbing edges: the sponge layer's extra damping
    for (int c = 0; c < nc; ++c)
      for (std::size_t k = 0; k < n; ++k) a[c * n + k] -= static_cast<T>(sponge_[k]) * v[c * n + k];
  for (int k : constraints_.fixed_nodes())
    for (int c = 0; c < nc; ++c) a[c * n + k] = T(0);
  if (nc == 3)
    for (int k : constraints_.vertical_nodes()) a[k] = a[n + k] = T(0);
}

template <class T>
void SecondOrderModel<T>::rhs(double t, const T* y, T* ydot) const {
  const std::size_t nd = ndof();
  for (std::size_t d = 0; d < nd; ++d) ydot[d] = y[nd + d];
  accel(t, y, y + nd, ydot + nd);
}

template <class T>
void SecondOrderModel<T>::rhs_jac_vec(double, const T* y, const T* w, T* out) const {
  // [w_v; (d a / d x) w_x - C w_v]
  const std::size_t nd = ndof();
  accel_jac_vec(y, w, out + nd);
  for (std::size_t d = 0; d < nd; ++d) {
    out[d] = w[nd + d];
    out[nd + d] -= static_cast<T>(damping_rate(d)) * w[nd + d];
  }
}

template <class T>
void SecondOrderModel<T>::rhs_jacobian_triplets(double, const T* y, std::vector<Eigen::Triplet<double>>& trip) const {
  // [[0, I], [d a / d x, -C]]: the d a / d x block first, then I and -C
  accel_jacobian_triplets(y, trip);
  const int nd = static_cast<int>(ndof());
  for (auto& e : trip) e = Eigen::Triplet<double>(nd + e.row(), e.col(), e.value());
  for (int d = 0; d < nd; ++d) {
    trip.emplace_back(d, nd + d, 1.0);
    trip.emplace_back(nd + d, nd + d, -damping_rate(static_cast<std::size_t>(d)));
  }
}

template <class T>
void SecondOrderModel<T>::accel_jac_vec(const T* x, const T* w, T* out) const {
  spring_jac_vec(x, w, out);
  for (std::size_t d = 0; d < ndof(); ++d)
    out[d] = is_free(d) ? static_cast<T>(out[d] / node_mass(static_cast<int>(d % nodes()))) : T(0);
}

template <class T>
void SecondOrderModel<T>::accel_jacobian_triplets(const T* x, std::vector<Eigen::Triplet<double>>& trip) const {
  trip.clear();
  spring_jacobian(x, trip);
  std::size_t kept = 0;  // in place: held rows dropped, free rows divided by the node mass
  for (std::size_t q = 0; q < trip.size(); ++q) {
    const auto& e = trip[q];
    const std::size_t r = static_cast<std::size_t>(e.row());
    if (!is_free(r)) continue;
    trip[kept++] = Eigen::Triplet<double>(e.row(), e.col(), e.value() / node_mass(static_cast<int>(r % nodes())));
  }
  trip.resize(kept);
}

template <class T>
void SecondOrderModel<T>::accel_jacobian(const T* x, Eigen::SparseMatrix<double>& J) const {
  std::vector<Eigen::Triplet<double>> trip;
  accel_jacobian_triplets(x, trip);
  J.resize(static_cast<Eigen::Index>(ndof()), static_cast<Eigen::Index>(ndof()));
  J.setFromTriplets(trip.begin(), trip.end());
}

template <class T>
void SecondOrderModel<T>::project(double t, T* x, T* v) const {
  const std::size_t n = nodes();
  const int nc = components();
  for (int k : constraints_.fixed_nodes())
    for (int c = 0; c < nc; ++c) x[c * n + k] = v[c * n + k] = T(0);
  if (nc == 3)
    for (int k : constraints_.vertical_nodes()) x[k] = x[n + k] = v[k] = v[n + k] = T(0);
  const std::size_t zoff = nc == 3 ? 2 * n : 0;
  for (const auto& w : this->wavemakers_)  // driven edges: the prescribed elevation and its rate
    for (std::size_t q = 0; q < w.nodes().size(); ++q) {
      const auto k = static_cast<std::size_t>(w.nodes()[q]);
      x[zoff + k] = static_cast<T>(w.eta(t, q));
      v[zoff + k] = static_cast<T>(w.eta_dot(t, q));
    }
  if (constraints_.objects().empty()) return;
  const double h = params_.h;
  for (const auto& obj : constraints_.objects()) {
    const double vz = obj.velocity(t)[2];
    for (int j = 0; j < params_.ny; ++j)
      for (int i = 0; i < params_.nx; ++i) {
        const int k = node_index(params_, i, j);
        if (constraints_.kind(k) == NodeKind::fixed) continue;
        double px = i * h, py = j * h;
        if (nc == 3) {
          px += static_cast<double>(x[k]);
          py += static_cast<double>(x[n + k]);
        }
        double zlo, zhi;
        if (!obj.lower_surface(t, px, py, zlo, zhi)) continue;
        const double z = static_cast<double>(x[zoff + k]);
        if (z > zlo && z < zhi) {  // inside the object: onto its lower surface
          x[zoff + k] = static_cast<T>(zlo);
          v[zoff + k] = static_cast<T>(vz);
        }
      }
  }
}

template <class T>
void SecondOrderModel<T>::apply_impulse(std::size_t idx, T* x, T* v) const {
  const auto& it = forcing_.impulses.at(idx);
  T* target = it.spec.kind == DisturbanceKind::position ? x : v;
  const std::size_t n = nodes();
  const auto& dir = it.spec.direction;
  const auto& noise = it.table.per_component;
  for (std::size_t q = 0; q < it.table.nodes.size(); ++q) {
    const int k = it.table.nodes[q];
    const double w = it.table.weights[q];
    if (!noise.empty()) {  // independent values per component
      if (components() == 3) {
        target[k] += static_cast<T>(noise[3 * q] * dir[0]);
        target[n + k] += static_cast<T>(noise[3 * q + 1] * dir[1]);
      }
      target[(components() == 3 ? 2 * n : 0) + k] += static_cast<T>(noise[3 * q + 2] * dir[2]);
    } else if (components() == 3) {
      target[k] += static_cast<T>(w * dir[0]);
      target[n + k] += static_cast<T>(w * dir[1]);
      target[2 * n + k] += static_cast<T>(w * dir[2]);
    } else {
      target[k] += static_cast<T>(w * dir[2]);
    }
  }
}

template <class T>
Energy SecondOrderModel<T>::energy(const T* x, const T* v) const {
  Energy e;
  const std::size_t n = nodes();
  for (int c = 0; c < components(); ++c)
    for (std::size_t k = 0; k < n; ++k) {
      const double vk = static_cast<double>(v[c * n + k]);
      e.kinetic += 0.5 * node_mass(static_cast<int>(k)) * vk * vk;
    }
  e.potential = potential_energy(x);
  return e;
}

template <class T>
Momentum SecondOrderModel<T>::momentum(const T* x, const T* v) const {
  Momentum mo;
  const std::size_t n = nodes();
  const int nc = components();
  for (int j = 0; j < params_.ny; ++j)
    for (int i = 0; i < params_.nx; ++i) {
      const int k = node_index(params_, i, j);
      const double mk = node_mass(k);
      double p[3] = {i * params_.h, j * params_.h, 0.0}, vel[3] = {0, 0, 0};
      if (nc == 3) {
        for (int c = 0; c < 3; ++c) {
          p[c] += static_cast<double>(x[c * n + k]);
          vel[c] = static_cast<double>(v[c * n + k]);
        }
      } else {
        p[2] = static_cast<double>(x[k]);
        vel[2] = static_cast<double>(v[k]);
      }
      for (int c = 0; c < 3; ++c) mo.linear[c] += mk * vel[c];
      mo.angular[0] += mk * (p[1] * vel[2] - p[2] * vel[1]);
      mo.angular[1] += mk * (p[2] * vel[0] - p[0] * vel[2]);
      mo.angular[2] += mk * (p[0] * vel[1] - p[1] * vel[0]);
    }
  return mo;
}

template <class T>
void SecondOrderModel<T>::heights(const T* x, double* z) const {
  const std::size_t n = nodes();
  const std::size_t off = components() == 3 ? 2 * n : 0;
  for (std::size_t k = 0; k < n; ++k) z[k] = static_cast<double>(x[off + k]);
}

template <class T>
void SecondOrderModel<T>::positions(const T* x, double* p3) const {
  const std::size_t n = nodes();
  for (int j = 0; j < params_.ny; ++j)
    for (int i = 0; i < params_.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(node_index(params_, i, j));
      double* p = p3 + 3 * k;
      p[0] = i * params_.h;
      p[1] = j * params_.h;
      p[2] = 0.0;
      if (components() == 3) {
        for (int c = 0; c < 3; ++c) p[c] += static_cast<double>(x[c * n + k]);
      } else {
        p[2] = static_cast<double>(x[k]);
      }
    }
}

template <class T>
void SecondOrderModel<T>::velocities_of(const T* v, double* v3) const {
  const std::size_t n = nodes();
  for (std::size_t k = 0; k < n; ++k) {
    double* w = v3 + 3 * k;
    if (components() == 3) {
      for (int c = 0; c < 3; ++c) w[c] = static_cast<double>(v[c * n + k]);
    } else {
      w[0] = w[1] = 0.0;
      w[2] = static_cast<double>(v[k]);
    }
  }
}

template class SecondOrderModel<float>;
template class SecondOrderModel<double>;

}  // namespace wavetank
