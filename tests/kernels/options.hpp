// Scene overrides for the kernel and formula tests: every combination of one
// choice from each group (a choice is a list of overrides), and the groups
// the tests share.
#pragma once
#include <initializer_list>
#include <string>
#include <vector>

namespace wavetank::test {

using Options = std::vector<std::string>;
using Group = std::vector<Options>;

// the choices' overrides in the groups' order, first group outermost
inline std::vector<Options> every_combination(const std::vector<Group>& groups) {
  std::vector<Options> out{{}};
  for (const Group& g : groups) {
    std::vector<Options> next;
    for (const Options& o : out)
      for (const Options& c : g) {
        Options e = o;
        e.insert(e.end(), c.begin(), c.end());
        next.push_back(e);
      }
    out = next;
  }
  return out;
}

// every edge kind, and three mixes of them
inline Group edge_kinds() {
  return {{"boundary.kind=\"fixed\""},
          {"boundary.kind=\"vertical\""},
          {"boundary.kind=\"periodic\""},
          {"boundary.kind=\"half_cell\""},
          {"boundary.kind=\"free\""},
          {"boundary.west=\"periodic\"", "boundary.east=\"periodic\"", "boundary.south=\"fixed\"",
           "boundary.north=\"half_cell\""},
          {"boundary.west=\"half_cell\"", "boundary.east=\"vertical\"", "boundary.south=\"periodic\"",
           "boundary.north=\"periodic\""},
          {"boundary.west=\"free\"", "boundary.east=\"fixed\"", "boundary.south=\"free\"",
           "boundary.north=\"vertical\""}};
}

// exact 1/l, and the fast 1/l with each of these Newton step counts
inline Group inv_sqrt_kinds(std::initializer_list<int> newton) {
  Group g{{"model.inv_sqrt=\"exact\""}};
  for (const int k : newton) g.push_back({"model.inv_sqrt=\"fast\"", "model.newton_iterations=" + std::to_string(k)});
  return g;
}

inline Group stretch_forms() { return {{"model.stretch=\"stable\""}, {"model.stretch=\"paper\""}}; }

inline std::string describe(const Options& o) {
  std::string s;
  for (const auto& e : o) s += e + " ";
  return s;
}

}  // namespace wavetank::test
