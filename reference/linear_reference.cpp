#include "reference/linear_reference.hpp"

#include <algorithm>
#include <cmath>

#include "models/constraints.hpp"
#include "models/forcing.hpp"
#include "models/grid.hpp"
#include "models/registry.hpp"
#include "reference/mode_propagator.hpp"

namespace wavetank {

const char* to_string(ReferenceKind k) {
  switch (k) {
    case ReferenceKind::lattice: return "lattice";
    case ReferenceKind::scheme: return "scheme";
    case ReferenceKind::membrane: return "membrane";
    case ReferenceKind::water: return "water";
    case ReferenceKind::ocean: return "ocean";
  }
  return "?";
}

bool parse_reference_kind(const std::string& s, ReferenceKind& out) {
  for (auto k : {ReferenceKind::lattice, ReferenceKind::scheme, ReferenceKind::membrane, ReferenceKind::water,
                 ReferenceKind::ocean})
    if (s == to_string(k)) {
      out = k;
      return true;
    }
  return false;
}

namespace {

const char* side_key[4] = {"boundary.west", "boundary.east", "boundary.south", "boundary.north"};

}  // namespace

void check_linear_scene(const Scene& sc, ReferenceKind kind) {
  const auto& p = sc.params;
  if (!sc.objects.empty())
    throw SceneError("object[0]", "rigid objects act through contact (a nonlinear constraint); no linear reference "
                                  "represents them");
  if (!sc.wavemakers.empty())
    throw SceneError("wavemaker[0]", "a driven edge is not one of the lattice references' transforms' boundary "
                                     "conditions");
  for (int q = 0; q < 4; ++q)
    if (p.edges[static_cast<std::size_t>(q)] == EdgeKind::absorbing)
      throw SceneError(side_key[q], "an absorbing edge's sponge (a damping that varies in space) is not diagonal in "
                                    "any of the lattice references' transforms");
  const Constraints cons(p, sc);
  for (std::size_t k = 0; k < sc.disturbances.size(); ++k) {
    const auto& d = sc.disturbances[k];
    const std::string key = "disturbance[" + std::to_string(k) + "]";
    if (d.kind == DisturbanceKind::force)
      throw SceneError(key + ".kind", "force disturbances are not represented by the references (only velocity and "
                                      "position impulses)");
    if ((d.direction[0] != 0 || d.direction[1] != 0) && sc.model == "spring_mass" && cons.free_count() > 0)
      throw SceneError(key + ".direction", "in-plane components drive in-plane motion, which the vertical "
                                           "references do not represent");
  }
  const bool spring_kind = kind == ReferenceKind::lattice || kind == ReferenceKind::scheme ||
                           kind == ReferenceKind::membrane;
  if (spring_kind && p.s >= 1.0)
    throw SceneError("model.s", "s = " + std::to_string(p.s) + ": a linear " + to_string(kind) +
                                    " reference needs pre-tension s < 1. With s = 1 (the paper) the springs have no "
                                    "linear vertical stiffness (docs/theory.md s.1): vertical waves exist only through "
                                    "the cubic nonlinearity and their speed depends on the amplitude; s > 1 "
                                    "compresses the springs (negative stiffness)");
  if (kind == ReferenceKind::membrane || kind == ReferenceKind::water) {
    for (int axis = 0; axis < 2; ++axis) {
      const EdgeKind a = p.edges[2 * axis], b = p.edges[2 * axis + 1];
      if (kind == ReferenceKind::water && (a == EdgeKind::fixed || b == EdgeKind::fixed))
        throw SceneError(side_key[a == EdgeKind::fixed ? 2 * axis : 2 * axis + 1],
                         "water walls reflect with the same sign (docs/theory.md s.6); a fixed edge has no water "
                         "analogue: use vertical, half_cell or periodic");
      AxisTransform t;
      if (!axis_transform(a, b, /*reflecting_walls=*/true, t))
        throw SceneError(side_key[2 * axis + 1], std::string("the ") + to_string(kind) +
                                                     " reference needs matching edges on an axis (got " +
                                                     to_string(a) + " and " + to_string(b) + ")");
    }
    const int isl = island_constraint(sc);
    if (isl >= 0)
      throw SceneError("constraint[" + std::to_string(isl) + "]",
                       std::string("islands are not represented by the continuum ") + to_string(kind) + " reference");
  }
}

WaterConstants water_constants(const Scene& sc) {
  WaterConstants w;
  w.g = sc.water.g;
  w.sigma = sc.water.sigma_over_rho * w.rho;  // only sigma / rho enters any water relation
  return w;
}

WaterMapping water_mapping(const Scene& sc) {
  WaterMapping wm;
  wm.depth_m = sc.bathymetry.depth;
  wm.water = water_constants(sc);
  return wm;
}

std::unique_ptr<ModalBasis> make_basis(const Scene& sc, ReferenceKind kind, bool force_eigen) {
  // continuum kinds: a wall is a reflecting (Neumann) wall, through the edge
  // nodes for half_cell (DCT-I), half a cell beyond them for vertical (DCT-II)
  const bool walls = kind == ReferenceKind::membrane || kind == ReferenceKind::water;
  TransformLayout lay;
  if (force_eigen || !transform_layout(sc, walls, lay)) return std::make_unique<EigenBasis>(sc);
  if (sc.precision == Precision::float32) return std::make_unique<TransformBasis<float>>(sc.params, lay);
  return std::make_unique<TransformBasis<double>>(sc.params, lay);
}

LinearReference::LinearReference(const Scene& sc, ReferenceKind kind, const WaterMapping& water, bool force_eigen)
    : scene_(sc), kind_(kind), water_(water) {
  if (kind == ReferenceKind::ocean) throw std::invalid_argument("LinearReference: use OceanSurface for 'ocean'");
  check_linear_scene(sc, kind);
  const auto& p = sc.params;
  if (force_eigen && (kind == ReferenceKind::membrane || kind == ReferenceKind::water))
    throw std::invalid_argument("LinearReference: the eigen route has no continuum wavenumbers");
  basis_ = make_basis(sc, kind, force_eigen);
  const std::size_t M = basis_->modes();
  lambda_ = basis_->lambda();
  info_ = {{"reference", to_string(kind)}, {"route", basis_->route()}, {"transform_precision", basis_->precision()}};
  // Like with like: every mode damped at the rate the scene's model states in
  // its registry row (spring mass gamma/m, wave equation gamma, iWave alpha,
  // shallow water 0), so a run of the model and its reference differ only by
  // what the reference leaves out.
  const ModelInfo& row = require_model(sc);
  g_ = row.damping(sc);
  switch (kind) {
    case ReferenceKind::lattice:
    case ReferenceKind::scheme:
      info_["omega2"] = p.diagonals ? "2 c (1-s)/m (4 - Cx - Cy - 2 Cx Cy)" : "2 c (1-s)/m (2 - Cx - Cy)";
      if (kind == ReferenceKind::scheme) info_["dt"] = sc.time.dt;
      break;
    case ReferenceKind::membrane: {
      const double c0 = membrane_speed(p);
      for (std::size_t j = 0; j < M; ++j) lambda_[j] = c0 * c0 * basis_->wavenumber()[j] * basis_->wavenumber()[j];
      info_["c0"] = c0;
      break;
    }
    case ReferenceKind::water: {
      // The lattice's conventions, so that lattice and water compare like
      // with like: each mode damped at the model's rate (above), and the
      // k = 0 mode kept (lambda = 0 in both, so the mean moves as the
      // lattice's). Undamped water is the model's damping key at 0.
      const double m_per_len = water_.metres_per_h / p.h;  // metres per scene length unit
      double spu = water_.seconds_per_unit;
      double lam_h = water_.match_wavelength_h;
      if (spu <= 0) {
        if (p.s >= 1.0)
          throw SceneError("model.s", "matching water time to the lattice needs s < 1 (the paper's s = 1 lattice has "
                                      "no linear wave speed); give seconds_per_unit explicitly");
        if (lam_h <= 0) {
          const double r = sc.disturbances.empty() ? 0.0 : sc.disturbances[0].radius;
          lam_h = r > 0 ? 2 * M_PI * r / p.h : 8.0;
        }
        const double k = 2 * M_PI / (lam_h * p.h);  // per length unit
        const double w_lat = std::sqrt(lattice_omega2(p, k * p.h, 0.0));
        spu = w_lat / water_omega(k / m_per_len, water_.depth_m, water_.water);
        info_["matched_at"] = {{"wavelength_h", lam_h},
                               {"wavelength_m", lam_h * water_.metres_per_h},
                               {"direction", "x axis"},
                               {"rule", "lattice phase speed = water phase speed at this wavelength"}};
      }
      water_.seconds_per_unit = spu;
      for (std::size_t j = 0; j < M; ++j) {
        const double w = water_omega(basis_->wavenumber()[j] / m_per_len, water_.depth_m, water_.water) * spu;
        lambda_[j] = w * w;
      }
      info_["mapping"] = {{"metres_per_h", water_.metres_per_h},
                          {"seconds_per_unit", spu},
                          {"depth_m", water_.depth_m},
                          {"g", water_.water.g},
                          {"sigma", water_.water.sigma},
                          {"rho", water_.water.rho},
                          {"heights", "in scene length units (multiply by metres_per_h / h for metres)"},
                          {"walls", "reflecting, mirror plane through the edge nodes (DCT-I)"},
                          {"damping", "the model's linear damping rate (its registry row) on every mode, as the "
                                      "lattice references"},
                          {"mean", "the k = 0 mode kept, as the lattice references (lambda = 0: the mean of a "
                                   "velocity kick moves the whole surface)"}};
      break;
    }
    case ReferenceKind::ocean: break;
  }
  info_["damping_rate"] = g_;
  info_["damping_key"] = row.damping_key;  // empty: nothing damps the model
  // disturbances -> mode space, grouped by time
  const Forcing forcing(p, sc);
  const std::size_t n = static_cast<std::size_t>(p.nodes());
  std::vector<double> x(n), v(n);
  for (const auto& it : forcing.impulses) {
    Group* grp = nullptr;
    for (auto& g : groups_)
      if (same_time(sc, g.t, it.spec.t)) grp = &g;
    if (!grp) {
      groups_.push_back({it.spec.t, std::vector<std::complex<double>>(M), std::vector<std::complex<double>>(M)});
      grp = &groups_.back();
    }
    std::fill(x.begin(), x.end(), 0.0);
    std::fill(v.begin(), v.end(), 0.0);
    auto& target = it.spec.kind == DisturbanceKind::position ? x : v;
    const auto& noise = it.table.per_component;  // a noise disturbance's own vertical values
    for (std::size_t q = 0; q < it.table.nodes.size(); ++q)
      target[it.table.nodes[q]] += (noise.empty() ? it.table.weights[q] : noise[3 * q + 2]) * it.spec.direction[2];
    std::vector<std::complex<double>> cq(M), cv(M);
    basis_->to_modes(x.data(), cq.data());
    basis_->to_modes(v.data(), cv.data());
    for (std::size_t j = 0; j < M; ++j) {
      grp->q[j] += cq[j];
      grp->v[j] += cv[j];
    }
  }
  std::sort(groups_.begin(), groups_.end(), [](const Group& a, const Group& b) { return a.t < b.t; });
}

void LinearReference::set_initial_state(const double* x0, const double* v0) {
  const std::size_t M = lambda_.size();
  Group g{0.0, std::vector<std::complex<double>>(M), std::vector<std::complex<double>>(M)};
  basis_->to_modes(x0, g.q.data());
  basis_->to_modes(v0, g.v.data());
  groups_ = {std::move(g)};
  t_cur_ = -1;
}

LinearReference::~LinearReference() = default;

void LinearReference::advance_scheme(double t) {
  const std::size_t M = lambda_.size();
  const double tol = 1e-9 * std::max(1.0, scene_.time.t_end);
  if (!clock_ || t_cur_ < 0 || t < t_cur_ - tol) {  // (re)start at t = 0 on the driver's clock
    clock_ = std::make_unique<StepClock>(scene_, Forcing(scene_.params, scene_), false, scene_.time.dt);
    clock_->start();
    have_seg_ = false;
    t_cur_ = 0;
    next_group_ = 0;
    cq_.assign(M, 0.0);
    cv_.assign(M, 0.0);
  }
  auto apply_groups = [&]() {
    while (next_group_ < groups_.size() && groups_[next_group_].t <= t_cur_ + tol) {
      for (std::size_t j = 0; j < M; ++j) {
        cq_[j] += groups_[next_group_].q[j];
        cv_[j] += groups_[next_group_].v[j];
      }
      ++next_group_;
    }
  };
  auto run = [&](double h, long count) {  // count steps of size h: one matrix power per mode
    if (count <= 0) return;
    for (std::size_t j = 0; j < M; ++j) {
      const ModeMap m = power(scheme_step_map(lambda_[j], g_, h), count);
      const auto q = cq_[j], v = cv_[j];
      cq_[j] = m.qq * q + m.qv * v;
      cv_[j] = m.vq * q + m.vv * v;
    }
  };
  apply_groups();
  const double dt = scene_.time.dt;
  for (;;) {
    if (!have_seg_ && !(have_seg_ = clock_->next(seg_))) break;
    if (seg_.t1 > t + tol) break;
    // the segment's steps: `full` of dt and a last one, merged into one run when it is dt too
    if (seg_.h_last == dt) {
      run(dt, seg_.full + 1);
    } else {
      run(dt, seg_.full);
      run(seg_.h_last, 1);
    }
    t_cur_ = seg_.t1;
    have_seg_ = false;
    apply_groups();
  }
}

void LinearReference::state_at(double t, double* z, double* vz) {
  const std::size_t M = lambda_.size();
  if (kind_ == ReferenceKind::scheme) {
    advance_scheme(t);
    basis_->from_modes(cq_.data(), z);
    basis_->from_modes(cv_.data(), vz);
    return;
  }
  const double tol = 1e-9 * std::max(1.0, scene_.time.t_end);
  tq_.assign(M, 0.0);
  tv_.assign(M, 0.0);
  for (const auto& g : groups_) {
    if (g.t > t + tol) break;
    const double tau = std::max(0.0, t - g.t);
    for (std::size_t j = 0; j < M; ++j) {
      const ModeMap m = exact_mode_map(lambda_[j], g_, tau);
      tq_[j] += m.qq * g.q[j] + m.qv * g.v[j];
      tv_[j] += m.vq * g.q[j] + m.vv * g.v[j];
    }
  }
  basis_->from_modes(tq_.data(), z);
  basis_->from_modes(tv_.data(), vz);
}

nlohmann::json LinearReference::describe() const { return info_; }

}  // namespace wavetank
