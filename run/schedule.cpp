#include "run/schedule.hpp"

#include <algorithm>
#include <cmath>

namespace wavetank {

bool same_time(const Scene& sc, double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, sc.time.t_end); }

namespace {
// k = 0..count on a grid of `step` up to T (times within 1e-9 of a step of T count).
double grid_count(double T, double step) { return std::floor(T / step + 1e-9); }
}  // namespace

Schedule::Schedule(const Scene& sc, const Forcing& forcing, bool objects) {
  t_end_ = sc.time.t_end;
  tol_ = 1e-9 * std::max(1.0, t_end_);
  const double sdt = sc.record.series_dt > 0 ? sc.record.series_dt : sc.time.dt;
  Source series;
  series.step = sdt;
  series.count = grid_count(t_end_, sdt);
  series.what = kSeries;
  sources_.push_back(series);
  auto listed = [&](std::vector<double> times, unsigned what) {
    std::sort(times.begin(), times.end());
    Source s;
    s.times = std::move(times);
    s.what = what;
    sources_.push_back(std::move(s));
  };
  listed(sc.record.snapshots, kSnapshot);
  std::vector<double> imp, sw;
  for (const auto& it : forcing.impulses) imp.push_back(it.spec.t);
  for (const auto& it : forcing.forces) {  // force windows start and end on event times
    sw.push_back(it.spec.t);
    sw.push_back(std::min(t_end_, it.spec.t + it.spec.duration));
  }
  listed(imp, kImpulse);
  listed(sw, kForceSwitch);
  if (objects) {
    Source c;
    c.step = sc.time.constraint_dt;
    c.count = grid_count(t_end_, c.step);
    c.what = kConstraint;
    sources_.push_back(c);
  }
  listed({t_end_}, kEnd);
}

bool Schedule::next(Event& e) {
  const Source* first = nullptr;
  for (const auto& s : sources_)
    if (!s.done() && (!first || s.peek() < first->peek())) first = &s;
  if (!first || first->peek() > t_end_ + tol_) return false;
  e = Event{first->peek(), 0u};
  for (auto& s : sources_)
    while (!s.done() && std::abs(s.peek() - e.t) <= tol_) {
      e.what |= s.what;
      s.pop();
    }
  return true;
}

StepClock::StepClock(const Scene& sc, const Forcing& forcing, bool objects, double dt)
    : schedule_(sc, forcing, objects), dt_(dt), eps_(1e-9 * dt) {}

Event StepClock::start() {
  started_ = true;
  Event e;
  if (schedule_.next(e)) {
    if (e.t <= schedule_.tol()) {
      if (e.what & kEnd) ended_ = true;
      return e;
    }
    ahead_.push_back(e);
  }
  return Event{};
}

bool StepClock::peek_physics(double& tp) {
  for (const auto& e : ahead_)
    if (e.what & kPhysicsEvents) {
      tp = e.t;
      return true;
    }
  for (Event e; schedule_.next(e);) {
    ahead_.push_back(e);
    if (e.what & kPhysicsEvents) {
      tp = e.t;
      return true;
    }
  }
  return false;
}

bool StepClock::next(Segment& s) {
  if (!started_) start();
  double tp = 0;
  if (ended_ || !peek_physics(tp)) return false;
  s = Segment{};
  // step k since the last landing ends at t_land_ + k dt (no accumulated
  // round-off); only physics events move the landing point
  auto at = [&](long k) { return k == 0 ? t_land_ : t_land_ + static_cast<double>(k) * dt_; };
  s.t0 = at(n_);
  auto take = [&](std::size_t n) {  // the first n events of ahead_ become due
    s.requested = ahead_.front().t;
    for (std::size_t q = 0; q < n; ++q) s.due.what |= ahead_[q].what;
    ahead_.erase(ahead_.begin(), ahead_.begin() + static_cast<std::ptrdiff_t>(n));
  };
  for (;;) {
    const double t = at(n_), t_next = at(n_ + 1);
    if (t_next > tp - eps_) {  // this step reaches the next physics event: land on it
      s.t_last = t;
      s.h_last = tp - t;
      s.t1 = s.t_record = tp;
      std::size_t n = 0;
      while (n < ahead_.size() && ahead_[n].t <= tp) ++n;
      s.off_grid = n > 1 && ahead_.front().t < tp - eps_;
      take(n);
      t_land_ = tp;
      n_ = 0;
      break;
    }
    // recording requests this step reaches or passes (all before tp)
    std::size_t n = 0;
    while (n < ahead_.size() && ahead_[n].t <= t_next + eps_) ++n;
    ++n_;
    if (n == 0) {
      ++s.full;
      continue;
    }
    // the step stays on its grid: recorded at its end, under the requested
    // time when it ends within eps of it
    s.t_last = t;
    s.h_last = dt_;
    s.t1 = t_next;
    const double last = ahead_[n - 1].t;
    s.t_record = std::abs(t_next - last) <= eps_ ? last : t_next;
    s.off_grid = ahead_.front().t < t_next - eps_;
    take(n);
    break;
  }
  if (s.due.what & kEnd) ended_ = true;
  return true;
}

}  // namespace wavetank
