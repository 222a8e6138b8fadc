#include "reference/record.hpp"

#include <algorithm>

#include "models/second_order_model.hpp"
#include "run/schedule.hpp"

namespace wavetank {

std::size_t record_reference(const Scene& sc, const StateFn& state, ResultSink& sink) {
  const auto model = make_second_order_model<double>(sc);
  const std::size_t n = model->nodes(), nd = model->ndof();
  const std::size_t off = model->components() == 3 ? 2 * n : 0;
  std::vector<double> x(nd, 0.0), v(nd, 0.0), z(n), vz(n), pos, nrm, vel;
  if (sc.record.positions) pos.resize(3 * n);
  if (sc.record.normals) nrm.resize(3 * n);
  if (sc.record.velocity) vel.resize(3 * n);
  auto or_null = [](std::vector<double>& a) { return a.empty() ? nullptr : a.data(); };
  const auto probes = probe_nodes(sc.params, sc.record.probes);
  std::size_t snaps = 0;
  auto record = [&](double t, long steps, unsigned what) {
    if (!(what & (kRecordEvents | kEnd))) return;
    state(t, z.data(), vz.data());
    std::copy(z.begin(), z.end(), x.begin() + static_cast<std::ptrdiff_t>(off));
    std::copy(vz.begin(), vz.end(), v.begin() + static_cast<std::ptrdiff_t>(off));
    if (what & (kSeries | kEnd)) {
      SeriesRow row;
      row.t = t;
      row.step = steps;
      row.energy = model->energy(x.data(), v.data());
      row.momentum = model->momentum(x.data(), v.data());
      const auto [mn, mx] = std::minmax_element(z.begin(), z.end());
      row.min_height = *mn;
      row.max_height = *mx;
      for (int k : probes) row.probes.push_back(z[static_cast<std::size_t>(k)]);
      sink.series(row);
    }
    if (what & kSnapshot) {
      if (!pos.empty()) model->positions(x.data(), pos.data());
      if (!nrm.empty()) model->normals(x.data(), nrm.data());
      if (!vel.empty()) model->velocities_of(v.data(), vel.data());
      sink.frame(t, steps, z.data(), or_null(pos), or_null(nrm), or_null(vel));
      ++snaps;
    }
  };
  StepClock clock(sc, model->forcing(), model->has_objects(), sc.time.dt);
  const Event e0 = clock.start();
  record(e0.t, 0, e0.what);
  long steps = 0;
  for (Segment s; clock.next(s);) {
    steps += s.full + 1;
    record(s.t_record, steps, s.due.what);
  }
  return snaps;
}

}  // namespace wavetank
