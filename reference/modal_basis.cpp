#include "reference/modal_basis.hpp"

#include <cmath>

#include "models/constraints.hpp"
#include "models/grid.hpp"
#include "reference/dispersion.hpp"

namespace wavetank {

namespace {

// Lattice angle kx h of axis mode p, and the continuum k h of the same
// eigenfunction (signed frequency folded to the nearest alias for the DFT).
void axis_angles(AxisTransform t, int n, std::vector<double>& lat, std::vector<double>& cont) {
  lat.resize(n);
  cont.resize(n);
  for (int p = 0; p < n; ++p) {
    switch (t) {
      case AxisTransform::dft: {
        lat[p] = 2 * M_PI * p / n;
        const int ps = p <= n / 2 ? p : p - n;
        cont[p] = 2 * M_PI * ps / n;
        break;
      }
      case AxisTransform::dst1: lat[p] = cont[p] = M_PI * (p + 1) / (n + 1); break;
      case AxisTransform::dct1: lat[p] = cont[p] = M_PI * p / (n - 1); break;
      case AxisTransform::dct2: lat[p] = cont[p] = M_PI * p / n; break;
    }
  }
}

bool edge_fixed(const ModelParams& p, int i, int j) {
  return (i == 0 && p.edge(Side::west) == EdgeKind::fixed) || (i == p.nx - 1 && p.edge(Side::east) == EdgeKind::fixed) ||
         (j == 0 && p.edge(Side::south) == EdgeKind::fixed) || (j == p.ny - 1 && p.edge(Side::north) == EdgeKind::fixed);
}

}  // namespace

bool axis_transform(EdgeKind a, EdgeKind b, bool reflecting_walls, AxisTransform& t) {
  if (a == EdgeKind::periodic && b == EdgeKind::periodic) { t = AxisTransform::dft; return true; }
  if (a == EdgeKind::fixed && b == EdgeKind::fixed) { t = AxisTransform::dst1; return true; }
  if (a == EdgeKind::half_cell && b == EdgeKind::half_cell) { t = AxisTransform::dct1; return true; }
  // Continuum references (membrane, water) see a vertical edge as a wall
  // half a cell beyond the edge nodes, where the height-field models put it
  // (one bond inward from a full edge node: an even extension about the
  // cell face, the DCT-II). The lattice's own vertical edge with diagonals is
  // neither mirror (docs/theory.md s.3) and stays with the eigen route.
  if (reflecting_walls && a == EdgeKind::vertical && b == EdgeKind::vertical) { t = AxisTransform::dct2; return true; }
  return false;
}

int island_constraint(const Scene& sc) {
  const auto& p = sc.params;
  for (std::size_t c = 0; c < sc.constraints.size(); ++c) {
    if (sc.constraints[c].kind == ConstraintKind::vertical) continue;  // fixed and wall regions are islands
    Scene one = sc;
    one.constraints = {sc.constraints[c]};
    const Constraints cons(p, one);
    for (int k : cons.fixed_nodes())
      if (!edge_fixed(p, k % p.nx, k / p.nx)) return static_cast<int>(c);
  }
  return -1;
}

bool has_island(const ModelParams& p, const std::vector<int>& fixed_nodes) {
  for (int k : fixed_nodes)
    if (!edge_fixed(p, k % p.nx, k / p.nx)) return true;
  return false;
}

bool transform_layout(const Scene& sc, bool reflecting_walls, TransformLayout& lay) {
  return transform_layout(sc.params, island_constraint(sc) >= 0, reflecting_walls, lay);
}

bool transform_layout(const ModelParams& p, bool island, bool reflecting_walls, TransformLayout& lay) {
  if (island) return false;
  AxisTransform t[2];
  for (int axis = 0; axis < 2; ++axis)
    if (!axis_transform(p.edges[2 * axis], p.edges[2 * axis + 1], reflecting_walls, t[axis])) return false;
  lay.tx = t[0];
  lay.ty = t[1];
  lay.ox = lay.tx == AxisTransform::dst1 ? 1 : 0;
  lay.oy = lay.ty == AxisTransform::dst1 ? 1 : 0;
  lay.nxa = p.nx - 2 * lay.ox;
  lay.nya = p.ny - 2 * lay.oy;
  return true;
}

template <class T>
TransformBasis<T>::TransformBasis(const ModelParams& p, const TransformLayout& lay)
    : p_(p), lay_(lay), grid_(lay.nxa, lay.nya, lay.tx, lay.ty) {
  std::vector<double> lx, cx, ly, cy;
  axis_angles(lay.tx, lay.nxa, lx, cx);
  axis_angles(lay.ty, lay.nya, ly, cy);
  lambda_.resize(grid_.size());
  k_.resize(grid_.size());
  for (int q = 0; q < lay.nya; ++q)
    for (int pp = 0; pp < lay.nxa; ++pp) {
      const std::size_t m = static_cast<std::size_t>(q) * lay.nxa + pp;
      lambda_[m] = lattice_omega2(p, lx[pp], ly[q]);
      k_[m] = std::hypot(cx[pp], cy[q]) / p.h;
    }
}

template <class T>
void TransformBasis<T>::to_modes(const double* field, std::complex<double>* c) {
  auto* b = grid_.data();
  for (int q = 0; q < lay_.nya; ++q)
    for (int pp = 0; pp < lay_.nxa; ++pp)
      b[static_cast<std::size_t>(q) * lay_.nxa + pp] =
          static_cast<T>(field[static_cast<std::size_t>(lay_.oy + q) * p_.nx + lay_.ox + pp]);
  grid_.forward();
  const double s = 1.0 / grid_.norm();
  for (std::size_t m = 0; m < grid_.size(); ++m)
    c[m] = std::complex<double>(static_cast<double>(b[m].real()), static_cast<double>(b[m].imag())) * s;
}

template <class T>
void TransformBasis<T>::from_modes(const std::complex<double>* c, double* field) {
  auto* b = grid_.data();
  for (std::size_t m = 0; m < grid_.size(); ++m)
    b[m] = std::complex<T>(static_cast<T>(c[m].real()), static_cast<T>(c[m].imag()));
  grid_.backward();
  for (int k = 0; k < p_.nodes(); ++k) field[k] = 0;
  for (int q = 0; q < lay_.nya; ++q)
    for (int pp = 0; pp < lay_.nxa; ++pp)
      field[static_cast<std::size_t>(lay_.oy + q) * p_.nx + lay_.ox + pp] =
          static_cast<double>(b[static_cast<std::size_t>(q) * lay_.nxa + pp].real());
}

template <class T>
std::string TransformBasis<T>::route() const {
  return std::string("fftw ") + to_string(lay_.tx) + " (x) x " + to_string(lay_.ty) + " (y)";
}

template class TransformBasis<float>;
template class TransformBasis<double>;

}  // namespace wavetank
