#include "reference/record.hpp"

#include <algorithm>

#include "models/model.hpp"
#include "reference/timeline.hpp"

namespace wavetank {

std::size_t record_reference(const Scene& sc, const StateFn& state, ResultSink& sink) {
  const auto model = make_model<double>(sc);
  const std::size_t n = model->nodes(), nd = model->ndof();
  const std::size_t off = model->components() == 3 ? 2 * n : 0;
  std::vector<double> x(nd, 0.0), v(nd, 0.0), z(n), vz(n), pos, nrm;
  if (sc.record.positions) pos.resize(3 * n);
  if (sc.record.normals) nrm.resize(3 * n);
  const auto probes = probe_nodes(sc.params, sc.record.probes);
  long steps = 0;
  double t_prev = 0;
  std::size_t snaps = 0;
  for (const auto& e : driver_timeline(sc)) {
    steps += static_cast<long>(fixed_step_schedule(t_prev, e.t, sc.time.dt).size());
    t_prev = std::max(t_prev, e.t);
    if (!(e.series || e.end || e.snapshot)) continue;
    state(e.t, z.data(), vz.data());
    std::copy(z.begin(), z.end(), x.begin() + static_cast<std::ptrdiff_t>(off));
    std::copy(vz.begin(), vz.end(), v.begin() + static_cast<std::ptrdiff_t>(off));
    if (e.series || e.end) {
      SeriesRow row;
      row.t = e.t;
      row.step = steps;
      row.energy = model->energy(x.data(), v.data());
      row.momentum = model->momentum(x.data(), v.data());
      const auto [mn, mx] = std::minmax_element(z.begin(), z.end());
      row.min_height = *mn;
      row.max_height = *mx;
      for (int k : probes) row.probes.push_back(z[k]);
      sink.series(row);
    }
    if (e.snapshot) {
      if (!pos.empty()) model->positions(x.data(), pos.data());
      if (!nrm.empty()) model->normals(x.data(), nrm.data());
      sink.snapshot(e.t, steps, z.data(), pos.empty() ? nullptr : pos.data(), nrm.empty() ? nullptr : nrm.data());
      ++snaps;
    }
  }
  return snaps;
}

}  // namespace wavetank
