// Helpers shared by the tests: scenes from TOML snippets, random states.
#pragma once
#include <random>
#include <string>
#include <vector>

#include "models/aligned.hpp"
#include "io/scene_io.hpp"

namespace wavetank::test {

inline Scene scene_from(const std::string& toml, const std::vector<std::string>& ov = {}) {
  return parse_scene(toml, "test.toml", ov);
}

template <class T>
AlignedVector<T> random_vector(std::size_t n, double scale, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  AlignedVector<T> v(n);
  for (auto& e : v) e = static_cast<T>(u(rng));
  return v;
}

}  // namespace wavetank::test
