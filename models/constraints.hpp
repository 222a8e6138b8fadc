// Node constraints (paper, "Boundary conditions and constraints"): fixed
// nodes (shore, islands) keep zero displacement; vertical-only nodes (pool
// walls, or all nodes for Fig. 6) keep zero horizontal displacement. Rigid
// objects push the nodes they cover onto their lower surface while in contact.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "models/scene.hpp"

namespace wavetank {

enum class NodeKind : std::uint8_t { free = 0, vertical = 1, fixed = 2 };

class Object {
 public:
  explicit Object(const ObjectSpec& spec);
  std::array<double, 3> position(double t) const;   // centre at time t (held at the ends)
  std::array<double, 3> velocity(double t) const;
  // Lower surface z at horizontal (x, y) and time t; false when (x, y) is
  // outside the footprint. zhi gets the upper surface.
  bool lower_surface(double t, double x, double y, double& zlo, double& zhi) const;
  const ObjectSpec& spec() const { return spec_; }

 private:
  ObjectSpec spec_;
};

class Constraints {
 public:
  Constraints(const ModelParams& p, const Scene& scene);
  NodeKind kind(int k) const { return kind_[k]; }
  const std::vector<int>& fixed_nodes() const { return fixed_; }
  const std::vector<int>& vertical_nodes() const { return vertical_; }
  const std::vector<Object>& objects() const { return objects_; }
  // Nodes of a [[constraint]] kind = "wall" region (held, like fixed nodes;
  // the models that support walls also cut every bond to them). Empty when
  // the scene has no wall.
  bool wall(int k) const { return !wall_.empty() && wall_[static_cast<std::size_t>(k)] != 0; }
  bool has_walls() const { return !wall_.empty(); }
  bool all_in_plane_held() const { return free_count_ == 0; }  // height model allowed
  int free_count() const { return free_count_; }

 private:
  std::vector<NodeKind> kind_;
  std::vector<int> fixed_, vertical_;
  std::vector<std::uint8_t> wall_;
  std::vector<Object> objects_;
  int free_count_ = 0;
};

}  // namespace wavetank
