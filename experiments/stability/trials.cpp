#include "experiments/stability/trials.hpp"

#include "experiments/stability/counting_model.hpp"
#include "integrators/registry.hpp"

#include <cmath>

namespace wavetank::stability {

Scene trial_scene(Scene sc, const std::string& integ, double dt, long steps) {
  sc.time.integrator = integ;
  sc.time.dt = dt;
  sc.time.t_end = dt * static_cast<double>(steps);
  sc.record.series_dt = sc.time.t_end / 10;
  sc.record.snapshots.clear();
  return sc;
}

Trial classify(const RunReport& r) {
  switch (r.status) {
    case RunStatus::completed: return {Stop::none, ""};
    case RunStatus::failed: return {Stop::solver_failure, r.message};
    case RunStatus::unstable:
      // the driver's messages: "(non-finite state)", "(the energy or momentum
      // overflowed)", or its growth bound's "(energy E > ...)"
      if (r.message.find("non-finite") != std::string::npos || r.message.find("overflowed") != std::string::npos)
        return {Stop::non_finite, r.message};
      return {r.message.find("energy ") != std::string::npos ? Stop::energy_growth : Stop::non_finite, r.message};
  }
  return {Stop::solver_failure, r.message};
}

Trial run_trial(const Scene& base, const std::string& integ, double dt, long steps, AlignedVector<double>* y) {
  try {
    const Scene sc = trial_scene(base, integ, dt, steps);
    auto model = make_second_order_model<double>(sc);
    auto in = make_integrator<double>(integ);
    return classify(run_scene(sc, *model, *in, integrator_config(sc), nullptr, y));
  } catch (const SceneError& e) {
    return {Stop::refused, e.what()};
  } catch (const std::exception& e) {
    return {Stop::solver_failure, e.what()};
  }
}

Evaluations count_evaluations(const Scene& base, const std::string& integ, double dt, long steps) {
  // the integrator alone on the kicked state, without the driver (whose
  // checks evaluate forces of their own for the modified energy)
  Evaluations ev;
  const Scene sc = trial_scene(base, integ, dt, steps);
  CountingModel model(sc);
  auto in = make_integrator<double>(integ);
  AlignedVector<double> y(model.state_size(), 0.0);
  for (std::size_t q = 0; q < model.forcing().impulses.size(); ++q) model.apply_impulse(q, y.data());
  model.project(0.0, y.data());
  try {
    in->init(model, y.data(), 0.0, integrator_config(sc));
    const Outcome o = in->steps(0.0, dt, steps);
    ev.completed = o.ok();
    ev.note = o.ok() ? (model.forces == 0 ? "not through the model" : "counted") : o.message;
  } catch (const std::exception& e) {
    ev.completed = false;
    ev.note = e.what();
  }
  const double n = in->stats().steps > 0 ? static_cast<double>(in->stats().steps) : 1.0;
  ev.forces = ev.completed ? model.forces / n : NAN;
  ev.jac_vecs = ev.completed ? model.jac_vecs / n : NAN;
  ev.jacobians = ev.completed ? model.jacobians / n : NAN;
  ev.reported = in->stats().rhs_evals / n;
  return ev;
}

}  // namespace wavetank::stability
