#include "run/driver.hpp"

#include "io/progress.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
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
  c.options = scene.integrator_options;
  return c;
}

namespace {

// The automatic bound (run/driver.hpp, namespace detector): the energy of
// MOTION (total minus the rest state's, which is the stored pre-tension
// energy when s < 1) may not exceed kGrowth times its value right after the
// disturbances. For a method with a modified energy (run/modified_energy.hpp)
// the bound is on THAT: the plain energy of a stable mode at theta = omega dt
// swings up to 1 / (1 - theta / 2) times it (docs/theory.md), unboundedly near
// the stability limit, while the modified energy stays put.
constexpr double kGrowth = detector::kGrowth;
// ... and the plain motion energy of such a method may not exceed
// kLinearGrowth times the modified one's reference: undamped, past the limit
// the modified energy is indefinite and the growing mode keeps it constant,
// so only the plain energy sees a linear instability. A stable linear run
// keeps E <= E~ / (1 - theta_max / 2), so it cannot reach 1e6 E~ unless dt
// lies within 2e-6 of the limit (theta_max > 2 (1 - 1e-6)). With damping the
// growing mode's modified energy is positive and grows with it, so the bound
// on E~ trips first (docs/theory.md s.4, reference/detector_lag.hpp).
constexpr double kLinearGrowth = detector::kPlainGrowth;
// A run driven from rest by wave makers alone has no motion energy after the
// disturbances to measure growth against: its scale is the wave makers'
// amplitude A. Heights that moved more than this many times A from where
// they started are unstable: the energy equivalent of kLinearGrowth
// (energy ~ amplitude^2), far past a linear tank's bounded response (at a
// resonance it grows only linearly in time); a growing mode gets there.
constexpr double kDrivenGrowth = 1e3;

template <class T>
bool all_finite(const T* y, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(y[i])) return false;
  return true;
}

bool is_finite_double(double v) { return std::isfinite(v); }

// a time as the other messages print it (ostream's default format)
std::string fmt_time(double t) {
  std::ostringstream s;
  s << t;
  return s.str();
}

}  // namespace

template <class T>
Driver<T>::Driver(const Scene& scene, const Model<T>& model, Integrator<T>& integ, Observer<T>* obs)
    : Driver(scene, model, integ, integrator_config(scene), obs) {}

template <class T>
Driver<T>::Driver(const Scene& scene, const Model<T>& model, Integrator<T>& integ, const IntegratorConfig& cfg,
                  Observer<T>* obs)
    : scene_(scene), model_(model), integ_(integ), obs_(obs), cfg_(cfg), y_(model.state_size(), T(0)) {
  tol_ = 1e-9 * std::max(1.0, scene.time.t_end);
  applied_.assign(model.forcing().impulses.size(), false);
  auto_bound_ = model.forcing().forces.empty();
  // fixed-step symplectic splits only: the form belongs to the step dt
  if (!integ.adaptive()) modified_ = ModifiedEnergy<T>(model, modified_energy_form(integ.name()), cfg.dt);
  {
    const AlignedVector<T> zero(model.state_size(), T(0));
    e_rest_ = model.energy(zero.data()).potential;
    if (modified_.available()) em_rest_ = modified_(zero.data(), e_rest_);
  }
  for (const auto& w : model.wavemakers()) driven_amplitude_ = std::max(driven_amplitude_, w.spec().amplitude);
  if (integ.adaptive()) {
    sched_ = std::make_unique<Schedule>(scene, model.forcing(), model.has_objects());
    rep_.recording = "the method stops at every output time";
  } else {
    clock_ = std::make_unique<StepClock>(scene, model.forcing(), model.has_objects(), cfg.dt);
    rep_.recording = "at step ends: an output time between two steps is recorded at the end of the step that passes it";
  }
}

template <class T>
void Driver<T>::fail(RunStatus st, const std::string& msg, double t) {
  rep_.status = st;
  rep_.message = msg;
  rep_.t_stop = t;
  finished_ = true;
}

template <class T>
bool Driver<T>::check_outcome(const Outcome& o) {
  if (o.ok()) return true;
  std::ostringstream m;
  if (o.status == OutcomeStatus::non_finite) {
    m << "unstable at step " << integ_.stats().steps << ", t = " << integ_.time() << " (" << o.message << ")";
    fail(RunStatus::unstable, m.str(), integ_.time());
  } else {
    m << "integrator failed at step " << integ_.stats().steps << ", t = " << integ_.time() << ": "
      << to_string(o.status) << ": " << o.message;
    fail(RunStatus::failed, m.str(), integ_.time());
  }
  return false;
}

template <class T>
bool Driver<T>::driven_heights_ok(const T* y, long step, double t) {
  if (z_start_.empty()) return true;  // no start() yet: nothing to compare with
  double moved = 0;
  model_.heights(y, z_now_.data());
  for (std::size_t k = 0; k < z_now_.size(); ++k) moved = std::max(moved, std::abs(z_now_[k] - z_start_[k]));
  if (moved <= kDrivenGrowth * driven_amplitude_) return true;
  std::ostringstream m;
  m << "unstable at step " << step << ", t = " << t << " (a height moved " << moved << " > " << kDrivenGrowth
    << " x the wave makers' amplitude " << driven_amplitude_ << " in a run driven from rest)";
  fail(RunStatus::unstable, m.str(), t);
  return false;
}

template <class T>
void Driver<T>::start() {
  t_start_ = std::chrono::steady_clock::now();
  started_ = true;
  model_.project(0.0, y_.data());
  integ_.init(model_, y_.data(), 0.0, cfg_);
  // a caller's initial state (a lattice mode written before start()) is the
  // first disturbance: its motion energy is the growth bound's first reference
  {
    const double e0 = model_.energy(y_.data()).total();
    if (std::isfinite(e0)) e_ref_ = std::max(0.0, e0 - e_rest_);
    if (modified_.available()) {
      const double em0 = modified_(y_.data(), e0);
      if (std::isfinite(em0)) em_ref_ = std::max(0.0, em0 - em_rest_);
    }
  }
  if (driven_amplitude_ > 0) {
    z_start_.resize(model_.nodes());
    z_now_.resize(model_.nodes());
    model_.heights(y_.data(), z_start_.data());
  }
  Event e0;
  if (clock_) {
    e0 = clock_->start();
  } else if (sched_->next(e0) && e0.t > tol_) {
    pending_ev_ = e0;
    have_pending_ = true;
    e0 = Event{};
  }
  if (e0.what) process_event(e0.t, e0.what, e0.t, e0.t);
}

template <class T>
bool Driver<T>::process_event(double t, unsigned what, double requested, double label) {
  t_ = t;
  const std::size_t n = y_.size();
  T* y = y_.data();
  bool changed = false;
  if (what & kImpulse) {
    for (std::size_t q = 0; q < applied_.size(); ++q) {
      if (applied_[q] || std::abs(model_.forcing().impulses[q].spec.t - t) > tol_) continue;
      model_.apply_impulse(q, y);
      applied_[q] = true;
      changed = true;
    }
  }
  // the state changed, a moving constraint is due, or the forcing switched:
  // constraints re-imposed, the method restarted (multistep history and
  // cached derivatives are stale)
  if (changed || (what & kForceSwitch) || (model_.has_objects() && (what & kConstraint))) {
    model_.project(t, y);
    integ_.reset(t);
  }
  const long step = integ_.stats().steps;
  if (!all_finite(y, n)) {
    std::ostringstream m;
    m << "unstable at step " << step << ", t = " << t << " (non-finite state)";
    fail(RunStatus::unstable, m.str(), t);
    return false;
  }
  const Energy en = model_.energy(y);
  // a finite state whose energy or momenta overflow is as unstable: nothing
  // non-finite reaches the series (its plots) or meta.json
  const Momentum mom = model_.momentum(y);
  if (!std::isfinite(en.total()) || !std::all_of(mom.linear.begin(), mom.linear.end(), is_finite_double) ||
      !std::all_of(mom.angular.begin(), mom.angular.end(), is_finite_double)) {
    std::ostringstream m;
    m << "unstable at step " << step << ", t = " << t << " (the energy or momentum overflowed)";
    fail(RunStatus::unstable, m.str(), t);
    return false;
  }
  const double em = modified_.available() ? modified_(y, en.total()) : NAN;
  // the reference: the motion energy right after the disturbances (or of the
  // caller's initial state, start())
  if (changed) {
    e_ref_ = std::max(e_ref_, en.total() - e_rest_);
    if (modified_.available()) em_ref_ = std::max(em_ref_, em - em_rest_);
  }
  if (!std::isfinite(em) && modified_.available()) {
    std::ostringstream m;
    m << "unstable at step " << step << ", t = " << t << " (the modified energy overflowed)";
    fail(RunStatus::unstable, m.str(), t);
    return false;
  }
  if (scene_.time.energy_bound > 0 && en.total() > scene_.time.energy_bound) {
    std::ostringstream m;
    m << "unstable at step " << step << ", t = " << t << " (energy " << en.total() << " > bound "
      << scene_.time.energy_bound << ")";
    fail(RunStatus::unstable, m.str(), t);
    return false;
  }
  if (auto_bound_ && modified_.available() && em_ref_ > 0) {
    std::ostringstream m;
    if (em - em_rest_ > kGrowth * em_ref_)
      m << "modified energy " << em << " > " << kGrowth << " x the modified motion energy " << em_ref_
        << " after the disturbances, above its rest value " << em_rest_;
    else if (en.total() - e_rest_ > kLinearGrowth * em_ref_)
      m << "energy " << en.total() << " > " << kLinearGrowth << " x the modified motion energy " << em_ref_
        << " after the disturbances, above the rest energy " << e_rest_ << ": a mode past the stability limit";
    if (!m.str().empty()) {
      fail(RunStatus::unstable, "unstable at step " + std::to_string(step) + ", t = " + fmt_time(t) + " (" + m.str() + ")",
           t);
      return false;
    }
  } else if (auto_bound_ && e_ref_ > 0 && en.total() - e_rest_ > kGrowth * e_ref_) {
    std::ostringstream m;
    m << "unstable at step " << step << ", t = " << t << " (energy " << en.total() << " > " << kGrowth
      << " x the motion energy " << e_ref_ << " after the disturbances, above the rest energy " << e_rest_ << ")";
    fail(RunStatus::unstable, m.str(), t);
    return false;
  } else if (auto_bound_ && e_ref_ <= 0 && driven_amplitude_ > 0 && !driven_heights_ok(y, step, t)) {
    return false;
  }
  rep_.t_stop = t;
  if (obs_ && (what & (kRecordEvents | kEnd))) {
    const Sample<T> s{label, requested, step, what, model_, y, en, em};
    if (!obs_->observe(s)) {
      rep_.stopped_early = true;
      finished_ = true;
      return false;
    }
  }
  if (what & kEnd) finished_ = true;
  return true;
}

template <class T>
bool Driver<T>::fixed_segment(const Segment& s) {
  using clock = std::chrono::steady_clock;
  auto timed = [&](double t, double h, long k) {
    const auto a = clock::now();
    const Outcome o = integ_.steps(t, h, k);
    step_s_ += std::chrono::duration<double>(clock::now() - a).count();
    return o;
  };
  const long left = cfg_.max_steps - integ_.stats().steps;
  if (s.full + 1 > left) {  // the step limit falls inside this segment
    if (left > 0 && !check_outcome(timed(s.t0, cfg_.dt, left))) return false;
    const std::string msg = "step limit of " + std::to_string(cfg_.max_steps) + " reached at t = " +
                            std::to_string(integ_.time());
    return check_outcome({OutcomeStatus::step_limit, msg});
  }
  if (s.full > 0 && !check_outcome(timed(s.t0, cfg_.dt, s.full))) return false;
  if (!check_outcome(timed(s.t_last, s.h_last, 1))) return false;
  if (s.off_grid) ++rep_.off_grid_records;
  return process_event(s.t1, s.due.what, s.requested, s.t_record);
}

template <class T>
bool Driver<T>::adaptive_event(const Event& e) {
  if (e.t > integ_.time()) {
    const auto a = std::chrono::steady_clock::now();
    const Outcome o = integ_.advance_to(e.t);
    step_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
    if (!check_outcome(o)) return false;
  }
  return process_event(e.t, e.what, e.t, e.t);
}

template <class T>
bool Driver<T>::advance_until(double t) {
  if (!started_) start();
  while (!finished_) {
    if (!have_pending_) {
      const bool more = clock_ ? clock_->next(pending_seg_) : sched_->next(pending_ev_);
      if (!more) {
        finished_ = true;
        break;
      }
      have_pending_ = true;
    }
    // a fixed-step segment is taken when its first requested time is due: the
    // state then sits at the end of the step that reaches (or passes) it
    const double te = clock_ ? pending_seg_.requested : pending_ev_.t;
    if (te > t + tol_) break;
    have_pending_ = false;
    if (clock_) fixed_segment(pending_seg_);
    else adaptive_event(pending_ev_);
    // progress on a terminal, and where a run notices SIGINT/SIGTERM (io/progress.hpp)
    io::run_progress(this, {t_, scene_.time.t_end, integ_.stats().steps, finished_});
  }
  if (finished_) io::run_progress(this, {t_, scene_.time.t_end, integ_.stats().steps, true});
  return !finished_;
}

template <class T>
const RunReport& Driver<T>::run() {
  advance_until(std::numeric_limits<double>::infinity());
  return report();
}

template <class T>
void Driver<T>::state_changed() {
  model_.project(t_, y_.data());
  integ_.reset(t_);
}

template <class T>
const RunReport& Driver<T>::report() {
  rep_.steps = integ_.stats().steps;
  rep_.stats = integ_.stats();
  rep_.wall_step_s = step_s_;
  rep_.energy_reference = e_ref_;
  rep_.wall_total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start_).count();
  return rep_;
}

template <class T>
RunReport run_observed(const Scene& scene, const Model<T>& model, Integrator<T>& integ, const IntegratorConfig& cfg,
                       Observer<T>* observer, AlignedVector<T>* final_state) {
  Driver<T> d(scene, model, integ, cfg, observer);
  const RunReport rep = d.run();
  if (final_state) *final_state = std::move(d.state_vector());
  return rep;
}

template <class T>
RunReport run_scene(const Scene& scene, const Model<T>& model, Integrator<T>& integ, const IntegratorConfig& cfg,
                    ResultSink* sink, AlignedVector<T>* final_state) {
  std::optional<ResultRecorder<T>> rec;
  if (sink) rec.emplace(scene, model, *sink);
  return run_observed<T>(scene, model, integ, cfg, rec ? &*rec : nullptr, final_state);
}

template class Driver<float>;
template class Driver<double>;
template RunReport run_scene<float>(const Scene&, const Model<float>&, Integrator<float>&, const IntegratorConfig&,
                                    ResultSink*, AlignedVector<float>*);
template RunReport run_scene<double>(const Scene&, const Model<double>&, Integrator<double>&,
                                     const IntegratorConfig&, ResultSink*, AlignedVector<double>*);
template RunReport run_observed<float>(const Scene&, const Model<float>&, Integrator<float>&, const IntegratorConfig&,
                                       Observer<float>*, AlignedVector<float>*);
template RunReport run_observed<double>(const Scene&, const Model<double>&, Integrator<double>&,
                                        const IntegratorConfig&, Observer<double>*, AlignedVector<double>*);

}  // namespace wavetank
