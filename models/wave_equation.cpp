// The linear wave equation height field (models/wave_equation.hpp): the
// clear bond-by-bond forces, the fast pass (interior rows as vector loops,
// the edge ring node by node with the edges' wrap), energy, Jacobian, and
// the registry row with its [model] keys.
#include "models/wave_equation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "models/grid.hpp"

namespace wavetank {

namespace {

// The Laplacian's weight of a side and of a diagonal bond (times 1/h^2).
double side_weight(Laplacian L) { return L == Laplacian::nine_point ? 2.0 / 3.0 : 1.0; }
double diag_weight(Laplacian L) { return L == Laplacian::nine_point ? 1.0 / 6.0 : 0.0; }

Laplacian laplacian_of(const Scene& sc) {
  return model_text(sc, "laplacian") == "nine_point" ? Laplacian::nine_point : Laplacian::five_point;
}
bool speed_given(const Scene& sc) { return model_text(sc, "speed") == "given"; }

// c^2 for the dispersion relation: the given speed, or g times the
// bathymetry's (deep-side) depth.
double c2_of(const Scene& sc) {
  return speed_given(sc) ? std::pow(model_number(sc, "c"), 2) : sc.water.g * sc.bathymetry.depth;
}

}  // namespace

template <class T>
WaveEquationModel<T>::WaveEquationModel(const Scene& scene)
    : SecondOrderModel<T>(height_field_scene(scene, model_number(scene, "gamma"),
                                             laplacian_of(scene) == Laplacian::nine_point)) {
  const ModelParams& p = this->params_;
  const Laplacian L = laplacian_of(scene);
  const std::size_t n = this->nodes();
  const bool given = speed_given(scene);
  const double c2_given = given ? std::pow(model_number(scene, "c"), 2) : 0.0;
  const std::vector<double> d = given ? std::vector<double>{} : depth_field(scene);
  const double g = scene.water.g, inv_h2 = 1.0 / (p.h * p.h);
  we_.assign(n, T(0));
  wn_.assign(n, T(0));
  wne_.assign(n, T(0));
  wnw_.assign(n, T(0));
  // A vertical edge is a mirror half a cell beyond the edge nodes: a missing
  // neighbour across it is the edge node itself (a side bond to it adds
  // nothing) and a missing diagonal neighbour is the edge node's neighbour
  // along the edge, so with the 9-point stencil each bond along a vertical
  // edge also carries the diagonal weight of the folded image. Then the
  // operator is exactly diagonal in the DCT-II of that axis, as the 5-point
  // one is (the walls advise and the continuum references place there).
  auto along_vertical_edge = [&](const Spring& sp) {
    const int i = sp.a % p.nx, j = sp.a / p.nx;
    if (sp.dy == 0 && sp.dx != 0)
      return (j == 0 && p.edge(Side::south) == EdgeKind::vertical) ||
             (j == p.ny - 1 && p.edge(Side::north) == EdgeKind::vertical);
    if (sp.dx == 0 && sp.dy != 0)
      return (i == 0 && p.edge(Side::west) == EdgeKind::vertical) ||
             (i == p.nx - 1 && p.edge(Side::east) == EdgeKind::vertical);
    return false;
  };
  // A wall region (docs/theory.md s.16): a neighbour inside it is replaced by
  // its mirror image across the wall, the node itself, so the bond adds
  // nothing and is left out; the operator stays symmetric (a graph Laplacian
  // of the fluid nodes) and the energy below is conserved. The wall's own
  // nodes are held and carry no bonds.
  const Constraints& cons = this->constraints_;
  for_each_spring(p, [&](const Spring& sp) {
    if (cons.wall(sp.a) || cons.wall(sp.b)) return;
    const bool diag = sp.dx != 0 && sp.dy != 0;
    const double c2 = given ? c2_given : g * std::max(0.0, 0.5 * (d[sp.a] + d[sp.b]));
    const double folded = !diag && along_vertical_edge(sp) ? diag_weight(L) : 0.0;
    const double w = sp.factor * ((diag ? diag_weight(L) : side_weight(L)) + folded) * c2 * inv_h2;
    bonds_.push_back({sp.a, sp.b, w});
    auto& arr = sp.dy == 0 ? we_ : sp.dx == 0 ? wn_ : sp.dx > 0 ? wne_ : wnw_;
    arr[sp.a] = static_cast<T>(w);
  });
  // uniform interior: every bond touching a node off the edge ring has one
  // side and one diagonal weight (flat depth or a given speed)
  const int nx = p.nx, ny = p.ny;
  side_ = we_[nx + 1];
  diag_ = wne_[nx + 1];
  uniform_ = true;
  for (int j = 1; j < ny - 1 && uniform_; ++j)
    for (int i = 1; i < nx - 1; ++i) {
      const int k = j * nx + i;
      if (we_[k] != side_ || we_[k - 1] != side_ || wn_[k] != side_ || wn_[k - nx] != side_ || wne_[k] != diag_ ||
          wne_[k - nx - 1] != diag_ || wnw_[k] != diag_ || wnw_[k - nx + 1] != diag_) {
        uniform_ = false;
        break;
      }
    }
  build_ring();
  set_threads(0);
}

template <class T>
void WaveEquationModel<T>::set_threads(int threads) {
  threads_ = threads > 0 ? threads : (this->nodes() >= kThreadedNodes ? omp_get_max_threads() : 1);
}

template <class T>
void WaveEquationModel<T>::spring_forces(const T* x, T* f) const {
  if (fast_) fast_spring_forces(x, f);
  else reference_spring_forces(x, f);
}

template <class T>
void WaveEquationModel<T>::reference_spring_forces(const T* x, T* f) const {
  for (std::size_t k = 0; k < this->nodes(); ++k) f[k] = T(0);
  for (const Bond& b : bonds_) {
    const T gz = static_cast<T>(b.w) * (x[b.b] - x[b.a]);
    f[b.a] += gz;
    f[b.b] -= gz;
  }
}

// The edge ring's nodes: the eight bond directions, each neighbour wrapped
// on a periodic axis and absent past any other edge.
template <class T>
void WaveEquationModel<T>::build_ring() {
  const ModelParams& p = this->params_;
  const int nx = p.nx, ny = p.ny;
  const bool px = p.periodic_x(), py = p.periodic_y();
  // (di, dj, weight array, whether the bond starts at k (else at the neighbour))
  const struct {
    int di, dj;
    const AlignedVector<T>* w;
    bool own;
  } dirs[8] = {{1, 0, &we_, true},  {-1, 0, &we_, false}, {0, 1, &wn_, true},   {0, -1, &wn_, false},
               {1, 1, &wne_, true}, {-1, -1, &wne_, false}, {-1, 1, &wnw_, true}, {1, -1, &wnw_, false}};
  auto add = [&](int i, int j) {
    RingNode r{j * nx + i, {}, {}};
    for (int q = 0; q < 8; ++q) {
      int a = i + dirs[q].di, b = j + dirs[q].dj;
      const bool in_x = (a >= 0 && a < nx) || px, in_y = (b >= 0 && b < ny) || py;
      a = (a + nx) % nx;
      b = (b + ny) % ny;
      const int nb = b * nx + a;
      r.nb[q] = in_x && in_y ? nb : r.k;
      r.w[q] = in_x && in_y ? (*dirs[q].w)[static_cast<std::size_t>(dirs[q].own ? r.k : nb)] : T(0);
    }
    ring_.push_back(r);
  };
  for (int i = 0; i < nx; ++i) {
    add(i, 0);
    add(i, ny - 1);
  }
  for (int j = 1; j < ny - 1; ++j) {
    add(0, j);
    add(nx - 1, j);
  }
}

template <class T>
void WaveEquationModel<T>::fast_spring_forces(const T* x, T* f) const {
  const int nx = this->params_.nx, ny = this->params_.ny;
  const T s = side_, dg = diag_;
  const bool uniform = uniform_, diagonals = this->params_.diagonals;
  auto row = [&](int j) {
    const T* z = x + static_cast<std::size_t>(j) * nx;
    const T *zs = z - nx, *zn = z + nx;
    T* fr = f + static_cast<std::size_t>(j) * nx;
    if (uniform && !diagonals) {
#pragma omp simd
      for (int i = 1; i < nx - 1; ++i) fr[i] = s * ((z[i - 1] + z[i + 1]) + (zs[i] + zn[i]) - T(4) * z[i]);
    } else if (uniform) {
#pragma omp simd
      for (int i = 1; i < nx - 1; ++i)
        fr[i] = s * ((z[i - 1] + z[i + 1]) + (zs[i] + zn[i]) - T(4) * z[i]) +
                dg * ((zs[i - 1] + zs[i + 1]) + (zn[i - 1] + zn[i + 1]) - T(4) * z[i]);
    } else {
      const std::size_t r = static_cast<std::size_t>(j) * nx;
      const T *we = we_.data() + r, *wn = wn_.data() + r, *wns = wn - nx;
      const T *wne = wne_.data() + r, *wnes = wne - nx, *wnw = wnw_.data() + r, *wnws = wnw - nx;
#pragma omp simd
      for (int i = 1; i < nx - 1; ++i) {
        const T zi = z[i];
        fr[i] = we[i] * (z[i + 1] - zi) + we[i - 1] * (z[i - 1] - zi) + wn[i] * (zn[i] - zi) + wns[i] * (zs[i] - zi) +
                wne[i] * (zn[i + 1] - zi) + wnes[i - 1] * (zs[i - 1] - zi) + wnw[i] * (zn[i - 1] - zi) +
                wnws[i + 1] * (zs[i + 1] - zi);
      }
    }
  };
  if (threads_ > 1) {  // (one thread: no parallel region at all, it costs at small grids)
#pragma omp parallel for num_threads(threads_) schedule(static)
    for (int j = 1; j < ny - 1; ++j) row(j);
  } else {
    for (int j = 1; j < ny - 1; ++j) row(j);
  }
  for (const RingNode& r : ring_) {
    const T zk = x[r.k];
    T acc = T(0);
    for (int q = 0; q < 8; ++q) acc += r.w[q] * (x[r.nb[q]] - zk);
    f[r.k] = acc;
  }
}

template <class T>
void WaveEquationModel<T>::spring_jac_vec(const T*, const T* w, T* out) const {
  spring_forces(w, out);  // linear: the derivative is the operator itself
}

template <class T>
void WaveEquationModel<T>::spring_jacobian(const T*, std::vector<Eigen::Triplet<double>>& trip) const {
  for (const Bond& b : bonds_) {
    trip.emplace_back(b.a, b.b, b.w);
    trip.emplace_back(b.a, b.a, -b.w);
    trip.emplace_back(b.b, b.a, b.w);
    trip.emplace_back(b.b, b.b, -b.w);
  }
}

template <class T>
double WaveEquationModel<T>::potential_energy(const T* x) const {
  double e = 0;
  for (const Bond& b : bonds_) {
    const double dz = static_cast<double>(x[b.b]) - static_cast<double>(x[b.a]);
    e += 0.5 * b.w * dz * dz;
  }
  return e;
}

template class WaveEquationModel<float>;
template class WaveEquationModel<double>;

// ------------------------------------------------------------ registry row
namespace {

double wave_equation_omega(const Scene& sc, double kx, double ky) {
  const Laplacian L = laplacian_of(sc);
  const double h = sc.params.h, c2 = c2_of(sc);
  auto s2 = [h](double k) { return 4 * std::pow(std::sin(0.5 * k * h), 2); };
  const double lam = side_weight(L) * (s2(kx) + s2(ky)) + diag_weight(L) * (s2(kx + ky) + s2(kx - ky));
  return std::sqrt(c2 * lam) / h;
}

}  // namespace

ModelInfo wave_equation_model_info() {
  ModelInfo m = model_row<WaveEquationModel>(
      "wave_equation",
      "linear wave equation height field z_tt = div(c^2 grad z) - gamma z_t, c^2 = g d or given; "
      "5- or 9-point Laplacian");
  m.features = height_field_features();
  m.features.wall_constraints = true;  // bonds into a wall region are cut (the mirror condition)
  m.keys = {
      model_key("laplacian", KeyType::choice, std::string("five_point"), {},
                "five_point (cell sides) or nine_point (sides 2/3, diagonals 1/6: isotropic to O(h^2))",
                {"five_point", "nine_point"}),
      model_key("speed", KeyType::choice, std::string("depth"), {},
                "wave speed c: depth (c^2 = water.g x the [bathymetry] depth at each bond) or given (model.c)",
                {"depth", "given"}),
      model_key("c", KeyType::number, 1.0, positive(), "the wave speed when speed = \"given\" (length / time)"),
      model_key("gamma", KeyType::number, 0.0, non_negative(), "damping rate gamma of z_t (per time unit)"),
  };
  m.check = [](const Scene& s) {
    if (speed_given(s) && s.bathymetry.kind != BathymetryKind::flat)
      throw SceneError("bathymetry.kind", "model 'wave_equation' with model.speed = \"given\" has one wave speed; a "
                                          "non-flat bathymetry needs model.speed = \"depth\"");
  };
  m.omega = wave_equation_omega;
  m.damping = [](const Scene& s) { return model_number(s, "gamma"); };  // z_tt + gamma z_t
  m.damping_key = "model.gamma";
  return m;
}

}  // namespace wavetank
