// One run of a sweep, in this process: the scene of its axis values, the
// model and integrator of `wavetank simulate`, a normal result directory at
// DIR/runs/ID through io::OutputDir (lock, partial directory, atomic commit),
// and with [compare] the per-snapshot errors against an exact reference of
// the same scene in errors.csv inside it, written before the commit so the
// directory is complete with both or not there at all.
#include <omp.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/cli/sweep.hpp"
#include "integrators/registry.hpp"
#include "io/result_writer.hpp"
#include "io/scene_io.hpp"
#include "reference/compare.hpp"
#include "reference/linear_reference.hpp"
#include "reference/record.hpp"
#include "run/driver.hpp"
#include "run/meta.hpp"

namespace wavetank::sweep {

namespace {

// Snapshot heights as a ResultSink receives them: the same calls, hence the
// same times, as the result directory's heights.npy.
class MemorySink final : public ResultSink {
 public:
  MemorySink(std::string name, const Scene& sc) {
    data.dir = std::move(name);
    data.nx = sc.params.nx;
    data.ny = sc.params.ny;
    data.meta = {{"scene", scene_to_json(sc)}};  // compare reads the disturbance centre from it
  }
  void series(const SeriesRow&) override {}
  void snapshot(double t, long, const double* heights, const double*, const double*) override {
    data.times.push_back(t);
    data.heights.insert(data.heights.end(), heights, heights + static_cast<std::size_t>(data.nx) * data.ny);
  }
  ResultData data;
};

template <class T>
int run_as(const Spec& spec, const Run& run, const Scene& sc, io::OutputDir out) {
  auto model = make_model<T>(sc);
  auto integ = make_integrator<T>(sc.time.integrator);
  const auto cfg = integrator_config(sc);
  ResultWriter writer(std::move(out), sc.params, sc.record.probes.size());
  MemorySink mine("run " + run.id, sc);
  ResultRecorder<T> to_disk(sc, *model, writer), to_memory(sc, *model, mine);
  Tee<T> both({&to_disk, &to_memory});
  Observer<T>* observer = spec.reference.empty() ? static_cast<Observer<T>*>(&to_disk) : &both;
  const RunReport rep = run_observed<T>(sc, *model, *integ, cfg, observer);
  nlohmann::json meta = run_meta(sc, *model, rep, cfg);
  nlohmann::json values = nlohmann::json::object();
  for (const auto& [k, v] : run.values) values[k] = v;
  meta["sweep"] = {{"name", spec.name}, {"run_id", run.id},           {"index", run.index},
                   {"values", values},  {"plan_hash", spec.plan_hash}, {"compare", spec.reference}};
  if (!spec.reference.empty()) {
    ReferenceKind kind{};
    parse_reference_kind(spec.reference, kind);
    LinearReference ref(sc, kind, water_mapping(sc));  // water: the scene's water.g, sigma_over_rho, depth
    MemorySink exact(spec.reference + " reference", sc);
    record_reference(sc, [&](double t, double* z, double* vz) { ref.state_at(t, z, vz); }, exact);
    try {
      const auto rows = compare_results(mine.data, exact.data);
      std::FILE* f = std::fopen(writer.partial_path(kErrorsFile).c_str(), "w");
      if (!f) throw std::runtime_error("cannot write " + writer.partial_path(kErrorsFile));
      const std::string csv = compare_csv(rows);
      const bool ok = std::fwrite(csv.data(), 1, csv.size(), f) == csv.size();
      if (std::fclose(f) != 0 || !ok) throw std::runtime_error("cannot write " + writer.partial_path(kErrorsFile));
    } catch (const CompareError& e) {  // an unstable run stops early: fewer snapshots than the reference
      meta["sweep"]["compare_error"] = e.what();
    }
  }
  writer.commit(meta);
  return rep.status == RunStatus::completed ? 0 : 3;
}

}  // namespace

int run_one(const Spec& spec, const Run& run, const std::string& out_dir, double max_output_bytes, int threads) {
  Scene sc;
  try {
    sc = run_scene_of(spec, run, max_output_bytes);
  } catch (const SweepError& e) {
    std::cerr << "wavetank: sweep: " << e.what() << "\n";
    return 2;
  }
  // One thread per run unless asked: a sweep's parallelism is across runs
  // (--jobs, the array's tasks), so N runs on N cores do not each start a
  // thread per core. The numbers do not depend on it (runs are deterministic
  // whatever the thread count); meta.json records the count.
  omp_set_num_threads(threads);
  auto out = open_output_dir(out_dir + "/" + kRunsDir + "/" + run.id, false);
  if (!out) return 2;
  return run_guarded([&] {
    return sc.precision == Precision::float32 ? run_as<float>(spec, run, sc, std::move(*out))
                                              : run_as<double>(spec, run, sc, std::move(*out));
  });
}

}  // namespace wavetank::sweep
