// What a run will write, estimated from the scene before it starts, so that
// a run that cannot finish (series rows every 1e-9, 200 000 snapshot frames)
// is refused up front instead of failing hours later on a full disk:
//   series.csv     rows x columns x at most 25 bytes, rows = t_end / series_dt
//                  (series_dt = 0: every dt) + 2;
//   snapshots      frames x nodes x (1 + 3 positions + 3 normals + 3
//                  velocities, as recorded) x 8 bytes, plus a snapshots.csv
//                  row each.
// `simulate` and `reference` refuse more than --max-output bytes (default
// kDefaultMaxOutput) naming the key and the size; the user can raise it.
#pragma once
#include <cstdint>
#include <string>

#include "models/scene.hpp"

namespace wavetank {

inline constexpr double kDefaultMaxOutput = 2.0 * (1u << 30);  // 2 GiB

struct OutputEstimate {
  double series_rows = 0, series_bytes = 0;
  double frames = 0, frame_bytes = 0, snapshot_bytes = 0;
  double total_bytes() const { return series_bytes + snapshot_bytes; }
};
OutputEstimate estimate_output(const Scene& scene);
// SceneError("record.series_dt" / "record.snapshots", "... about SIZE ...
// more than --max-output LIMIT ...") when the estimate exceeds max_bytes.
void check_output_size(const Scene& scene, double max_bytes);

// The timeline a run will walk (run/schedule.cpp counts the grids of dt,
// series_dt and constraint_dt up to t_end in doubles): SceneError naming the
// key when a grid has more than 2^53 points (no longer exact integers: the
// step times would repeat), or when a fixed-step method needs more than
// time.max_steps steps (floor(t_end / dt): certain to stop at the limit).
// validate_scene runs it for every scene.
void check_timeline(const Scene& scene);

// "2GiB", "500MB", "1.5G", "4096": bytes (K/M/G/T and KiB.. are powers of
// 1024, KB/MB/GB/TB of 1000); false when the text is not a size.
bool parse_size(const std::string& text, double& bytes);
// 2147483648 -> "2 GiB", 1.5e12 -> "1.36 TiB"
std::string size_text(double bytes);

}  // namespace wavetank
