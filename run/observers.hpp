// What a run shows its observers at every recording event, and the stock
// observers every caller uses: the result recorder (series rows, snapshots
// and probes into a ResultSink, e.g. the result writer), a callback, a tee,
// and snapshot heights kept in memory.
#pragma once
#include <functional>
#include <limits>
#include <vector>

#include "io/result.hpp"
#include "models/model.hpp"
#include "run/schedule.hpp"

namespace wavetank {

template <class T>
struct Sample {
  double t;            // the time of the state (a step end for fixed-step methods)
  double requested;    // the earliest requested time recorded here
  long step;           // steps taken so far
  unsigned what;       // kSeries, kSnapshot, kEnd bits
  const Model<T>& model;
  const T* y;
  const Energy& energy;
  // the method's modified energy (run/modified_energy.hpp); NaN when it has none
  double modified_energy = std::numeric_limits<double>::quiet_NaN();
};

template <class T>
class Observer {
 public:
  virtual ~Observer() = default;
  // false stops the run early (it then completes at this time).
  virtual bool observe(const Sample<T>& s) = 0;
};

// The result format: a series row at every series (or end) event and a
// snapshot frame at every snapshot event, with heights, positions, normals
// and velocities as the scene's [record] table asks.
template <class T>
class ResultRecorder final : public Observer<T> {
 public:
  ResultRecorder(const Scene& scene, const Model<T>& model, ResultSink& sink);
  bool observe(const Sample<T>& s) override;

 private:
  ResultSink& sink_;
  std::vector<int> probes_;
  std::vector<double> heights_, pos_, nrm_, vel_;
};

template <class T>
class CallbackObserver final : public Observer<T> {
 public:
  explicit CallbackObserver(std::function<bool(const Sample<T>&)> fn) : fn_(std::move(fn)) {}
  bool observe(const Sample<T>& s) override { return fn_(s); }

 private:
  std::function<bool(const Sample<T>&)> fn_;
};

template <class T>
class Tee final : public Observer<T> {
 public:
  explicit Tee(std::vector<Observer<T>*> obs) : obs_(std::move(obs)) {}
  bool observe(const Sample<T>& s) override {
    bool go = true;
    for (auto* o : obs_) go = o->observe(s) && go;
    return go;
  }

 private:
  std::vector<Observer<T>*> obs_;
};

// Heights (node-major) of every snapshot frame, in memory.
template <class T>
class SnapshotHeights final : public Observer<T> {
 public:
  bool observe(const Sample<T>& s) override;
  std::vector<double> times;
  std::vector<std::vector<double>> heights;
};

}  // namespace wavetank
