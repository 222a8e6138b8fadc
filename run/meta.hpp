// meta.json of a result directory, built in one place. result_meta: the
// block every result's meta.json starts with (what it is, the provenance
// block of io/provenance.hpp, the full resolved scene and its snapshot
// times). run_meta: a simulation's meta.json: that block plus the model, the
// precision, the integrator (its registry row and the configuration it ran
// with) and the run report (status, message, steps, statistics, how output
// times relate to the steps). Every caller that writes a simulation's result
// directory (`wavetank simulate`, paper_scene's cases) uses run_meta; the
// experiments' own meta.json (exp::write_meta) carries the same provenance
// block.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "run/driver.hpp"

namespace wavetank {

nlohmann::json result_meta(const std::string& kind, const Scene& scene);

nlohmann::json stats_json(const IntegratorStats& s);

// The integrator is scene.time.integrator (its registry row); cfg the
// configuration the run used.
template <class T>
nlohmann::json run_meta(const Scene& scene, const Model<T>& model, const RunReport& report,
                        const IntegratorConfig& cfg);

}  // namespace wavetank
