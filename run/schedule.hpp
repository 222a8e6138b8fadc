// The one timeline of a run, and the clock of a fixed-step run.
//
// Schedule: the scene's events in time order, generated lazily (a long run
// does not hold its timeline in memory): series rows every record.series_dt
// (0 = every dt), snapshots, velocity/position disturbances, the start and
// end of every force window, the constraint times k constraint_dt of a scene
// with moving objects, and t_end. Events closer than tol = 1e-9 max(1, t_end)
// are one event (at the earliest of their times).
//
// Physics events (disturbances, force windows, constraint times, t_end) are
// part of the problem: every method lands on them exactly. Recording events
// (series, snapshots) never change what a fixed-step method computes: its
// steps stay on their grid and a requested time between two steps is
// recorded at the end of the step that passes it (at the requested time
// itself when a step ends within eps = 1e-9 dt of it); requests that end up
// at the same time give one series row and one snapshot frame.
//
// StepClock: the steps of size dt a fixed-step run of the scene takes, from
// one landing to the next, and the events due at the end of each. The driver
// steps by it, and the scheme-exact reference takes the very same steps.
#pragma once
#include <cstddef>
#include <vector>

#include "models/forcing.hpp"
#include "models/scene.hpp"

namespace wavetank {

enum EventBits : unsigned {
  kSeries = 1u,
  kSnapshot = 2u,
  kImpulse = 4u,
  kForceSwitch = 8u,
  kConstraint = 16u,
  kEnd = 32u,
};
constexpr unsigned kRecordEvents = kSeries | kSnapshot;
constexpr unsigned kPhysicsEvents = kImpulse | kForceSwitch | kConstraint | kEnd;

struct Event {
  double t = 0;
  unsigned what = 0;
};

class Schedule {
 public:
  // objects: the scene has moving constraints (constraint times are events).
  Schedule(const Scene& scene, const Forcing& forcing, bool objects);
  // The next event in time order; false after t_end.
  bool next(Event& e);
  double tol() const { return tol_; }

 private:
  struct Source {
    std::vector<double> times;  // explicit times, sorted (snapshots, impulses, force switches)
    double step = 0;            // or a grid k * step for k = 0..count
    double count = -1;
    double k = 0;
    unsigned what = 0;
    std::size_t pos = 0;
    bool done() const { return step > 0 ? k > count : pos >= times.size(); }
    double peek() const { return step > 0 ? k * step : times[pos]; }
    void pop() { step > 0 ? void(k += 1) : void(++pos); }
  };
  std::vector<Source> sources_;
  double t_end_ = 0, tol_ = 0;
};

// One landing of a fixed-step run: `full` steps of dt from t0, then one step
// of h_last reaching t1, where `due` events are due (possibly several
// recording requests passed in that last step).
struct Segment {
  double t0 = 0;
  long full = 0;
  double h_last = 0;
  double t1 = 0;
  Event due;               // what is due at t1 (due.what = 0: none)
  double requested = 0;    // the earliest requested time among the due events
  bool off_grid = false;   // a recording request was passed, not landed on
};

class StepClock {
 public:
  // dt: the method's step (the scene's time.dt unless a caller sweeps it).
  StepClock(const Scene& scene, const Forcing& forcing, bool objects, double dt);
  // The events at t = 0 (before any step); call once, first.
  Event start();
  // The next segment; false when t_end has been reached.
  bool next(Segment& s);
  double dt() const { return dt_; }
  double eps() const { return eps_; }

 private:
  bool peek_physics(double& tp);  // the next physics event time, looking past recording ones
  Schedule schedule_;
  std::vector<Event> ahead_;      // events read from the schedule, not yet due
  double t_ = 0, dt_ = 0, eps_ = 0;
  bool started_ = false, ended_ = false;
};

// Whether two scene times are the same event (|a - b| <= 1e-9 max(1, t_end)).
bool same_time(const Scene& scene, double a, double b);

}  // namespace wavetank
