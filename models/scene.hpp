// A scene: everything a run needs besides the integrator's code. Read from
// TOML (io/scene_io.cpp, keys documented in experiments/scenes/README.md),
// defaults from the paper's Table 1 and its Fig. 4 setting.
#pragma once
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/params.hpp"

namespace wavetank {

enum class ConstraintKind { fixed, vertical };
enum class ShapeKind { disc, rect, all, mask };

// Constraint on a set of nodes (islands when fixed; "all" vertical-only is the
// paper's Fig. 6 setting). Coordinates in length units, node (i,j) at (i h, j h).
struct ConstraintSpec {
  ConstraintKind kind = ConstraintKind::fixed;
  ShapeKind shape = ShapeKind::disc;
  std::array<double, 2> center{0, 0};
  double radius = 0;
  std::array<double, 2> min{0, 0}, max{0, 0};
  std::string mask_file;  // PGM (P2/P5); pixel (i,j) dark (< 128) = constrained
};

enum class ObjectShape { sphere, box };

// A rigid object following a prescribed piecewise-linear path; nodes it
// covers are pushed onto its lower surface while in contact.
struct ObjectSpec {
  ObjectShape shape = ObjectShape::sphere;
  double radius = 1;                      // sphere
  std::array<double, 3> half_size{1, 1, 1};  // box
  std::vector<std::array<double, 4>> path;   // (t, x, y, z) keyframes, t increasing
};

enum class DisturbanceKind { velocity, position, force };

// Additive Gaussian bump g(d) = amplitude * exp(-d^2 / (2 radius^2)), sampled
// once into a table (paper, "Disturbances"), on velocities or positions at time
// t, or an external force applied over [t, t + duration). radius 0 = one node.
struct DisturbanceSpec {
  DisturbanceKind kind = DisturbanceKind::velocity;
  double t = 0;
  std::array<double, 2> center{0, 0};
  double radius = 2;
  double amplitude = 1;
  std::array<double, 3> direction{0, 0, 1};
  double duration = 0;  // force only
  double cutoff = 3;    // table extends to cutoff * radius
};

struct TimeSpec {
  double dt = 0.4;
  double t_end = 40.0;
  std::string integrator = "symplectic_euler";
  double rtol = 1e-6;
  double atol = 1e-9;
  long max_steps = 10'000'000;
  double energy_bound = 0;  // 0 = none; else unstable when E_total > bound
};

struct RecordSpec {
  double series_dt = 0;                  // 0 = every dt
  std::vector<double> snapshots;         // times
  std::vector<std::array<double, 2>> probes;
  bool positions = true;                 // also write full 3-D positions
  bool normals = false;                  // write vertex normals (paper Fig. 7)
};

enum class ModelKind { spring_mass, height };
enum class Precision { float32, float64 };

// A scene that cannot run: names the offending key and what it allows.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string key, const std::string& what)
      : std::runtime_error(key + ": " + what), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

struct Scene {
  std::string name = "scene";
  std::string description;
  std::string source;  // file it was read from
  ModelParams params;
  ModelKind model = ModelKind::spring_mass;
  Precision precision = Precision::float64;
  std::vector<ConstraintSpec> constraints;
  std::vector<ObjectSpec> objects;
  std::vector<DisturbanceSpec> disturbances;
  TimeSpec time;
  RecordSpec record;
};

}  // namespace wavetank
