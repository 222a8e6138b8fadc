#include "run/driver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace wavetank {

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::completed: return "completed";
    case RunStatus::unstable: return "unstable";
    case RunStatus::failed: return "failed";
  }
  return "?";
}

IntegratorConfig integrator_config(const Scene& scene) {
  IntegratorConfig c;
  c.dt = scene.time.dt;
  c.rtol = scene.time.rtol;
  c.atol = scene.time.atol;
  c.max_steps = scene.time.max_steps;
  return c;
}

namespace {

enum Ev : unsigned { kSeries = 1, kSnap = 2, kImpulse = 4, kSync = 8, kEnd = 16 };

struct Event {
  double t;
  unsigned what;
};

// Sorted, merged timeline; times closer than tol are one event.
std::vector<Event> timeline(const Scene& sc, const Forcing& forcing, bool sync_every_dt) {
  std::vector<Event> ev;
  const double T = sc.time.t_end, dt = sc.time.dt;
  const double sdt = sc.record.series_dt > 0 ? sc.record.series_dt : dt;
  const long ns = static_cast<long>(std::floor(T / sdt + 1e-9));
  for (long k = 0; k <= ns; ++k) ev.push_back({k * sdt, kSeries});
  for (double t : sc.record.snapshots) ev.push_back({t, kSnap});
  for (const auto& it : forcing.impulses) ev.push_back({it.spec.t, kImpulse});
  for (const auto& it : forcing.forces) {  // force windows start and end on event times
    ev.push_back({it.spec.t, kSync});
    ev.push_back({std::min(T, it.spec.t + it.spec.duration), kSync});
  }
  if (sync_every_dt) {
    const long nd = static_cast<long>(std::floor(T / dt + 1e-9));
    for (long k = 0; k <= nd; ++k) ev.push_back({k * dt, kSync});
  }
  ev.push_back({T, kEnd});
  std::sort(ev.begin(), ev.end(), [](const Event& a, const Event& b) { return a.t < b.t; });
  std::vector<Event> merged;
  const double tol = 1e-9 * std::max(1.0, T);
  for (const auto& e : ev) {
    if (e.t > T + tol) continue;
    if (!merged.empty() && std::abs(merged.back().t - e.t) <= tol) merged.back().what |= e.what;
    else merged.push_back(e);
  }
  return merged;
}

template <class T>
bool all_finite(const T* y, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(y[i])) return false;
  return true;
}

}  // namespace

template <class T>
RunReport run_scene(const Scene& scene, const Model<T>& model, Integrator<T>& integ, const IntegratorConfig& cfg,
                    ResultSink* sink, AlignedVector<T>* final_state) {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  RunReport rep;
  const std::size_t nd = model.ndof(), n = model.nodes();
  AlignedVector<T> y(2 * nd, T(0));
  T* x = y.data();
  T* v = y.data() + nd;
  model.project(0.0, x, v);
  integ.init(model, y.data(), 0.0, cfg);

  // Objects move and forces switch on the dt grid; adaptive methods must stop
  // there so that the object constraint is re-imposed at least every dt.
  const bool sync = model.has_objects();
  const auto events = timeline(scene, model.forcing(), sync);
  const auto probes = probe_nodes(model.params(), scene.record.probes);
  std::vector<double> heights(n), pos, nrm;
  if (scene.record.positions) pos.resize(3 * n);
  if (scene.record.normals) nrm.resize(3 * n);
  // Automatic bound: the energy of MOTION (total minus the rest state's, which
  // is the stored pre-tension energy when s < 1) may not exceed growth x its
  // value right after the disturbances.
  const double growth = 100.0;
  double e_ref = 0;
  const double e_rest = [&] {
    AlignedVector<T> zero(nd, T(0));
    return model.potential_energy(zero.data());
  }();
  const bool auto_bound = model.forcing().forces.empty();
  std::vector<bool> applied(model.forcing().impulses.size(), false);
  double step_s = 0;

  auto fail = [&](RunStatus st, const std::string& msg, double t) {
    rep.status = st;
    rep.message = msg;
    rep.t_stop = t;
  };

  for (const auto& e : events) {
    if (e.t > integ.time()) {
      const auto a = clock::now();
      const Outcome o = integ.advance_to(e.t);
      step_s += std::chrono::duration<double>(clock::now() - a).count();
      if (!o.ok()) {
        std::ostringstream m;
        if (o.status == OutcomeStatus::non_finite) {
          m << "unstable at step " << integ.stats().steps << ", t = " << integ.time() << " (" << o.message << ")";
          fail(RunStatus::unstable, m.str(), integ.time());
        } else {
          m << "integrator failed at step " << integ.stats().steps << ", t = " << integ.time() << ": "
            << to_string(o.status) << ": " << o.message;
          fail(RunStatus::failed, m.str(), integ.time());
        }
        break;
      }
    }
    const double t = e.t;
    bool changed = false;
    if (e.what & kImpulse) {
      for (std::size_t q = 0; q < applied.size(); ++q) {
        if (applied[q]) continue;
        if (std::abs(model.forcing().impulses[q].spec.t - t) <= 1e-9 * std::max(1.0, scene.time.t_end)) {
          model.apply_impulse(q, x, v);
          applied[q] = true;
          changed = true;
        }
      }
    }
    if (changed || (sync && (e.what & kSync))) {
      model.project(t, x, v);
      integ.reset();
    }
    if (!all_finite(y.data(), y.size())) {
      std::ostringstream m;
      m << "unstable at step " << integ.stats().steps << ", t = " << t << " (non-finite state)";
      fail(RunStatus::unstable, m.str(), t);
      break;
    }
    const Energy en = model.energy(x, v);
    if (changed) e_ref = std::max(e_ref, en.total() - e_rest);
    if (scene.time.energy_bound > 0 && en.total() > scene.time.energy_bound) {
      std::ostringstream m;
      m << "unstable at step " << integ.stats().steps << ", t = " << t << " (energy " << en.total()
        << " > bound " << scene.time.energy_bound << ")";
      fail(RunStatus::unstable, m.str(), t);
      break;
    }
    if (auto_bound && e_ref > 0 && en.total() - e_rest > growth * e_ref) {
      std::ostringstream m;
      m << "unstable at step " << integ.stats().steps << ", t = " << t << " (energy " << en.total() << " > "
        << growth << " x the motion energy " << e_ref << " after the disturbances, above the rest energy " << e_rest
        << ")";
      fail(RunStatus::unstable, m.str(), t);
      break;
    }
    if (sink && (e.what & (kSeries | kSnap | kEnd))) {
      model.heights(x, heights.data());
      if (e.what & (kSeries | kEnd)) {
        SeriesRow row;
        row.t = t;
        row.step = integ.stats().steps;
        row.energy = en;
        row.momentum = model.momentum(x, v);
        const auto [mn, mx] = std::minmax_element(heights.begin(), heights.end());
        row.min_height = *mn;
        row.max_height = *mx;
        for (int k : probes) row.probes.push_back(heights[k]);
        sink->series(row);
      }
      if (e.what & kSnap) {
        if (!pos.empty()) model.positions(x, pos.data());
        if (!nrm.empty()) model.normals(x, nrm.data());
        sink->snapshot(t, integ.stats().steps, heights.data(), pos.empty() ? nullptr : pos.data(),
                       nrm.empty() ? nullptr : nrm.data());
      }
    }
    rep.t_stop = t;
  }
  rep.steps = integ.stats().steps;
  rep.stats = integ.stats();
  rep.wall_step_s = step_s;
  rep.energy_reference = e_ref;
  rep.wall_total_s = std::chrono::duration<double>(clock::now() - t_start).count();
  if (final_state) *final_state = std::move(y);
  return rep;
}

template RunReport run_scene<float>(const Scene&, const Model<float>&, Integrator<float>&, const IntegratorConfig&,
                                    ResultSink*, AlignedVector<float>*);
template RunReport run_scene<double>(const Scene&, const Model<double>&, Integrator<double>&,
                                     const IntegratorConfig&, ResultSink*, AlignedVector<double>*);

}  // namespace wavetank
