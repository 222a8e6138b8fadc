// R(omega; ky) from a plane packet, and the s = 1 odd-mirror check
// (complex_reflection.hpp).
#include "experiments/reflection/complex_reflection.hpp"

#include <cmath>
#include <complex>

#include "experiments/common/direct_run.hpp"
#include "reference/dispersion.hpp"

namespace wavetank::reflect {

namespace {

using cd = std::complex<double>;

Scene strip(const exp::Args& a, const std::string& file, int nx, int ny, const std::string& west,
            const std::string& east, double s, double dt, double t_end) {
  return exp::own_scene(a, file,
                        {{"grid.nx", static_cast<long long>(nx)},
                         {"grid.ny", static_cast<long long>(ny)},
                         {"boundary.west", west},
                         {"boundary.east", east},
                         {"model.s", s},
                         {"model.gamma", 0.0},
                         {"time.dt", dt},
                         {"time.t_end", t_end}});
}

std::vector<double> sample_times(double sample_dt, double t_end) {
  std::vector<double> t;
  const long n = static_cast<long>(std::floor(t_end / sample_dt + 1e-9));
  for (long k = 1; k <= n; ++k) t.push_back(k * sample_dt);
  return t;
}

// Heights of columns [i0 + lo, i0 + hi] of every row at t = 0 and every
// sample: [sample][j][column]. init(xi, j, u, v) sets the state of node
// (column i0 + xi, row j), xi measured from the wall position.
template <class Init>
bool record(const Scene& sc, double sample_dt, int i0, int lo, int hi, Init init, std::vector<double>& out,
            std::string& err) {
  const auto times = sample_times(sample_dt, sc.time.t_end);
  exp::DirectRun run(sc, times);
  const int nx = sc.params.nx, ny = sc.params.ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t q = static_cast<std::size_t>(j) * nx + i;
      init(i - i0, j, run.uz(q), run.vz(q));
    }
  run.start();
  std::vector<double> z;
  for (std::size_t k = 0; k <= times.size(); ++k) {
    if (k > 0 && !run.advance_to(times[k - 1])) {
      err = run.error();
      return false;
    }
    run.heights(z);
    for (int j = 0; j < ny; ++j)
      for (int c = lo; c <= hi; ++c) out.push_back(z[static_cast<std::size_t>(j) * nx + i0 + c]);
  }
  return true;
}

// kx >= 0 with the scheme's frequency Omega(kx, ky) = target (bisection on
// the monotone branch below the band edge kx = pi); NaN when out of band.
double kx_of(const LatticeDispersion& L, double ky, double target, double dt) {
  auto scheme = [&](double kx) {
    const double w = L.omega(kx, ky), a = 0.5 * w * dt;
    return a < 1 ? 2 * std::asin(a) / dt : NAN;
  };
  double lo = 0, hi = M_PI;
  if (!(scheme(lo) <= target && scheme(hi) >= target)) return NAN;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (scheme(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// R(omega; ky) of one walled run against the shared free and mirrored runs.
PacketResult analyse(const PacketSetup& ps, const LatticeDispersion& L, double k0, int m,
                     const std::vector<double>& W, const std::vector<double>& F, const std::vector<double>& M) {
  PacketResult res;
  const double ky = 2 * M_PI * m / ps.ny;
  // y projection: [sample][probe]. The real packet cos(kx xi + ky y + omega t) holds
  // e^(i(ky y + omega t)) and its conjugate e^(-i(ky y + omega t)); the time transform below picks
  // e^(-i omega t), so the y projection picks e^(-i ky y): weight e^(+i ky y). Both D and M are then
  // outgoing ~ e^(i (kx xi - omega t)), the convention of R = +-exp(-2 i kx x_w).
  const int np = ps.probe_hi - ps.probe_lo + 1;
  const std::size_t ns = W.size() / (static_cast<std::size_t>(ps.ny) * np);
  std::vector<cd> D(ns * np), Mh(ns * np);
  for (std::size_t k = 0; k < ns; ++k)
    for (int j = 0; j < ps.ny; ++j) {
      const cd e = std::polar(1.0, ky * j);
      for (int c = 0; c < np; ++c) {
        const std::size_t q = (k * ps.ny + j) * np + c;
        D[k * np + c] += (W[q] - F[q]) * e;
        Mh[k * np + c] += M[q] * e;
      }
    }
  // time transforms at the scheme's frequencies of the carrier's band |k - k0| <= band_k / sigma
  const double dk = ps.band_k / ps.sigma;
  auto scheme_omega = [&](double k) {
    const double kk = std::max(k, 1e-9), kx = std::sqrt(std::max(0.0, kk * kk - ky * ky));
    return 2 * std::asin(std::min(1.0, 0.5 * L.omega(kx, ky) * ps.dt)) / ps.dt;
  };
  const double w_lo = scheme_omega(std::max(k0 - dk, ky)), w_hi = scheme_omega(k0 + dk);
  const int nw = 200;
  std::vector<ROmega> all;
  double peak = 0;
  for (int q = 0; q <= nw; ++q) {
    const double om = w_lo + (w_hi - w_lo) * q / nw;
    std::vector<cd> dh(np), mh(np);
    for (std::size_t k = 0; k < ns; ++k) {
      const cd e = std::polar(ps.sample_dt, om * k * ps.sample_dt);
      for (int c = 0; c < np; ++c) {
        dh[c] += D[k * np + c] * e;
        mh[c] += Mh[k * np + c] * e;
      }
    }
    cd num = 0;
    double den = 0, dd = 0;
    for (int c = 0; c < np; ++c) {
      num += dh[c] * std::conj(mh[c]);
      den += std::norm(mh[c]);
      dd += std::norm(dh[c]);
    }
    ROmega r;
    r.m = m;
    r.k0 = k0;
    r.omega = om;
    r.ky = ky;
    const cd R = den > 0 ? num / den : cd(NAN, NAN);
    double rr = 0;
    for (int c = 0; c < np; ++c) rr += std::norm(dh[c] - R * mh[c]);
    r.residual = dd > 0 ? std::sqrt(rr / dd) : NAN;
    r.re = R.real();
    r.im = R.imag();
    r.abs = std::abs(R);
    r.phase = std::arg(R);
    r.weight = std::sqrt(den / np);
    peak = std::max(peak, r.weight);
    all.push_back(r);
  }
  for (auto& r : all) {
    r.weight /= peak;
    if (r.weight < ps.band) continue;
    r.kx = kx_of(L, ky, r.omega, ps.dt);
    if (!std::isfinite(r.kx) || r.kx <= 0) continue;
    r.k = std::hypot(r.kx, ky);
    r.theta_deg = std::atan2(ky, r.kx) * 180 / M_PI;
    // R = +-exp(-2 i kx x_w): the branch nearest the edge nodes, even or odd
    const double xe = std::remainder(-r.phase, 2 * M_PI) / (2 * r.kx);
    const double xo = std::remainder(-(r.phase - M_PI), 2 * M_PI) / (2 * r.kx);
    const bool even = std::abs(xe) <= std::abs(xo);
    r.wall_position = even ? xe : xo;
    r.mirror = even ? "even" : "odd";
    res.rows.push_back(r);
  }
  return res;
}

}  // namespace

std::vector<PacketResult> complex_reflection(const exp::Args& a, const PacketSetup& ps,
                                             const std::vector<EdgeKind>& edges, double k0, int m) {
  std::vector<PacketResult> out;
  auto refuse = [&](const std::string& status, const std::string& msg, double t_end) {
    for (EdgeKind e : edges) {
      PacketResult r;
      r.edge = e;
      r.status = status;
      r.message = msg;
      r.t_end = t_end;
      out.push_back(r);
    }
    return out;
  };
  const double ky = 2 * M_PI * m / ps.ny;
  if (ky >= k0) return refuse("refused", "ky >= k0: no propagating incident wave", NAN);
  const double kx0 = std::sqrt(k0 * k0 - ky * ky);
  const Scene probe = strip(a, "strip.toml", ps.nx_w, ps.ny, "fixed", "fixed", ps.s, ps.dt, 1.0);
  const LatticeDispersion L = lattice_dispersion(probe.params);
  const double w0 = L.omega(kx0, ky);
  double vgx = 0, vgy = 0;
  L.group_velocity(kx0, ky, vgx, vgy);
  // the slowest part of the band that enters the table (kx0 - band_k / sigma) sets the length
  double vlo = vgx, vy_lo = 0;
  L.group_velocity(std::max(kx0 - ps.band_k / ps.sigma, 0.5 * kx0), ky, vlo, vy_lo);
  const double t_need = (ps.x0 + ps.probe_hi + 8 * ps.sigma) / std::min(vgx, vlo);
  if (!(t_need <= ps.t_max))
    return refuse("refused", "the packet would need t = " + exp::fmt(t_need) + " > t_max = " + exp::fmt(ps.t_max) +
                                 " to pass the probes (x group speed " + exp::fmt(vgx) + ")", t_need);
  const double t_end = ps.sample_dt * std::ceil(t_need / ps.sample_dt);
  // a left-moving packet cos(kx xi + ky y + omega t) g(xi - x0), or its mirror xi -> -xi
  auto packet = [&](bool mirrored) {
    return [&, mirrored](int xi_i, int j, double& u, double& v) {
      const double xi = mirrored ? -xi_i : xi_i;
      const double g = ps.amplitude * std::exp(-std::pow(xi - ps.x0, 2) / (2 * ps.sigma * ps.sigma));
      const double ph = kx0 * xi + ky * j;
      u = g * std::cos(ph);
      v = -w0 * g * std::sin(ph);
    };
  };
  const Scene f_sc = strip(a, "strip.toml", ps.nx_f, ps.ny, "periodic", "periodic", ps.s, ps.dt, t_end);
  std::vector<double> F, M;
  std::string err;
  const int off = ps.nx_f / 2;
  if (!record(f_sc, ps.sample_dt, off, ps.probe_lo, ps.probe_hi, packet(false), F, err) ||
      !record(f_sc, ps.sample_dt, off, ps.probe_lo, ps.probe_hi, packet(true), M, err))
    return refuse("unstable", err, t_end);
  for (EdgeKind e : edges) {
    const Scene w_sc = strip(a, "strip.toml", ps.nx_w, ps.ny, to_string(e), "fixed", ps.s, ps.dt, t_end);
    std::vector<double> W;
    PacketResult r;
    if (!record(w_sc, ps.sample_dt, 0, ps.probe_lo, ps.probe_hi, packet(false), W, err)) {
      r.status = "unstable";
      r.message = err;
    } else {
      r = analyse(ps, L, k0, m, W, F, M);
    }
    r.edge = e;
    r.t_end = t_end;
    out.push_back(r);
  }
  return out;
}

OddMirror odd_mirror_s1(const exp::Args& a, double amplitude) {
  OddMirror out;
  out.amplitude = amplitude;
  const int ny = 64, nx_w = 64, nx_f = 128, off = 64, window = 32;
  const double x0 = 8, sigma = 2, dt = 0.4, t_end = 60, sdt = 2.0;
  const Scene w_sc = strip(a, "strip_height.toml", nx_w, ny, "fixed", "fixed", 1.0, dt, t_end);
  const Scene f_sc = strip(a, "strip_height.toml", nx_f, ny, "periodic", "periodic", 1.0, dt, t_end);
  // a Gaussian velocity kick (the paper's Fig. 4 disturbance) of sign `sign` at xi = xc, row ny/2
  auto kicks = [&](std::vector<std::pair<double, double>> src) {
    return [src, sigma, ny](int xi, int j, double& u, double& v) {
      u = 0;
      v = 0;
      for (const auto& [xc, amp] : src) {
        const double dy = j - 0.5 * ny, dx = xi - xc;
        v += amp * std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma));
      }
    };
  };
  std::vector<double> W, P, F, M;
  std::string err;
  // the walled run starts from the odd pair restricted to xi >= 0 (the kick's tail across the wall
  // cancels there exactly), so W and P start equal on the walled side
  if (!record(w_sc, sdt, 0, 0, window - 1, kicks({{x0, amplitude}, {-x0, -amplitude}}), W, err) ||
      !record(f_sc, sdt, off, 0, window - 1, kicks({{x0, amplitude}, {-x0, -amplitude}}), P, err) ||
      !record(f_sc, sdt, off, 0, window - 1, kicks({{x0, amplitude}}), F, err) ||
      !record(f_sc, sdt, off, 0, window - 1, kicks({{-x0, amplitude}}), M, err)) {
    out.status = "unstable";
    out.message = err;
    return out;
  }
  double wmax = 0, dev = 0, rs = 0, ds = 0;
  for (std::size_t q = 0; q < W.size(); ++q) {
    wmax = std::max(wmax, std::abs(W[q]));
    dev = std::max(dev, std::abs(W[q] - P[q]));
    rs += std::pow(W[q] - (F[q] - M[q]), 2);
    ds += std::pow(W[q] - F[q], 2);
  }
  out.mirror_dev = wmax > 0 ? dev / wmax : NAN;
  out.superposition_residual = ds > 0 ? std::sqrt(rs / ds) : NAN;
  return out;
}

}  // namespace wavetank::reflect
