// A scene: everything a run needs besides the integrator's code. Read from
// TOML by io/scene_io.cpp. Every key's default, range and doc is declared
// once, in the key table (io/scene_keys.cpp, and each model's registry row);
// the members here are value-initialised to neutral zeros only, so a Scene
// meant to run comes from load_scene / parse_scene / default_scene.
#pragma once
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/keys.hpp"
#include "models/params.hpp"

namespace wavetank {

enum class ConstraintKind { fixed, vertical, wall };
enum class ShapeKind { disc, rect, all, mask };

// Constraint on a set of nodes (islands when fixed; "all" vertical-only is the
// paper's Fig. 6 setting; a wall region is outside the fluid, bounded by a
// reflecting no-flux wall: its nodes are held and carry no bond to the fluid,
// docs/theory.md s.16). Coordinates in length units, node (i,j) at (i h, j h).
struct ConstraintSpec {
  ConstraintKind kind = ConstraintKind::fixed;
  ShapeKind shape = ShapeKind::disc;
  std::array<double, 2> center{0, 0};
  double radius = 0;
  std::array<double, 2> min{0, 0}, max{0, 0};
  std::string mask_file;  // PGM (P2/P5); a dark pixel (< half of maxval) is constrained
  // The mask as read by the scene reader (io/pgm): ny x nx, row j = 0 the
  // south edge, 1 = constrained. The model never reads files.
  std::vector<std::uint8_t> mask;
};

enum class ObjectShape { sphere, box };

// A rigid object following a prescribed piecewise-linear path; nodes it
// covers are pushed onto its lower surface while in contact.
struct ObjectSpec {
  ObjectShape shape = ObjectShape::sphere;
  double radius = 0;                         // sphere
  std::array<double, 3> half_size{0, 0, 0};  // box
  std::vector<std::array<double, 4>> path;   // (t, x, y, z) keyframes, t increasing
};

enum class DisturbanceKind { velocity, position, force, step, noise };

// Additive Gaussian bump g(d) = amplitude * exp(-d^2 / (2 radius^2)), sampled
// once into a table (paper, "Disturbances"), on velocities or positions at time
// t, or an external force applied over [t, t + duration). radius 0 = one node.
// A step raises the surface by amplitude on x >= center x (a dam break's
// initial state), sharp at radius 0, else smoothed as the Gaussian's
// integral across x = center x (models that move a surface: shallow water).
// Noise adds to every velocity component of the nodes in reach (all nodes at
// radius 0) an independent uniform value in [-amplitude, amplitude] times
// direction, from a generator seeded by `seed`: the same scene gives the same
// kick, and it seeds every mode of the lattice (stability scans).
struct DisturbanceSpec {
  DisturbanceKind kind = DisturbanceKind::velocity;
  double t = 0;
  std::array<double, 2> center{0, 0};
  double radius = 0;
  double amplitude = 0;
  std::array<double, 3> direction{0, 0, 0};
  double duration = 0;  // force only
  double cutoff = 0;    // table extends to cutoff * radius
  long seed = 0;        // noise only
};

struct TimeSpec {
  double dt = 0;
  double t_end = 0;
  std::string integrator;
  double rtol = 0;
  double atol = 0;
  long max_steps = 0;
  double energy_bound = 0;   // 0 = none; else unstable when E_total > bound
  double constraint_dt = 0;  // moving constraints (objects) are imposed every constraint_dt
};

struct RecordSpec {
  double series_dt = 0;                  // 0 = every dt
  std::vector<double> snapshots;         // times
  std::vector<std::array<double, 2>> probes;
  bool positions = false;                // also write full 3-D positions
  bool normals = false;                  // write vertex normals (paper Fig. 7)
  bool velocity = false;                 // write node velocities (d positions / dt)
};

enum class Precision { float32, float64 };

// Physical constants of water for the water models and references, in the
// scene's units (SI for a scene in metres and seconds).
struct WaterSpec {
  double g = 0;               // gravity
  double sigma_over_rho = 0;  // surface tension / density (0: gravity waves only)
};

// The still-water depth below each node (models/water.hpp depth_field):
// flat: depth everywhere; slope: depth for x <= x_start, linear to shallow at
// x >= x_end (shallow < 0 is dry land above the still water); bar: depth with
// a bar of crest depth shallow, a raised cosine of half-width width centred at
// x = center; map: a PGM, black = depth, white = shallow (read with the scene
// into `map`, ny x nx, row j = 0 south, values 0..1).
enum class BathymetryKind { flat, slope, bar, map };
struct BathymetrySpec {
  BathymetryKind kind = BathymetryKind::flat;
  double depth = 0;
  double shallow = 0;
  double x_start = 0, x_end = 0;
  double center = 0, width = 0;
  std::string file;
  std::vector<double> map;
};

// Absorbing edges: a sponge layer of `width` (length units) along every
// absorbing edge, in which an extra damping rate rises smoothly from 0 to
// `rate` (per time unit) at the wall (models/water.hpp sponge_rate_field).
struct SpongeSpec {
  double width = 0;
  double rate = 0;
};

// A wave maker: a plane incident wave train entering from one edge, the
// edge's surface elevation prescribed as
//   eta(s, t) = amplitude r(t) sin(omega (t - t_start) - k_s s),
// omega = 2 pi / period, k_s = k sin(angle) along the edge with k from the
// model's own dispersion relation, r(t) a half-cosine ramp over `ramp`.
struct WavemakerSpec {
  Side edge = Side::west;
  double amplitude = 0;
  double period = 0;
  double angle_deg = 0;  // from the edge normal, towards +s
  double t_start = 0;
  double ramp = 0;
};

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
  std::string model;  // a name from the model registry (models/registry.hpp)
  // The [model] keys a registry row declares by name (option_key) rather than
  // as ModelParams members: the parameters of the height-field and
  // shallow-water models.
  Options model_options;
  Precision precision = Precision::float64;
  std::vector<ConstraintSpec> constraints;
  std::vector<ObjectSpec> objects;
  std::vector<DisturbanceSpec> disturbances;
  WaterSpec water;
  BathymetrySpec bathymetry;
  SpongeSpec sponge;
  std::vector<WavemakerSpec> wavemakers;
  TimeSpec time;
  // The [integrator] table: the options of time.integrator, by the keys its
  // registry row declares (defaults filled in).
  Options integrator_options;
  RecordSpec record;
};

}  // namespace wavetank
