#include "reference/ocean.hpp"

#include <cmath>
#include <random>

#include "models/constraints.hpp"
#include "reference/fftw_plan.hpp"

namespace wavetank {

struct OceanSurface::Grid {
  SpectralGrid<double> g;
  Grid(int nx, int ny) : g(nx, ny, AxisTransform::dft, AxisTransform::dft) {}
};

namespace {
// signed wavenumber index of DFT bin p
int signed_index(int p, int n) { return p <= n / 2 ? p : p - n; }
}  // namespace

OceanSurface::OceanSurface(const Scene& sc, const OceanParams& op) : scene_(sc), op_(op) {
  const auto& p = sc.params;
  if (!p.periodic_x() || !p.periodic_y())
    throw SceneError(p.periodic_x() ? "boundary.south" : "boundary.west",
                     "ocean synthesis is for open water: the scene must be periodic on both axes (no walls)");
  if (!sc.objects.empty()) throw SceneError("object[0]", "ocean synthesis has no objects");
  for (std::size_t c = 0; c < sc.constraints.size(); ++c)
    if (sc.constraints[c].kind != ConstraintKind::vertical)
      throw SceneError("constraint[" + std::to_string(c) + "]", "ocean synthesis has no islands");
  if (!(op.wind_speed > 0)) throw SceneError("wind_speed", "must be > 0 m/s");
  if (!(op.metres_per_h > 0)) throw SceneError("metres_per_h", "must be > 0");
  if (!(op.seconds_per_unit > 0)) throw SceneError("seconds_per_unit", "must be > 0");
  const int nx = p.nx, ny = p.ny;
  dkx_ = 2 * M_PI / (nx * op.metres_per_h);
  dky_ = 2 * M_PI / (ny * op.metres_per_h);
  grid_ = std::make_unique<Grid>(nx, ny);
  h0_.assign(static_cast<std::size_t>(nx) * ny, 0.0);
  omega_.assign(h0_.size(), 0.0);
  // Box-Muller on raw 53-bit uniforms: the same bits on every platform
  std::mt19937_64 rng(op.seed);
  auto uniform = [&]() { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; };
  for (int q = 0; q < ny; ++q)
    for (int pp = 0; pp < nx; ++pp) {
      const double kx = signed_index(pp, nx) * dkx_, ky = signed_index(q, ny) * dky_;
      const double u1 = uniform(), u2 = uniform();
      const double rad = std::sqrt(-2 * std::log(u1));
      const std::complex<double> xi(rad * std::cos(2 * M_PI * u2), rad * std::sin(2 * M_PI * u2));
      const std::size_t m = static_cast<std::size_t>(q) * nx + pp;
      const double k = std::hypot(kx, ky);
      h0_[m] = k > 0 ? xi * std::sqrt(spectrum(kx, ky) * dkx_ * dky_ / 4) : 0.0;  // E|xi|^2 = 2
      omega_[m] = k > 0 ? water_omega(k, op.depth_m, op.water) : 0.0;
    }
}

OceanSurface::~OceanSurface() = default;

double OceanSurface::spectrum(double kx, double ky) const {
  const double k = std::hypot(kx, ky);
  if (k == 0) return 0;
  const double th = op_.wind_dir_deg * M_PI / 180;
  const double cosd = (kx * std::cos(th) + ky * std::sin(th)) / k;
  const double g = op_.water.g, U = op_.wind_speed;
  if (op_.spectrum == OceanSpectrum::phillips) {
    const double L = U * U / g;
    const double A = op_.phillips_alpha / (2 * M_PI);
    return A * std::exp(-1 / (k * L * k * L)) / (k * k * k * k) * cosd * cosd;
  }
  if (cosd <= 0) return 0;  // cos^2 spreading on the downwind half-plane
  const double X = op_.fetch_m;
  const double alpha = 0.076 * std::pow(U * U / (X * g), 0.22);
  const double wp = 22 * std::cbrt(g * g / (U * X));
  const double w = water_omega(k, op_.depth_m, op_.water);
  const double s = w <= wp ? 0.07 : 0.09;
  const double r = std::exp(-(w - wp) * (w - wp) / (2 * s * s * wp * wp));
  const double S = alpha * g * g / std::pow(w, 5) * std::exp(-1.25 * std::pow(wp / w, 4)) * std::pow(op_.peak_gamma, r);
  const double E = S * water_group_speed(k, op_.depth_m, op_.water);
  return E * (2 / M_PI) * cosd * cosd / k;
}

void OceanSurface::state_at(double t, double* z, double* vz) {
  const int nx = scene_.params.nx, ny = scene_.params.ny;
  const double ts = t * op_.seconds_per_unit;
  const double to_len = scene_.params.h / op_.metres_per_h;  // metres -> scene length units
  auto* b = grid_->g.data();
  for (int pass = 0; pass < 2; ++pass) {
    for (int q = 0; q < ny; ++q)
      for (int pp = 0; pp < nx; ++pp) {
        const std::size_t m = static_cast<std::size_t>(q) * nx + pp;
        const std::size_t mn = static_cast<std::size_t>((ny - q) % ny) * nx + (nx - pp) % nx;  // -k
        const std::complex<double> e(std::cos(omega_[m] * ts), -std::sin(omega_[m] * ts));
        const std::complex<double> a = h0_[m] * e, c = std::conj(h0_[mn]) * std::conj(e);
        // d/dt (scene units): -i w a + i w c, times seconds_per_unit
        b[m] = pass == 0 ? a + c : std::complex<double>(0, omega_[m] * op_.seconds_per_unit) * (c - a);
      }
    grid_->g.backward();
    double* out = pass == 0 ? z : vz;
    for (std::size_t m = 0; m < grid_->g.size(); ++m) out[m] = b[m].real() * to_len;
  }
}

nlohmann::json OceanSurface::describe() const {
  return {{"reference", "ocean"},
          {"route", "fftw dft (x) x dft (y), Tessendorf synthesis"},
          {"spectrum", op_.spectrum == OceanSpectrum::phillips ? "phillips" : "jonswap"},
          {"wind_speed_m_s", op_.wind_speed},
          {"wind_dir_deg", op_.wind_dir_deg},
          {"phillips_alpha", op_.phillips_alpha},
          {"fetch_m", op_.fetch_m},
          {"peak_gamma", op_.peak_gamma},
          {"depth_m", std::isinf(op_.depth_m) ? -1.0 : op_.depth_m},
          {"seed", op_.seed},
          {"rng", "std::mt19937_64, Box-Muller on 53-bit uniforms"},
          {"metres_per_h", op_.metres_per_h},
          {"seconds_per_unit", op_.seconds_per_unit},
          {"heights", "scene length units (metres * h / metres_per_h)"},
          {"transform_precision", "double"}};
}

}  // namespace wavetank
