// Runs and least-squares fit of the image method (image_method.hpp).
#include "experiments/reflection/image_method.hpp"

#include <cmath>

#include "experiments/common/direct_run.hpp"
#include "experiments/common/experiment.hpp"

namespace wavetank::reflect {

namespace {

Scene strip_scene(const exp::Args& a, const Setup& s, int nx, const std::string& west, const std::string& east) {
  return exp::own_scene(a, "strip.toml",
                        {{"grid.nx", static_cast<long long>(nx)},
                         {"grid.ny", static_cast<long long>(s.ny)},
                         {"boundary.west", west},
                         {"boundary.east", east},
                         {"model.s", s.s},
                         {"model.gamma", s.gamma},
                         {"time.dt", s.dt},
                         {"time.t_end", s.t_end}});
}

// Runs `sc` from the pulse centred at node-column coordinate xc (y at ny/2),
// recording columns [i0, i0 + window).
Samples run_strip(const Setup& s, const Scene& sc, double xc, int i0) {
  Samples out;
  const long ns = static_cast<long>(std::floor(s.t_end / s.sample_dt + 1e-9));
  std::vector<double> times;
  for (long k = 1; k <= ns; ++k) times.push_back(k * s.sample_dt);
  exp::DirectRun run(sc, times);
  const int nx = sc.params.nx, ny = s.ny;
  const double yc = 0.5 * ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double dy = std::remainder(j - yc, static_cast<double>(ny));  // nearest periodic image
      const double dx = i - xc;
      const double r2 = s.plane ? dx * dx : dx * dx + dy * dy;
      const double g = s.amplitude * std::exp(-r2 / (2 * s.radius * s.radius));
      (s.velocity_kick ? run.vz(static_cast<std::size_t>(j) * nx + i) : run.uz(static_cast<std::size_t>(j) * nx + i)) = g;
    }
  run.start();
  std::vector<double> z;
  for (long k = 0; k <= ns; ++k) {
    if (k > 0 && !run.advance_to(k * s.sample_dt)) {
      out.status = "unstable";
      out.message = run.error();
      return out;
    }
    run.heights(z);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < s.window; ++i) out.z.push_back(z[static_cast<std::size_t>(j) * nx + i0 + i]);
  }
  return out;
}

const char* edge_name(EdgeKind e) { return to_string(e); }

}  // namespace

Samples run_walled(const exp::Args& a, const Setup& s, EdgeKind edge) {
  return run_strip(s, strip_scene(a, s, s.nx_w, edge_name(edge), "fixed"), s.x0, 0);
}

Samples run_free(const exp::Args& a, const Setup& s, bool mirrored, double mirror_plane) {
  const double x = mirrored ? 2 * mirror_plane - s.x0 : s.x0;
  return run_strip(s, strip_scene(a, s, s.nx_f, "periodic", "periodic"), s.off + x, s.off);
}

Fit fit_image(const Samples& w, const Samples& f, const Samples& m) {
  Fit fit;
  if (w.z.size() != f.z.size() || w.z.size() != m.z.size() || w.z.empty()) {
    fit.r = fit.residual = NAN;
    return fit;
  }
  double dm = 0, mm = 0, dd = 0;
  for (std::size_t q = 0; q < w.z.size(); ++q) {
    const double d = w.z[q] - f.z[q];
    dm += d * m.z[q];
    mm += m.z[q] * m.z[q];
    dd += d * d;
  }
  fit.r = mm > 0 ? dm / mm : NAN;
  fit.norm_d = std::sqrt(dd);
  fit.norm_m = std::sqrt(mm);
  double rr = 0;
  for (std::size_t q = 0; q < w.z.size(); ++q) {
    const double e = w.z[q] - f.z[q] - fit.r * m.z[q];
    rr += e * e;
  }
  fit.residual = dd > 0 ? std::sqrt(rr / dd) : NAN;
  return fit;
}

}  // namespace wavetank::reflect
