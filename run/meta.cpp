#include "run/meta.hpp"

#include "integrators/registry.hpp"
#include "io/provenance.hpp"
#include "io/scene_io.hpp"
#include "models/registry.hpp"
#include "run/modified_energy.hpp"

namespace wavetank {

nlohmann::json result_meta(const std::string& kind, const Scene& sc) {
  nlohmann::json m;
  m["kind"] = kind;
  m["provenance"] = provenance();
  m["scene"] = scene_to_json(sc);
  m["snapshot_times"] = sc.record.snapshots;
  return m;
}

nlohmann::json stats_json(const IntegratorStats& s) {
  return {{"steps", s.steps},         {"rhs_evals", s.rhs_evals},   {"jac_evals", s.jac_evals},
          {"jv_evals", s.jv_evals},   {"lin_iters", s.lin_iters},   {"nonlin_iters", s.nonlin_iters},
          {"rejected", s.rejected},   {"failures", s.failures},     {"restarts", s.restarts}};
}

template <class T>
nlohmann::json run_meta(const Scene& sc, const Model<T>& model, const RunReport& rep, const IntegratorConfig& cfg) {
  nlohmann::json m = result_meta("simulation", sc);
  m["model"] = model.name();
  // the linear damping rate the model states (its registry row): what compare
  // checks a reference's rate against
  if (const ModelInfo* row = find_model(sc.model); row && row->damping)
    m["damping"] = {{"rate", row->damping(sc)}, {"key", row->damping_key}};
  m["precision"] = sizeof(T) == 4 ? "float" : "double";
  nlohmann::json integ = {{"name", sc.time.integrator}, {"dt", cfg.dt},   {"rtol", cfg.rtol},
                          {"atol", cfg.atol},           {"max_steps", cfg.max_steps}};
  if (const IntegratorInfo* info = find_integrator(sc.time.integrator)) {
    integ["order"] = info->order;
    integ["implicit"] = info->implicit;
    integ["adaptive"] = info->adaptive;
    integ["symplectic"] = info->symplectic;
    integ["library"] = info->library;
  }
  // what series.csv's modified_energy column holds, or why there is none
  integ["modified_energy"] = modified_energy_note(sc.time.integrator);
  m["integrator"] = integ;
  m["run"] = {{"status", to_string(rep.status)},
              {"message", rep.message},
              {"t_stop", rep.t_stop},
              {"t_end", sc.time.t_end},
              {"steps", rep.steps},
              {"stopped_early", rep.stopped_early},
              {"recording", rep.recording},
              {"off_grid_records", rep.off_grid_records},
              {"wall_step_s", rep.wall_step_s},
              {"wall_total_s", rep.wall_total_s},
              {"energy_reference", rep.energy_reference},
              {"stats", stats_json(rep.stats)}};
  return m;
}

template nlohmann::json run_meta<float>(const Scene&, const Model<float>&, const RunReport&, const IntegratorConfig&);
template nlohmann::json run_meta<double>(const Scene&, const Model<double>&, const RunReport&, const IntegratorConfig&);

}  // namespace wavetank
