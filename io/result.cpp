#include "io/result.hpp"

#include <algorithm>
#include <cmath>

#include "models/grid.hpp"

namespace wavetank {

std::vector<int> probe_nodes(const ModelParams& p, const std::vector<std::array<double, 2>>& probes) {
  std::vector<int> out;
  for (const auto& q : probes) {
    const int i = std::clamp(static_cast<int>(std::lround(q[0] / p.h)), 0, p.nx - 1);
    const int j = std::clamp(static_cast<int>(std::lround(q[1] / p.h)), 0, p.ny - 1);
    out.push_back(node_index(p, i, j));
  }
  return out;
}

}  // namespace wavetank
