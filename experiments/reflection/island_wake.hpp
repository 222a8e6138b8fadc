// Two reflection-type effects of the paper ("Boundary conditions and
// constraints"): the shadow of a fixed disc island hit by a plane pulse, and
// the wake of a sphere moving along the surface (a rigid [[object]]).
#pragma once
#include <string>
#include <vector>

#include "experiments/common/experiment.hpp"

namespace wavetank::reflect {

struct IslandSetup {
  double s = 0.8, amplitude = 0.01, radius = 3.0;  // right-moving Gaussian line pulse
  int nx = 128, ny = 96;                           // y periodic, x fixed edges
  double x0 = 16, island_x = 48, island_r = 8, dt = 0.1, t_end = 100;
};

struct IslandRun {
  std::vector<double> max_height;  // max over t of u_z, [ny][nx]
  std::vector<double> snapshots;   // [S][ny][nx]
  std::vector<double> snapshot_t;
  std::string status = "completed", message;
};
// scenes/island.toml (island_open.toml without the island)
IslandRun run_island(const exp::Args& a, const IslandSetup& s, bool with_island);

struct WakeSetup {
  double s = 0.8, speed = 2.0, sphere_r = 6, dip = 0.3;  // sphere dips `dip` below rest height
  int nx = 160, ny = 96;
  double x_start = 16, dt = 0.1, t_end = 60;
};

struct WakeRun {
  std::vector<double> snapshots;  // [S][ny][nx]
  std::vector<double> snapshot_t, object_x;
  std::string status = "completed", message;
};
// scenes/wake.toml
WakeRun run_wake(const exp::Args& a, const WakeSetup& s, const std::vector<double>& times);

// Half-angle of the wake cone (degrees) in one snapshot: in every column a
// distance 10..(x_obj - 10) behind the object, the outermost |y - y_c| where
// |u| exceeds `threshold` x the snapshot's max |u|; slope of a least-squares
// line through those points against the distance behind the object.
double wake_half_angle_deg(const std::vector<double>& z, int nx, int ny, double x_obj, double threshold,
                           double behind_min, double behind_max);

}  // namespace wavetank::reflect
