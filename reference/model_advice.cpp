#include "reference/model_advice.hpp"

#include <cmath>
#include <complex>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/scene_io.hpp"
#include "models/registry.hpp"
#include "models/second_order_model.hpp"
#include "models/water.hpp"
#include "reference/dispersion.hpp"
#include "reference/linear_reference.hpp"
#include "reference/modal_basis.hpp"
#include "reference/stability_bound.hpp"

namespace wavetank {

double spring_constant_for_water(double h, double m, double s, double g, double depth) {
  return m * g * depth / (3.0 * h * h * (1.0 - s));
}

namespace {

constexpr double kMass = 1.0;  // per node; only c / m enters the linear waves
constexpr double kS = 0.9;     // the pre-tension of the water-mapped lattice

Overrides spring_mass(const Scene& b, double h, double s) {
  // s = 1 (the paper) has no linear vertical stiffness: it gets the s = 0.9
  // lattice's spring constant, i.e. the same springs without the pre-tension.
  const double c = spring_constant_for_water(h, kMass, kS, b.water.g, b.bathymetry.depth);
  return {{"model.m", kMass}, {"model.c", c}, {"model.s", s}, {"model.gamma", 0.0}, {"grid.diagonals", true}};
}

Overrides with(Overrides o, const std::string& integrator) {
  o.push_back({"time.integrator", integrator});
  return o;
}

// The tank's length along an axis: n h when the axis is periodic or its wall
// lies half a cell beyond the edge nodes (vertical), (n - 1) h when it runs
// through them (half_cell, fixed); and the node count of length L at step h.
bool length_n_h(EdgeKind e) { return e == EdgeKind::periodic || e == EdgeKind::vertical; }
double domain_length(int n, double h, EdgeKind e) { return length_n_h(e) ? n * h : (n - 1) * h; }
int nodes_for(double L, double h, EdgeKind e) {
  const int n = static_cast<int>(std::lround(L / h));
  return length_n_h(e) ? n : n + 1;
}

}  // namespace

const std::vector<WaterSetup>& water_setups() {
  static const std::vector<WaterSetup> v = {
      {"spring-mass s=1 (paper)", "spring_mass", "symplectic_euler",
       "the paper's grid and method: s = 1, springs of the s = 0.9 water mapping",
       [](const Scene& b, double h) { return with(spring_mass(b, h, 1.0), "symplectic_euler"); }},
      {"spring-mass s=0.9", "spring_mass", "symplectic_euler",
       "pre-tensioned lattice with c0 = sqrt(g d) (the water mapping), the paper's method",
       [](const Scene& b, double h) { return with(spring_mass(b, h, kS), "symplectic_euler"); }},
      {"wave equation 5-pt", "wave_equation", "velocity_verlet", "c = sqrt(g d), 5-point Laplacian",
       [](const Scene&, double) { return with({{"model.laplacian", std::string("five_point")}}, "velocity_verlet"); }},
      {"wave equation 9-pt", "wave_equation", "velocity_verlet", "c = sqrt(g d), isotropic 9-point Laplacian",
       [](const Scene&, double) { return with({{"model.laplacian", std::string("nine_point")}}, "velocity_verlet"); }},
      {"iWave kernel P=6", "iwave", "velocity_verlet", "Tessendorf's convolution kernel, finite-depth dispersion",
       [](const Scene&, double) {
         return with({{"model.operator", std::string("kernel")}, {"model.P", 6LL},
                      {"model.dispersion", std::string("finite_depth")}},
                     "velocity_verlet");
       }},
      {"iWave spectral", "iwave", "velocity_verlet", "exact FFTW operator, finite-depth dispersion (periodic or walled tanks)",
       [](const Scene&, double) {
         return with({{"model.operator", std::string("spectral")}, {"model.dispersion", std::string("finite_depth")}},
                     "velocity_verlet");
       }},
      {"shallow water", "shallow_water", "ssp_rk3", "nonlinear SWE, finite volumes, hydrostatic reconstruction",
       [](const Scene&, double) { return with({}, "ssp_rk3"); }, 0.9},
  };
  return v;
}

const WaterSetup& water_setup(const std::string& label) {
  for (const auto& w : water_setups())
    if (w.label == label) return w;
  throw std::logic_error("no water setup '" + label + "'");
}

Scene setup_scene(const std::string& path, const WaterSetup& setup, double h, const Overrides& extra,
                  const std::vector<std::string>& set) {
  const Scene base = load_scene_for_model(path, setup.model, {}, set);
  Overrides ov;
  if (h > 0) {
    const auto& p = base.params;
    const double Lx = domain_length(p.nx, p.h, p.edges[0]), Ly = domain_length(p.ny, p.h, p.edges[2]);
    ov = {{"grid.nx", static_cast<long long>(nodes_for(Lx, h, p.edges[0]))},
          {"grid.ny", static_cast<long long>(nodes_for(Ly, h, p.edges[2]))},
          {"grid.h", h}};
  }
  for (auto& o : setup.overrides(base, h > 0 ? h : base.params.h)) ov.push_back(o);
  for (const auto& o : extra) ov.push_back(o);
  return load_scene_for_model(path, setup.model, ov, set);
}

void use_step(Scene& sc, double dt) {
  sc.time.dt = dt;
  sc.time.constraint_dt = dt;
}

double stable_dt(const Scene& sc, const WaterSetup& setup, double t_sample, std::string* rule) {
  double dt_max;
  std::ostringstream r;
  r << setup.step_fraction;
  if (require_model(sc).second_order) {
    // omega_max is a property of the stencil and h: a 20 x 20 copy has it
    Scene small = sc;
    small.params.nx = small.params.ny = 20;
    small.disturbances.clear();
    // islands only lower omega_max (held nodes leave a principal submatrix,
    // cut bonds a smaller sum of semi-definite bond terms), and a copy this
    // small may not reach them: the tank without them bounds the scene's
    small.constraints.clear();
    const auto m = make_second_order_model<double>(small);
    dt_max = symplectic_euler_dt_bound(omega_max_squared(*m), 0.0);
    r << " x 2/omega_max";
  } else {
    // a finite-volume model's positivity bound dt s_max (1/dx + 1/dy) <= 1/2
    // (models/shallow_water.hpp), s_max the fastest signal: sqrt(g (d + |eta|))
    // over the initial surface, twice that where a step (a dam break) starts
    // a dry or shallow front, whose speed reaches 2 sqrt(g h_left)
    double dmax = 0, emax = 0;
    for (double d : depth_field(sc)) dmax = std::max(dmax, d);
    bool step = false;
    for (const auto& d : sc.disturbances) {
      emax = std::max(emax, std::abs(d.amplitude));
      step = step || d.kind == DisturbanceKind::step;
    }
    const double s_max = (step ? 2.0 : 1.0) * std::sqrt(sc.water.g * (dmax + emax));
    dt_max = sc.params.h / (4 * s_max);
    r << " x h/(4 s_max), s_max = " << (step ? "2 " : "") << "sqrt(g (d_max + |eta|_max))";
  }
  if (rule) *rule = r.str();
  const double dt = setup.step_fraction * dt_max;
  return t_sample / std::ceil(t_sample / dt - 1e-9);
}

namespace {

// The height of one mode of frequency w after n = t / dt steps of the
// integrator from height c0 and velocity v0 (complex: a Fourier mode's phase).
// Symplectic Euler and velocity Verlet: the heights obey the recurrence
// x_{n+1} = 2 cos(phi) x_n - x_{n-1}, cos(phi) = 1 - (w dt)^2 / 2, so
// x_n = c0 cos(n phi) + (x_1 - c0 cos(phi)) / sin(phi) sin(n phi) with each
// method's own first step (symplectic Euler: x_1 = (1 - (w dt)^2) c0 + dt v0,
// whose O(dt) start-up phase this keeps; Verlet: (1 - (w dt)^2 / 2) c0 + dt v0).
// Explicit Runge-Kutta of order p = stages (rk4, ssp_rk3): the mode's
// amplification per step is the Taylor polynomial R(i w dt). Other methods
// (adaptive, implicit, exact-in-time) are taken as exact in time.
// Returns false when the mode is unstable at this step.
bool discrete_mode(const std::string& integ, double w, double dt, double t, std::complex<double> c0,
                   std::complex<double> v0, std::complex<double>* out) {
  const double th = w * dt;
  const double n = std::round(t / dt);
  const bool se = integ == "symplectic_euler" || integ == "symplectic_euler_fused";
  if (se || integ == "velocity_verlet") {
    if (th >= 2) return false;
    if (w == 0) {
      *out = c0 + n * dt * v0;
      return true;
    }
    const double cphi = 1 - th * th / 2, phi = std::acos(cphi), sphi = std::sin(phi);
    const std::complex<double> x1 = (se ? 1 - th * th : cphi) * c0 + dt * v0;
    *out = c0 * std::cos(n * phi) + (x1 - c0 * cphi) / sphi * std::sin(n * phi);
    return true;
  }
  int order = 0;
  if (integ == "ssp_rk3") order = 3;
  if (integ == "rk4") order = 4;
  if (order == 0 || w == 0) {
    *out = w > 0 ? c0 * std::cos(w * t) + v0 * std::sin(w * t) / w : c0 + v0 * t;
    return true;
  }
  // the mode as a complex amplitude a e^{i w t} + b e^{-i w t}, each branch amplified by R(+-i w dt)
  std::complex<double> zp(0, th), zm(0, -th), tp(1, 0), tm(1, 0), Rp(1, 0), Rm(1, 0);
  for (int q = 1; q <= order; ++q) {
    Rp += (tp *= zp / static_cast<double>(q));
    Rm += (tm *= zm / static_cast<double>(q));
  }
  if (std::abs(Rp) > 1 + 1e-12) return false;
  const std::complex<double> i(0, 1);
  const std::complex<double> a = 0.5 * (c0 + v0 / (i * w)), b = 0.5 * (c0 - v0 / (i * w));
  *out = a * std::pow(Rp, n) + b * std::pow(Rm, n);
  return true;
}

}  // namespace

ErrorPrediction predict_error(const Scene& sc, const WaterSetup& setup, double dt) {
  const double nan = std::nan("");
  const ModelInfo& info = require_model(sc);
  if (!info.omega) return {nan, "the model states no dispersion relation"};
  if (sc.bathymetry.kind != BathymetryKind::flat) return {nan, "non-flat bathymetry: no modal prediction"};
  // an island (clamped or a reflecting wall) and a wave maker are not modes of the tank
  if (const int isl = island_constraint(sc); isl >= 0)
    return {nan, "an island (constraint[" + std::to_string(isl) + "]): no modal prediction"};
  if (!sc.wavemakers.empty()) return {nan, "a wave maker: no modal prediction"};
  for (const auto& d : sc.disturbances)
    if (d.t != 0 || (d.kind != DisturbanceKind::position && d.kind != DisturbanceKind::velocity) ||
        d.direction[0] != 0 || d.direction[1] != 0)
      return {nan, "only vertical position/velocity disturbances at t = 0 are predicted (a step, a force: no)"};
  const auto& p = sc.params;
  // 0 Fourier, 1 cosine about the edge nodes (half_cell walls, DCT-I), 2 sine
  // (fixed), 3 cosine about the cell faces half a cell beyond the edge nodes
  // (vertical walls, DCT-II): the wall positions of the height-field models
  int type[2];
  for (int ax = 0; ax < 2; ++ax) {
    const EdgeKind a = p.edges[2 * ax], b = p.edges[2 * ax + 1];
    if (a == EdgeKind::periodic && b == EdgeKind::periodic) type[ax] = 0;
    else if (a == EdgeKind::half_cell && b == EdgeKind::half_cell) type[ax] = 1;
    else if (a == EdgeKind::fixed && b == EdgeKind::fixed) type[ax] = 2;
    else if (a == EdgeKind::vertical && b == EdgeKind::vertical) type[ax] = 3;
    else return {nan, "edges without a modal basis (absorbing or mixed)"};
  }
  const int n[2] = {p.nx, p.ny};
  const double L[2] = {domain_length(p.nx, p.h, p.edges[0]), domain_length(p.ny, p.h, p.edges[2])};
  // The wavenumbers of one axis, with each mode's share of the l2 norm. A
  // Gaussian far from the walls has the coefficient G(k) e^{-i k x0} / L of
  // a Fourier mode, 2 G(k) cos(k x0) / L of a cosine mode (G(0) / L for the
  // mean and the last DCT-I mode), 2 G(k) sin(k x0) / L of a sine mode, and
  // a mode's squared l2 norm over the nodes is N (Fourier, the two end cosine
  // modes) or N / 2 (the other cosine and sine modes): relative to G(k) and
  // the shape factor below, weights 1 and 2. A DCT-II axis measures x from
  // its mirror plane h/2 before node 0; its mean has weight 1, every other
  // mode 2.
  struct Axis {
    std::vector<double> k, norm;
    std::vector<int> index;
  } axes[2];
  for (int ax = 0; ax < 2; ++ax)
    for (int q = 0; q < n[ax]; ++q) {
      if (type[ax] == 0) {
        const int s = q <= n[ax] / 2 ? q : q - n[ax];
        axes[ax].k.push_back(2 * M_PI * s / L[ax]);
        axes[ax].norm.push_back(1.0);
      } else if (type[ax] == 1) {
        axes[ax].k.push_back(M_PI * q / L[ax]);
        axes[ax].norm.push_back(q == 0 || q == n[ax] - 1 ? 1.0 : 2.0);
      } else if (type[ax] == 3) {
        axes[ax].k.push_back(M_PI * q / L[ax]);
        axes[ax].norm.push_back(q == 0 ? 1.0 : 2.0);
      } else {
        if (q == 0 || q == n[ax] - 1) continue;
        axes[ax].k.push_back(M_PI * q / L[ax]);
        axes[ax].norm.push_back(2.0);
      }
      axes[ax].index.push_back(q);
    }
  const WaterConstants wc = water_constants(sc);
  const double depth = sc.bathymetry.depth;
  auto shape = [&](int ax, double k, double x0) -> std::complex<double> {
    if (type[ax] == 0) return std::exp(std::complex<double>(0, -k * x0));
    if (type[ax] == 3) return std::cos(k * (x0 + 0.5 * p.h));
    return type[ax] == 1 ? std::cos(k * x0) : std::sin(k * x0);
  };
  double num[4] = {0, 0, 0, 0}, den[4] = {0, 0, 0, 0};
  const double t_end = sc.time.t_end;
  bool stable = true;
  for (std::size_t a = 0; a < axes[0].k.size(); ++a)
    for (std::size_t b = 0; b < axes[1].k.size(); ++b) {
      const double kx = axes[0].k[a], ky = axes[1].k[b], k = std::hypot(kx, ky);
      std::complex<double> c0 = 0, v0 = 0;  // the mode's initial height and velocity
      for (const auto& d : sc.disturbances) {
        const double R = d.radius;
        const std::complex<double> c = d.amplitude * d.direction[2] * std::exp(-0.5 * k * k * R * R) *
                                       shape(0, kx, d.center[0]) * shape(1, ky, d.center[1]);
        (d.kind == DisturbanceKind::position ? c0 : v0) += c;
      }
      if (c0 == 0.0 && v0 == 0.0) continue;
      const double w = water_omega(k, depth, wc);
      // NaN: no linear waves (the paper's s = 1 lattice): the mode keeps its start
      const double wm_raw = info.omega(sc, kx, ky), wm = std::isfinite(wm_raw) ? wm_raw : 0.0;
      const double weight = axes[0].norm[a] * axes[1].norm[b];
      for (int q = 0; q < 4; ++q) {
        const double t = t_end * (q + 1) / 4;
        const std::complex<double> exact = w > 0 ? c0 * std::cos(w * t) + v0 * std::sin(w * t) / w : c0 + v0 * t;
        std::complex<double> model;
        stable = discrete_mode(setup.integrator, wm, dt, t, c0, v0, &model) && stable;
        num[q] += weight * std::norm(model - exact);
        den[q] += weight * std::norm(exact);
      }
    }
  if (!stable) return {nan, "unstable at this step (omega dt beyond the integrator's limit)"};
  double e = 0;
  for (int q = 0; q < 4; ++q) {
    const double eq = den[q] > 0 ? std::sqrt(num[q] / den[q]) : 0.0;
    if (!std::isfinite(eq)) return {nan, "the model's omega is not finite on this grid"};
    e = std::max(e, eq);
  }
  const bool fixed = type[0] == 2 || type[1] == 2;
  return {e, "linear modes of the tank, the model's omega through " + setup.integrator + "'s per-mode map" +
                 (fixed ? std::string("; fixed edges are no water wall: compared with linear water held at 0 there")
                        : std::string())};
}

namespace {

// A CSV file as rows of column -> text (small result tables only).
std::vector<std::map<std::string, std::string>> read_table(const std::string& path) {
  std::vector<std::map<std::string, std::string>> rows;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return rows;
  std::vector<std::string> cols;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::string cur;
    bool quoted = false;
    for (char ch : s) {
      if (ch == '"') quoted = !quoted;
      else if (ch == ',' && !quoted) out.push_back(std::move(cur)), cur.clear();
      else cur += ch;
    }
    out.push_back(cur);
    return out;
  };
  cols = split(line);
  while (std::getline(in, line)) {
    const auto f = split(line);
    std::map<std::string, std::string> r;
    for (std::size_t q = 0; q < cols.size() && q < f.size(); ++q) r[cols[q]] = f[q];
    rows.push_back(std::move(r));
  }
  return rows;
}

double number(const std::map<std::string, std::string>& r, const std::string& k) {
  const auto it = r.find(k);
  if (it == r.end() || it->second.empty()) return std::nan("");
  try {
    return std::stod(it->second);
  } catch (...) {
    return std::nan("");
  }
}

}  // namespace

CostMeasurement measured_cost(const std::string& repo, const std::string& model, const std::string& integrator,
                              double nodes) {
  struct Source {
    std::string file, nodes_col;
    std::function<double(const std::map<std::string, std::string>&)> ns;
    std::function<bool(const std::map<std::string, std::string>&)> use;
  };
  const std::vector<Source> sources = {
      {"results/timing/steps.csv", "nodes",
       [](const auto& r) { return number(r, "cpu_s_per_step") / number(r, "nodes") * 1e9; },
       [](const auto& r) { return r.count("precision") && r.at("precision") == "double" && number(r, "threads") == 1; }},
      {"results/models/models.csv", "nodes", [](const auto& r) { return number(r, "ns_per_node_step"); },
       [](const auto& r) { return r.count("status") && r.at("status") == "completed"; }},
  };
  for (const auto& s : sources) {
    double best = INFINITY, ns = std::nan("");
    for (const auto& r : read_table(repo + "/" + s.file)) {
      if (!r.count("model") || !r.count("integrator") || r.at("model") != model || r.at("integrator") != integrator)
        continue;
      if (!s.use(r)) continue;
      const double dist = std::abs(std::log(number(r, s.nodes_col) / nodes));
      if (dist < best && std::isfinite(s.ns(r))) best = dist, ns = s.ns(r);
    }
    if (std::isfinite(ns)) return {ns, s.file + " (" + model + ", " + integrator + ", nearest grid)"};
  }
  return {std::nan(""), "not measured (run ./wavetank report)"};
}

}  // namespace wavetank
