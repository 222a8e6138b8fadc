// `wavetank simulate`: scene + integrator -> result directory.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli/commands.hpp"
#include "integrators/registry.hpp"
#include "run/check.hpp"
#include "run/driver.hpp"
#include "run/meta.hpp"
#include "io/interrupt.hpp"
#include "io/output_budget.hpp"
#include "io/progress.hpp"
#include "io/result_writer.hpp"
#include "io/scene_io.hpp"

namespace wavetank {

namespace {

template <class T>
int simulate_as(const Scene& sc, const SimulateArgs& a, io::OutputDir out) {
  auto model = make_model<T>(sc);
  auto integ = make_integrator<T>(sc.time.integrator);
  const auto cfg = integrator_config(sc);
  ResultWriter writer(std::move(out), sc.params, sc.record.probes.size());
  const RunReport rep = run_scene(sc, *model, *integ, cfg, &writer);
  writer.commit(run_meta(sc, *model, rep, cfg));
  const auto* info = find_integrator(sc.time.integrator);
  if (!a.quiet) {
    std::cerr << "[simulate] " << sc.name << ": " << to_string(rep.status) << " at t = " << rep.t_stop << ", "
              << rep.steps << " steps, " << rep.wall_step_s << " s stepping (" << info->name << ", "
              << (sizeof(T) == 4 ? "float" : "double") << ") -> " << a.out << "\n";
    if (!rep.message.empty()) std::cerr << "[simulate] " << rep.message << "\n";
  }
  return rep.status == RunStatus::completed ? 0 : 3;
}

// The flags as typed overrides, after --set: a given value always reaches
// the key table, which refuses NaN, infinities and an empty integrator name.
Overrides flag_overrides(const SimulateArgs& a) {
  Overrides ov;
  if (a.integrator) ov.push_back({"time.integrator", *a.integrator});
  if (a.dt) ov.push_back({"time.dt", *a.dt});
  if (a.rtol) ov.push_back({"time.rtol", *a.rtol});
  if (a.atol) ov.push_back({"time.atol", *a.atol});
  return ov;
}

}  // namespace

// Loads and validates a scene; on error prints the message and returns false.
bool load_checked(const std::string& path, const std::vector<std::string>& ov, Scene& out, const Overrides& typed) {
  try {
    out = load_scene_with(path, typed, ov);
    check_runnable(out);
    return true;
  } catch (const SceneError& e) {
    std::cerr << "wavetank: scene error: " << e.what() << "\n";  // as run_guarded, but the caller decides
    return false;
  }
}

bool parse_max_output(const std::string& text, double& bytes) {
  if (parse_size(text, bytes)) return true;
  std::cerr << "wavetank: --max-output: '" << text << "' is not a size (e.g. 2GiB, 500MB, 1e9)\n";
  return false;
}

int cmd_simulate(const SimulateArgs& a) {
  double max_output = 0;
  if (!parse_max_output(a.max_output, max_output)) return 2;
  // the output rules and the lock first: a refused --out costs no work
  auto out = open_output_dir(a.out, a.force);
  if (!out) return 2;
  Scene sc;
  if (!load_checked(a.scene, a.set, sc, flag_overrides(a))) return 2;
  try {
    check_output_size(sc, max_output);
  } catch (const SceneError& e) {
    std::cerr << "wavetank: scene error: " << e.what() << "\n";
    return 2;
  }
  io::enable_progress("simulate", a.quiet);
  return run_guarded([&] {
    return sc.precision == Precision::float32 ? simulate_as<float>(sc, a, std::move(*out))
                                              : simulate_as<double>(sc, a, std::move(*out));
  });
}

std::optional<io::OutputDir> open_output_dir(const std::string& out, bool force) {
  try {
    return std::optional<io::OutputDir>(std::in_place, out, force);
  } catch (const io::OutputRefused& e) {
    std::cerr << "wavetank: refused: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "wavetank: refused: '" << out << "': " << e.what() << "\n";
  }
  return std::nullopt;
}

bool open_output_file(std::optional<io::OutputFile>& file, const std::string& path, bool force, io::FileKind kind) {
  try {
    file.emplace(path, force, std::move(kind));
    return true;
  } catch (const std::exception& e) {
    std::cerr << "wavetank: refused: " << e.what() << "\n";
    return false;
  }
}

int run_guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const SceneError& e) {
    std::cerr << "wavetank: scene error: " << e.what() << "\n";
    return 2;
  } catch (const io::OutputRefused& e) {
    std::cerr << "wavetank: refused: " << e.what() << "\n";
    return 2;
  } catch (const io::Interrupted& e) {
    std::cerr << "wavetank: " << e.what() << "; nothing written\n";
    return e.exit_status();
  } catch (const NpyError& e) {  // a bad input file
    std::cerr << "wavetank: bad file: " << e.what() << "\n";
    return 2;
  } catch (const ResultError& e) {
    std::cerr << "wavetank: bad result: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wavetank: error: " << e.what() << "\n";
    return 1;
  }
}

int cmd_validate(const std::string& scene, const std::vector<std::string>& set) {
  Scene sc;
  if (!load_checked(scene, set, sc)) return 2;
  std::cout << scene_to_json(sc).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  return 0;
}

int cmd_integrators(bool json) {
  if (json) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& i : integrator_registry())
      arr.push_back({{"name", i.name},         {"order", i.order},     {"implicit", i.implicit},
                     {"adaptive", i.adaptive}, {"symplectic", i.symplectic}, {"library", i.library},
                     {"float", static_cast<bool>(i.make_float)}, {"summary", i.summary}});
    std::cout << arr.dump(2) << "\n";
    return 0;
  }
  std::printf("%-32s %5s %-8s %-8s %-10s %-9s %s\n", "name", "order", "implicit", "adaptive", "symplectic",
              "library", "summary");
  for (const auto& i : integrator_registry())
    std::printf("%-32s %5d %-8s %-8s %-10s %-9s %s\n", i.name.c_str(), i.order, i.implicit ? "yes" : "no",
                i.adaptive ? "yes" : "no", i.symplectic ? "yes" : "no", i.library.c_str(), i.summary.c_str());
  return 0;
}

}  // namespace wavetank
