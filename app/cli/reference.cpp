// `wavetank reference`: scene -> exact/spectral reference result directory,
// in the same format as `simulate` (series.csv, snapshots.csv, heights.npy,
// meta.json with "kind": "reference"), so `compare` treats both alike.
#include <cmath>
#include <iostream>

#include "app/cli/commands.hpp"
#include "io/output_budget.hpp"
#include "io/result_writer.hpp"
#include "io/scene_io.hpp"
#include "reference/linear_reference.hpp"
#include "reference/ocean.hpp"
#include "reference/record.hpp"
#include "run/meta.hpp"

namespace wavetank {

namespace {

// The numeric flags: finite, in range; false after naming the flag.
bool check_flags(const ReferenceArgs& a) {
  struct Flag {
    const char* name;
    double v;
    double lo;
    bool open;  // > lo, else >= lo
  };
  const Flag flags[] = {{"--metres-per-h", a.metres_per_h, 0, true},     {"--seconds-per-unit", a.seconds_per_unit, 0, false},
                        {"--depth", a.depth_m, 0, false},                {"--match-wavelength", a.match_wavelength_h, 0, false},
                        {"--wind-speed", a.wind_speed, 0, true},         {"--wind-dir", a.wind_dir_deg, -INFINITY, false},
                        {"--fetch", a.fetch_m, 0, true}};
  for (const auto& f : flags)
    if (!std::isfinite(f.v) || (f.open ? !(f.v > f.lo) : !(f.v >= f.lo))) {
      std::cerr << "wavetank: " << f.name << ": must be a finite number" << (std::isinf(f.lo) ? "" : f.open ? " > 0" : " >= 0")
                << ", got " << f.v << "\n";
      return false;
    }
  return true;
}

}  // namespace

int cmd_reference(const ReferenceArgs& a) {
  double max_output = 0;
  if (!parse_max_output(a.max_output, max_output) || !check_flags(a)) return 2;
  ReferenceKind kind;
  if (!parse_reference_kind(a.kind, kind)) {
    std::cerr << "wavetank: --kind: '" << a.kind << "' is not one of: lattice, scheme, membrane, water, ocean\n";
    return 2;
  }
  if (a.spectrum != "phillips" && a.spectrum != "jonswap") {
    std::cerr << "wavetank: --spectrum: '" << a.spectrum << "' is not one of: phillips, jonswap\n";
    return 2;
  }
  // the output rules and the lock first: a refused --out costs no work
  auto out = open_output_dir(a.out, a.force);
  if (!out) return 2;
  Scene sc;
  if (!load_checked(a.scene, a.set, sc)) return 2;
  try {
    check_output_size(sc, max_output);
  } catch (const SceneError& e) {
    std::cerr << "wavetank: scene error: " << e.what() << "\n";
    return 2;
  }
  return run_guarded([&] {
    // build (and validate) the reference before anything is written
    std::unique_ptr<LinearReference> lin;
    std::unique_ptr<OceanSurface> ocean;
    nlohmann::json info;
    StateFn fn;
    if (kind == ReferenceKind::ocean) {
      OceanParams op;
      if (a.spectrum != "phillips" && a.spectrum != "jonswap")
        throw SceneError("spectrum", "'" + a.spectrum + "' is not one of: phillips, jonswap");
      op.spectrum = a.spectrum == "jonswap" ? OceanSpectrum::jonswap : OceanSpectrum::phillips;
      op.wind_speed = a.wind_speed;
      op.wind_dir_deg = a.wind_dir_deg;
      op.fetch_m = a.fetch_m;
      op.seed = a.seed;
      op.metres_per_h = a.metres_per_h;
      op.seconds_per_unit = a.seconds_per_unit > 0 ? a.seconds_per_unit : 1.0;
      op.water = water_constants(sc);  // water.g, water.sigma_over_rho
      op.depth_m = a.depth_m > 0 ? a.depth_m : sc.bathymetry.depth;
      ocean = std::make_unique<OceanSurface>(sc, op);
      info = ocean->describe();
      fn = [&](double t, double* z, double* vz) { ocean->state_at(t, z, vz); };
    } else {
      WaterMapping wm = water_mapping(sc);  // water.g, water.sigma_over_rho, bathymetry.depth
      wm.metres_per_h = a.metres_per_h;
      wm.seconds_per_unit = a.seconds_per_unit;
      if (a.depth_m > 0) wm.depth_m = a.depth_m;
      wm.match_wavelength_h = a.match_wavelength_h;
      if (!(wm.metres_per_h > 0)) throw SceneError("metres_per_h", "must be > 0");
      lin = std::make_unique<LinearReference>(sc, kind, wm);
      info = lin->describe();
      fn = [&](double t, double* z, double* vz) { lin->state_at(t, z, vz); };
    }
    ResultWriter writer(std::move(*out), sc.params, sc.record.probes.size());
    record_reference(sc, fn, writer);
    nlohmann::json meta = result_meta("reference", sc);
    meta["reference"] = info;
    meta["precision"] = info.value("transform_precision", "double");
    meta["run"] = {{"status", "completed"}, {"t_stop", sc.time.t_end}, {"t_end", sc.time.t_end}};
    writer.commit(meta);
    if (!a.quiet)
      std::cerr << "[reference] " << sc.name << ": " << a.kind << " via " << info.value("route", "?") << " -> "
                << a.out << "\n";
    return 0;
  });
}

}  // namespace wavetank
