// A sweep's plan: axes of scene keys expanded into runs (the Cartesian
// product, the first axis varying slowest, a zipped axis counting as one),
// each with a deterministic id built from its axis values. This is the part
// of `wavetank sweep` (app/cli/sweep*.cpp, docs/sweeps.md) below both the
// CLI, which reads the axes from a sweep file, and the experiments, which
// declare their parameter grids as axes in code and walk the runs this
// expands (docs/sweeps.md, "Experiments on the engine").
#pragma once
#include <cstddef>
#include <stdexcept>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

#include "models/keys.hpp"

namespace wavetank::sweep {

// A bad sweep (file, command line or an experiment's axes): "WHERE: KEY:
// problem" (exit 2 in the CLI).
class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One axis: one key (one value per entry of `values`) or several zipped keys
// (each entry one value per key). Values are kept typed, as the typed
// overrides of io/scene_io.hpp.
struct Axis {
  std::vector<std::string> keys;
  std::vector<std::vector<KeyValue>> values;  // [entry][key]

  // One key, one run per value (an experiment's axis in code).
  template <class T>
  static Axis of(const std::string& key, const std::vector<T>& vs) {
    Axis ax;
    ax.keys = {key};
    for (const auto& v : vs) ax.values.push_back({to_value(v)});
    return ax;
  }

 private:
  template <class T>
  static KeyValue to_value(const T& v) {
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) return static_cast<long long>(v);
    else if constexpr (std::is_convertible_v<T, std::string>) return std::string(v);
    else return KeyValue(v);
  }
};

struct Run {
  std::string id;         // deterministic, from the axis values (a directory name)
  std::size_t index = 0;  // position in the expansion (first axis slowest)
  Overrides set;          // the fixed overrides, then this run's axis values
  std::vector<std::pair<std::string, std::string>> values;  // axis key -> value as TOML writes it

  // This run's value of `key` (its axis value, else the fixed one); throws
  // std::logic_error when the plan does not set it (a bug in the caller).
  const KeyValue& value(const std::string& key) const;
  double number(const std::string& key) const;  // a float or integer value as double
  std::string text(const std::string& key) const;  // a string value
};

std::vector<std::string> axis_keys(const std::vector<Axis>& axes);

// A key on two axes refuses the plan: "WHERE: axis: key 'K' is on two axes".
void check_axis_keys(const std::vector<Axis>& axes, const std::string& where);

// The runs of `fixed` (every run's overrides) x `axes`; throws SweepError
// naming `where` (more than 100000 runs, a key on two axes, two runs whose
// ids would be the same). No axes: one run, id "base".
std::vector<Run> expand(const Overrides& fixed, const std::vector<Axis>& axes, const std::string& where);

// 64-bit FNV-1a as 16 hex digits (stable across builds and machines).
std::string fnv1a_hex(const std::string& text);

}  // namespace wavetank::sweep
