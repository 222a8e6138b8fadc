#include "reference/compare.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace wavetank {

namespace {

std::vector<double> radial_profile(const double* z, int nx, int ny, double h, double cx, double cy, int bins) {
  std::vector<double> sum(bins, 0.0), cnt(bins, 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int b = static_cast<int>(std::hypot(i * h - cx, j * h - cy) / h + 0.5);
      if (b >= bins) continue;
      sum[b] += z[static_cast<std::size_t>(j) * nx + i];
      cnt[b] += 1;
    }
  for (int b = 0; b < bins; ++b) sum[b] = cnt[b] > 0 ? sum[b] / cnt[b] : 0.0;
  return sum;
}

// Shift s (in bins) maximising sum_r pa(r) pb(r - s): how far A lies outside B.
double best_shift(const std::vector<double>& pa, const std::vector<double>& pb) {
  const int n = static_cast<int>(pa.size()), L = std::max(1, n / 4);
  std::vector<double> cc(2 * L + 1);
  double nb = 0;
  for (double e : pb) nb += e * e;
  if (nb == 0) return std::numeric_limits<double>::quiet_NaN();
  for (int s = -L; s <= L; ++s) {
    double c = 0;
    for (int r = 0; r < n; ++r)
      if (r - s >= 0 && r - s < n) c += pa[r] * pb[r - s];
    cc[s + L] = c;
  }
  int best = 0;
  for (int k = 1; k < 2 * L + 1; ++k)
    if (cc[k] > cc[best]) best = k;
  double frac = 0;
  if (best > 0 && best < 2 * L) {
    const double a = cc[best - 1], b = cc[best], c = cc[best + 1];
    const double den = a - 2 * b + c;
    if (den < 0) frac = 0.5 * (a - c) / den;
  }
  return best - L + frac;
}

// The damping rate a result's heights carry, when it says: a reference
// states the rate it applied (meta reference.damping_rate), a run the rate
// its model's registry row states (meta damping.rate, with the key that sets
// it); anything else (NaN: a result written before either) is not checked.
double damping_rate(const ResultData& r, std::string* what, std::string* key) {
  const auto& m = r.meta;
  const bool is_ref = m.contains("reference") && m["reference"].is_object();
  const nlohmann::json* d = is_ref ? &m["reference"] : m.contains("damping") ? &m["damping"] : nullptr;
  const char* field = is_ref ? "damping_rate" : "rate";
  if (!d || !d->is_object() || !d->contains(field) || !(*d)[field].is_number()) return NAN;
  *key = d->value(is_ref ? "damping_key" : "key", std::string());
  *what = is_ref ? "the " + d->value("reference", std::string("?")) + " reference " + r.dir
                 : r.dir + " (model " + m.value("model", std::string("?")) + ")";
  return (*d)[field].get<double>();
}

// Like with like: a reference compared with a run damped at another rate
// would report the damping as error (docs/theory.md s.6).
void check_damping(const ResultData& a, const ResultData& b) {
  std::string wa, wb, ka, kb;
  const double ra = damping_rate(a, &wa, &ka), rb = damping_rate(b, &wb, &kb);
  const bool ref_a = a.meta.contains("reference"), ref_b = b.meta.contains("reference");
  if (!(ref_a || ref_b) || !std::isfinite(ra) || !std::isfinite(rb)) return;
  if (std::abs(ra - rb) <= 1e-12 * std::max(std::abs(ra), std::abs(rb))) return;
  // the key that sets the rate: the run's model's (a reference states its scene's model's)
  std::string key = !ref_a && !ka.empty() ? ka : !ref_b && !kb.empty() ? kb : !ka.empty() ? ka : kb;
  if (key.empty()) key = "model.kind";  // neither model has a damping key: they are different models
  throw CompareError(key + ": " + wa + " is damped at the rate " + std::to_string(ra) + " but " + wb + " at " +
                     std::to_string(rb) + "; the difference would count the damping as error. Compare like with "
                     "like: write the reference from the same scene (the references damp every mode at the rate "
                     "the scene's model states), or set " + key + " equal in both");
}

}  // namespace

std::vector<SnapshotError> compare_results(const ResultData& a, const ResultData& b) {
  check_damping(a, b);
  if (a.nx != b.nx || a.ny != b.ny)
    throw CompareError("grids differ: " + a.dir + " is " + std::to_string(a.nx) + "x" + std::to_string(a.ny) + ", " +
                       b.dir + " is " + std::to_string(b.nx) + "x" + std::to_string(b.ny));
  if (a.times.size() != b.times.size())
    throw CompareError("snapshot counts differ: " + std::to_string(a.times.size()) + " in " + a.dir + ", " +
                       std::to_string(b.times.size()) + " in " + b.dir);
  for (std::size_t k = 0; k < a.times.size(); ++k)
    if (std::abs(a.times[k] - b.times[k]) > 1e-9 * std::max(1.0, std::abs(b.times[k]))) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "snapshot %zu is at t = %.17g in %s but t = %.17g in %s", k, a.times[k],
                    a.dir.c_str(), b.times[k], b.dir.c_str());
      throw CompareError(buf);
    }
  double h = 1, cx = NAN, cy = NAN;
  for (const auto* r : {&b, &a}) {
    const auto& sc = r->meta.contains("scene") ? r->meta["scene"] : nlohmann::json();
    if (sc.contains("grid")) h = sc["grid"].value("h", 1.0);
    if (sc.contains("disturbance") && !sc["disturbance"].empty()) {
      cx = sc["disturbance"][0]["center"][0].get<double>();
      cy = sc["disturbance"][0]["center"][1].get<double>();
    }
  }
  const std::size_t n = static_cast<std::size_t>(a.nx) * a.ny;
  const int bins = static_cast<int>(std::hypot(a.nx, a.ny)) + 1;
  std::vector<SnapshotError> out;
  for (std::size_t k = 0; k < a.times.size(); ++k) {
    const double* za = a.heights.data() + k * n;
    const double* zb = b.heights.data() + k * n;
    SnapshotError e;
    e.index = k;
    e.t = b.times[k];
    double s2 = 0, b2 = 0;
    for (std::size_t q = 0; q < n; ++q) {
      const double d = za[q] - zb[q];
      e.err_max = std::max(e.err_max, std::abs(d));
      s2 += d * d;
      b2 += zb[q] * zb[q];
    }
    e.err_l2 = std::sqrt(s2 / n);
    e.rel_l2 = b2 > 0 ? std::sqrt(s2 / b2) : (s2 > 0 ? INFINITY : 0.0);
    e.radial_shift = std::numeric_limits<double>::quiet_NaN();
    if (std::isfinite(cx)) {
      const auto pa = radial_profile(za, a.nx, a.ny, h, cx, cy, bins);
      const auto pb = radial_profile(zb, b.nx, b.ny, h, cx, cy, bins);
      e.radial_shift = best_shift(pa, pb) * h;
    }
    out.push_back(e);
  }
  return out;
}

std::string compare_csv(const std::vector<SnapshotError>& rows) {
  std::string s = "index,t,err_max,err_l2,rel_l2,radial_shift\n";
  char buf[256];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%zu,%.17g,%.6e,%.6e,%.6e,%.6e\n", r.index, r.t, r.err_max, r.err_l2, r.rel_l2,
                  r.radial_shift);
    s += buf;
  }
  return s;
}

}  // namespace wavetank
