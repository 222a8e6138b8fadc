// Simplified diffuse lighting (shading.hpp).
#include "surface/shading.hpp"

#include <algorithm>
#include <cmath>

namespace wavetank {

std::vector<float> diffuse_colours(const double* n, std::size_t nodes, const Lighting& L) {
  const auto& d = L.light_dir;
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double l[3] = {d[0] / len, d[1] / len, d[2] / len};
  std::vector<float> rgb(3 * nodes);
  for (std::size_t k = 0; k < nodes; ++k) {
    const double nl = std::max(0.0, n[3 * k] * l[0] + n[3 * k + 1] * l[1] + n[3 * k + 2] * l[2]);
    const double f = L.ambient + L.diffuse * nl;
    for (int c = 0; c < 3; ++c) rgb[3 * k + c] = static_cast<float>(std::min(1.0, L.base[c] * f));
  }
  return rgb;
}

}  // namespace wavetank
