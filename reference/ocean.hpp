// Open-water spectral synthesis (Tessendorf, "Simulating Ocean Water"): the
// method the paper contrasts itself with. On a periodic nx x ny grid of step
// metres_per_h (metres), wavenumbers k = 2 pi (p/Lx, q/Ly) rad/m:
//   h0(k) = (xi_r + i xi_i)/sqrt(2) sqrt(F(k) dkx dky / 2),  xi ~ N(0, 1) from
//           std::mt19937_64(seed) via Box-Muller (bit-reproducible),
//   hhat(k, t) = h0(k) e^{-i w t} + conj(h0(-k)) e^{+i w t},
//   eta(x, t) = sum_k hhat(k, t) e^{i k.x}       (inverse DFT, FFTW),
// so E|hhat(k)|^2 = (F(k) + F(-k)) dk^2 / 2 and var(eta) = integral F d^2k.
// w(k) is the gravity-capillary dispersion at the given depth (dispersion.hpp).
// F (m^2 per (rad/m)^2), wind direction unit vector w_hat, L = U^2/g:
//   phillips  F = A exp(-1/(k L)^2) / k^4 |k_hat . w_hat|^2,  A = alpha/(2 pi),
//             alpha = 8.1e-3 (omnidirectional E(k) = alpha/2 k^-3 e^{..})
//   jonswap   S(w) = alpha g^2 w^-5 exp(-5/4 (wp/w)^4) gamma^r,
//             r = exp(-(w - wp)^2 / (2 s^2 wp^2)), s = 0.07 (w <= wp) else 0.09,
//             alpha = 0.076 (U^2/(X g))^0.22, wp = 22 (g^2/(U X))^(1/3) (fetch X),
//             E(k) = S(w(k)) dw/dk, F = E(k) D(theta) / k,
//             D = (2/pi) cos^2(theta - theta_w) on the downwind half-plane.
// Heights are returned in scene length units (metres * h / metres_per_h),
// times are scene time units of seconds_per_unit seconds.
#pragma once
#include <complex>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "models/scene.hpp"
#include "reference/dispersion.hpp"

namespace wavetank {

enum class OceanSpectrum { phillips, jonswap };

struct OceanParams {
  OceanSpectrum spectrum = OceanSpectrum::phillips;
  double wind_speed = 5.0;       // m/s (U10)
  double wind_dir_deg = 0.0;     // from +x, counter-clockwise
  double phillips_alpha = 8.1e-3;
  double fetch_m = 10000.0;      // jonswap
  double peak_gamma = 3.3;       // jonswap
  double depth_m = INFINITY;
  std::uint64_t seed = 1;
  double metres_per_h = 0.1;
  double seconds_per_unit = 1.0;
  WaterConstants water;
};

class OceanSurface {
 public:
  // Throws SceneError naming the key for walls, islands, objects.
  OceanSurface(const Scene& scene, const OceanParams& op);
  ~OceanSurface();
  void state_at(double t, double* z, double* vz);
  // Variance density F(kx, ky) in m^2 / (rad/m)^2.
  double spectrum(double kx, double ky) const;
  double dkx() const { return dkx_; }
  double dky() const { return dky_; }
  nlohmann::json describe() const;

 private:
  struct Grid;
  Scene scene_;
  OceanParams op_;
  double dkx_, dky_;
  std::vector<std::complex<double>> h0_;
  std::vector<double> omega_;
  std::unique_ptr<Grid> grid_;
};

}  // namespace wavetank
