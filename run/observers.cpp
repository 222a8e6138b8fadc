#include "run/observers.hpp"

#include <algorithm>
#include <cmath>

namespace wavetank {

template <class T>
ResultRecorder<T>::ResultRecorder(const Scene& scene, const Model<T>& model, ResultSink& sink)
    : sink_(sink), probes_(probe_nodes(model.params(), scene.record.probes)), heights_(model.nodes()) {
  if (scene.record.positions) pos_.resize(3 * model.nodes());
  if (scene.record.normals) nrm_.resize(3 * model.nodes());
  if (scene.record.velocity) vel_.resize(3 * model.nodes());
}

template <class T>
bool ResultRecorder<T>::observe(const Sample<T>& s) {
  s.model.heights(s.y, heights_.data());
  if (s.what & (kSeries | kEnd)) {
    SeriesRow row;
    row.t = s.t;
    row.step = s.step;
    row.energy = s.energy;
    row.momentum = s.model.momentum(s.y);
    const auto [mn, mx] = std::minmax_element(heights_.begin(), heights_.end());
    row.min_height = *mn;
    row.max_height = *mx;
    if (!std::isnan(s.modified_energy)) row.modified_energy = s.modified_energy;
    for (int k : probes_) row.probes.push_back(heights_[static_cast<std::size_t>(k)]);
    sink_.series(row);
  }
  if (s.what & kSnapshot) {
    if (!pos_.empty()) s.model.positions(s.y, pos_.data());
    if (!nrm_.empty()) s.model.normals(s.y, nrm_.data());
    if (!vel_.empty()) s.model.velocities(s.t, s.y, vel_.data());
    auto or_null = [](const std::vector<double>& v) { return v.empty() ? nullptr : v.data(); };
    sink_.frame(s.t, s.step, heights_.data(), or_null(pos_), or_null(nrm_), or_null(vel_));
  }
  return true;
}

template <class T>
bool SnapshotHeights<T>::observe(const Sample<T>& s) {
  if (!(s.what & kSnapshot)) return true;
  std::vector<double> z(s.model.nodes());
  s.model.heights(s.y, z.data());
  times.push_back(s.t);
  heights.push_back(std::move(z));
  return true;
}

template class ResultRecorder<float>;
template class ResultRecorder<double>;
template class SnapshotHeights<float>;
template class SnapshotHeights<double>;

}  // namespace wavetank
