// iWave's vertical-derivative kernel (models/iwave_operator.hpp).
#include "models/iwave_operator.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <tuple>

namespace wavetank {

double iwave_symbol(const IwaveOperatorSpec& s, double k) {
  switch (s.dispersion) {
    case IwaveDispersion::deep: return k;
    case IwaveDispersion::finite_depth: return k * std::tanh(k * s.depth);
    case IwaveDispersion::capillary: return (k + s.sigma_over_rho * k * k * k / s.g) * std::tanh(k * s.depth);
  }
  return k;
}

namespace {

// (1/2 pi) int_0^Q S(q / h) exp(-sigma q^2) J0(q rho) q dq by Simpson's rule
double hankel(const IwaveOperatorSpec& s, double rho) {
  constexpr int N = 4000;
  const double Q = std::sqrt(36.0 / s.kernel_sigma), dq = Q / N;
  double sum = 0;
  for (int n = 0; n <= N; ++n) {
    const double q = n * dq;
    const double f = iwave_symbol(s, q / s.h) * std::exp(-s.kernel_sigma * q * q) * std::cyl_bessel_j(0.0, q * rho) * q;
    sum += f * (n == 0 || n == N ? 1.0 : n % 2 ? 4.0 : 2.0);
  }
  return sum * dq / 3 / (2 * std::numbers::pi);
}

IwaveKernel compute(const IwaveOperatorSpec& s) {
  IwaveKernel K;
  K.P = s.P;
  const int P = s.P, w = 2 * P + 1;
  K.G.assign(static_cast<std::size_t>(w * w), 0.0);
  // G depends on a^2 + b^2 only: one integral per distinct (|a|, |b|), a >= b
  std::vector<double> byab(static_cast<std::size_t>((P + 1) * (P + 1)), 0.0);
  for (int a = 0; a <= P; ++a)
    for (int b = 0; b <= a; ++b)
      byab[static_cast<std::size_t>(a * (P + 1) + b)] = byab[static_cast<std::size_t>(b * (P + 1) + a)] =
          hankel(s, std::hypot(a, b));
  K.scale = byab[0];
  for (int b = -P; b <= P; ++b)
    for (int a = -P; a <= P; ++a)
      K.G[static_cast<std::size_t>((b + P) * w + a + P)] =
          byab[static_cast<std::size_t>(std::abs(a) * (P + 1) + std::abs(b))] / K.scale;
  return K;
}

}  // namespace

const IwaveKernel& iwave_kernel(const IwaveOperatorSpec& s) {
  using Tag = std::tuple<int, double, double, double, double, double, int>;
  static std::mutex mu;
  static std::map<Tag, IwaveKernel> cache;  // node-based: references stay valid
  const Tag tag{static_cast<int>(s.dispersion), s.g, s.depth, s.sigma_over_rho, s.h, s.kernel_sigma, s.P};
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(tag);
  if (it == cache.end()) it = cache.emplace(tag, compute(s)).first;
  return it->second;
}

double kernel_symbol(const IwaveKernel& K, double h, double kx, double ky) {
  double sum = 0;
  for (int b = -K.P; b <= K.P; ++b)
    for (int a = -K.P; a <= K.P; ++a) sum += K.at(a, b) * std::cos(kx * a * h + ky * b * h);
  return K.scale * sum;
}

}  // namespace wavetank
