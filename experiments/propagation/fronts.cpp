// propagation, one case: its scene, its run and its fronts (fronts.hpp).
#include "experiments/propagation/fronts.hpp"

#include <algorithm>
#include <cmath>

#include "experiments/propagation/front.hpp"
#include "reference/linear_reference.hpp"

namespace wavetank::propagation {

namespace {

double measure_of(const Sample& q, int measure) {
  if (measure == -2) return q.r_diag;
  if (measure == -1) return q.r_axis;
  if (measure < static_cast<int>(kOtherThresholds.size())) return q.r_axis_thr[measure];
  return q.r_crest;
}

// The crest along the axis ray: the node of largest |height|, refined by the
// parabola through it and its neighbours (NaN when the peak is the source node).
double crest_radius(const std::vector<double>& z, int n, int ic, double h) {
  int best = -1;
  double mx = 0;
  for (int q = 0; ic + q < n; ++q) {
    const double v = std::abs(z[static_cast<std::size_t>(ic) * n + ic + q]);
    if (v > mx) {
      mx = v;
      best = q;
    }
  }
  if (best <= 0) return NAN;
  if (ic + best + 1 >= n) return best * h;
  const double a = std::abs(z[static_cast<std::size_t>(ic) * n + ic + best - 1]), b = mx,
               c = std::abs(z[static_cast<std::size_t>(ic) * n + ic + best + 1]);
  const double den = a - 2 * b + c;
  return (best + (den < 0 ? 0.5 * (a - c) / den : 0.0)) * h;
}

// The front of one height field (the definition shared by simulation and reference).
Sample sample_of(double t, const std::vector<double>& z, const Setup& S, double h) {
  const int n = S.n, ic = (n - 1) / 2;
  const exp::Ray axis{1, 0, "axis"}, diag{1, 1, "diagonal"};
  double mx = 0;
  for (double v : z) mx = std::max(mx, std::abs(v));
  const double thr = S.threshold * mx;
  Sample q{t, exp::front_radius(z, n, n, ic, ic, axis, h, thr), exp::front_radius(z, n, n, ic, ic, diag, h, thr), mx};
  for (std::size_t k = 0; k < kOtherThresholds.size(); ++k)
    q.r_axis_thr[k] = exp::front_radius(z, n, n, ic, ic, axis, h, kOtherThresholds[k] * mx);
  q.r_crest = crest_radius(z, n, ic, h);
  q.min_z = *std::min_element(z.begin(), z.end());
  return q;
}

template <class T>
CaseResult run_case_in(const Scene& sc, const Setup& S, const Case& c) {
  CaseResult res;
  const int n = S.n;
  std::vector<double> z(static_cast<std::size_t>(n) * n);
  std::vector<std::vector<double>> all;
  res.run = exp::run_fields<T>(sc, S.sample_dt, c.t_max, [&](double t, const Model<T>& m, const T* x) {
    if (t == 0) return true;  // a velocity kick: heights are still zero
    m.heights(x, z.data());
    const Sample q = sample_of(t, z, S, sc.params.h);
    res.samples.push_back(q);
    if (c.snapshots) all.push_back(z);
    return !(q.r_axis >= S.r_stop || q.r_diag >= S.r_stop);
  });
  if (c.snapshots && !all.empty()) {  // four frames at 1/4 .. 4/4 of the run
    for (int f = 1; f <= 4; ++f) {
      const std::size_t k = std::min(all.size() - 1, (all.size() * f) / 4 - (f == 4 ? 1 : 0));
      res.frames.push_back(all[k]);
      res.frame_t.push_back(res.samples[k].t);
    }
  }
  res.axis = fit_front(res.samples, false, S);
  res.diag = fit_front(res.samples, true, S);
  return res;
}

}  // namespace

// The case's scene: front.toml with the case's grid, model, run length and kick.
Scene case_scene(const exp::Args& a, const Setup& S, const Case& c) {
  const double mid = 0.5 * (S.n - 1);
  return exp::own_scene(a, "front.toml",
                        {{"name", std::string(kName) + "_" + c.name},
                         {"grid.nx", static_cast<long long>(S.n)},
                         {"grid.ny", static_cast<long long>(S.n)},
                         {"grid.diagonals", c.diag},
                         {"model.s", c.s},
                         {"model.gamma", c.gamma},
                         {"model.inv_sqrt", c.inv_sqrt},
                         {"model.stretch", c.stretch},
                         {"model.precision", c.precision},
                         {"time.t_end", c.t_max},
                         {"disturbance.0.center", std::vector<double>{mid, mid}},
                         {"disturbance.0.radius", S.sigma},
                         {"disturbance.0.amplitude", c.amp}});
}

exp::LineFit fit_measure(const std::vector<Sample>& s, int measure, const Setup& S) {
  std::vector<double> t, r;
  for (const auto& q : s) {
    const double v = measure_of(q, measure);
    if (std::isfinite(v) && v >= S.r_lo && v <= S.r_stop) {
      t.push_back(q.t);
      r.push_back(v);
    }
  }
  return exp::fit_line(t, r);
}

exp::LineFit fit_front(const std::vector<Sample>& s, bool diagonal, const Setup& S) {
  return fit_measure(s, diagonal ? -2 : -1, S);
}

CaseResult run_case(const Scene& sc, const Setup& S, const Case& c) {
  return c.precision == "float" ? run_case_in<float>(sc, S, c) : run_case_in<double>(sc, S, c);
}

std::vector<Sample> reference_fronts(const Scene& sc, const Setup& S, const std::vector<Sample>& at) {
  LinearReference ref(sc, ReferenceKind::lattice);
  std::vector<double> z(static_cast<std::size_t>(S.n) * S.n), vz(z.size());
  std::vector<Sample> out;
  for (const auto& q : at) {
    ref.state_at(q.t, z.data(), vz.data());
    out.push_back(sample_of(q.t, z, S, sc.params.h));
  }
  return out;
}

}  // namespace wavetank::propagation
