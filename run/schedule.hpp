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
// steps are exactly dt, on the grid t_land + k dt from the last physics
// landing, and a requested time is recorded at the end of the step that
// reaches or passes it (labelled with the requested time when the step ends
// within eps = 1e-9 dt of it); requests that end up at the same step give one
// series row and one snapshot frame.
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

// A stretch of a fixed-step run up to the next step end where something is
// due: `full` steps of dt from t0, then the last step of h_last from t_last
// reaching t1. h_last is dt unless the step lands on a physics event (then it
// ends exactly there). Step ends are t_land + k dt from the last landing.
struct Segment {
  double t0 = 0;
  long full = 0;
  double t_last = 0;
  double h_last = 0;
  double t1 = 0;           // the state's time after the segment
  double t_record = 0;     // the time recorded there: the requested time when t1 is within eps of it
  Event due;               // what is due at t1
  double requested = 0;    // the earliest requested time among the due events
  bool off_grid = false;   // a recording request between steps was passed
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
  double t_land_ = 0;             // the last physics landing
  long n_ = 0;                    // steps since
  double dt_ = 0, eps_ = 0;
  bool started_ = false, ended_ = false;
};

// Whether two scene times are the same event (|a - b| <= 1e-9 max(1, t_end)).
bool same_time(const Scene& scene, double a, double b);

}  // namespace wavetank
