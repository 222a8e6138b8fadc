// The references damp every mode at the rate the scene's model states in its
// registry row (ModelInfo::damping), and that rate is the one a run of the
// model decays at: for each model, a damped periodic scene, one Fourier mode's
// decay measured in the water reference and in an RK4 run of the model.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "integrators/registry.hpp"
#include "models/registry.hpp"
#include "reference/linear_reference.hpp"
#include "run/driver.hpp"
#include "tests/models/test_util.hpp"

namespace wavetank {
namespace {

// A periodic 32 x 8 tank (h = 1, depth 1, g = 1) with a Gaussian hump of
// amplitude 1e-3 at rest, recorded every time unit, stepped by RK4 at dt 0.1.
Scene damped_scene(const std::string& model_block) {
  return test::scene_from("[grid]\nnx = 32\nny = 8\nh = 1.0\n[model]\n" + model_block +
                          "\n[boundary]\nkind = \"periodic\"\n[water]\ng = 1.0\nsigma_over_rho = 0.0\n"
                          "[bathymetry]\nkind = \"flat\"\ndepth = 1.0\n"
                          "[time]\nintegrator = \"rk4\"\ndt = 0.1\nt_end = 64.0\n[record]\nseries_dt = 1.0\n"
                          "[[disturbance]]\nkind = \"position\"\ncenter = [10.0, 3.0]\nradius = 3.0\n"
                          "amplitude = 0.001\ncutoff = 12.0\n");
}

// The amplitude of the (1, 0) cosine mode cos(2 pi i / nx) in heights z: the
// periodic grid's Fourier modes are orthogonal, so this isolates one mode pair
// of equal omega, whose coefficient obeys c'' + g c' + omega^2 c = 0.
double mode_coefficient(const std::vector<double>& z, int nx, int ny) {
  double s = 0, n = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double phi = std::cos(2 * M_PI * i / nx);
      s += z[static_cast<std::size_t>(j) * nx + i] * phi;
      n += phi * phi;
    }
  return s / n;
}

// The damping rate of samples c_n = c(n tau) of a damped oscillator, without
// knowing its frequency: c_{n+1} = p c_n - q c_{n-1} holds exactly with
// q = exp(-g tau) (linear prediction, Prony's method); q by least squares.
double fitted_rate(const std::vector<double>& c, double tau) {
  double saa = 0, sab = 0, sbb = 0, sya = 0, syb = 0;
  for (std::size_t n = 1; n + 1 < c.size(); ++n) {
    const double a = c[n], b = -c[n - 1], y = c[n + 1];
    saa += a * a, sab += a * b, sbb += b * b, sya += y * a, syb += y * b;
  }
  const double q = (saa * syb - sab * sya) / (saa * sbb - sab * sab);
  return -std::log(q) / tau;
}

struct Decay {
  double stated, reference, run;
};

Decay measure(const Scene& sc) {
  const ModelInfo& row = require_model(sc);
  const int nx = sc.params.nx, ny = sc.params.ny;
  const std::size_t n = static_cast<std::size_t>(sc.params.nodes());
  WaterMapping wm;  // the scene in metres and seconds: the rate is per scene time unit either way
  wm.metres_per_h = sc.params.h;
  wm.seconds_per_unit = 1.0;
  wm.depth_m = sc.bathymetry.depth;
  wm.water = water_constants(sc);
  LinearReference ref(sc, ReferenceKind::water, wm);
  std::vector<double> z(n), vz(n), c_ref, c_run;
  auto model = make_model<double>(sc);
  auto integ = make_integrator<double>(sc.time.integrator);
  CallbackObserver<double> obs([&](const Sample<double>& s) {
    if (!(s.what & kSeries)) return true;
    EXPECT_NEAR(s.t, double(c_run.size()), 1e-9);  // samples one time unit apart
    s.model.heights(s.y, z.data());
    c_run.push_back(mode_coefficient(z, nx, ny));
    ref.state_at(s.t, z.data(), vz.data());
    c_ref.push_back(mode_coefficient(z, nx, ny));
    return true;
  });
  const RunReport rep = run_observed<double>(sc, *model, *integ, integrator_config(sc), &obs);
  EXPECT_EQ(rep.status, RunStatus::completed) << rep.message;
  EXPECT_GT(c_run.size(), 60u);
  EXPECT_GT(std::abs(c_run[0]), 1e-6);  // the hump does excite the mode
  return {row.damping(sc), fitted_rate(c_ref, 1.0), fitted_rate(c_run, 1.0)};
}

// The reference's fit is of a closed form: only round-off (1e-9 of a rate
// ~0.05 is far above it). The run differs from the linear mode by RK4's local
// error, (|lambda| dt)^5 / 120 per step at |lambda| dt <= 0.03 (below 1e-9
// relative over the 640 steps), and by the amplitude's nonlinearity, (A / h)^2
// ~ 1e-6 relative for the spring lattice; 1e-4 of the rate bounds both with
// room and is far below the gap between any two of the rates stated below.
void expect_decay(const Scene& sc, double rate) {
  const Decay d = measure(sc);
  std::printf("[damping] %s: stated %.6g, reference %.9g, run %.9g\n", sc.model.c_str(), d.stated, d.reference, d.run);
  EXPECT_DOUBLE_EQ(d.stated, rate) << sc.model;
  EXPECT_NEAR(d.reference, rate, 1e-9) << sc.model;
  EXPECT_NEAR(d.run, rate, 1e-4 * rate) << sc.model;
}

TEST(ModelDamping, SpringMassDecaysAtGammaOverM) {
  // m = 4: the rate gamma/m = 0.05 differs from the key's value 0.2
  const std::string lattice = "m = 4.0\nc = 7.0\ns = 0.8\ngamma = 0.2\n";
  expect_decay(damped_scene("kind = \"spring_mass\"\n" + lattice), 0.05);
  Scene h = damped_scene("kind = \"height\"\n" + lattice + "[[constraint]]\nkind = \"vertical\"\nshape = \"all\"");
  expect_decay(h, 0.05);
}

TEST(ModelDamping, WaveEquationDecaysAtGamma) {
  expect_decay(damped_scene("kind = \"wave_equation\"\ngamma = 0.04"), 0.04);
}

TEST(ModelDamping, IwaveDecaysAtAlpha) {
  // the exact spectral operator: the kernel's truncation changes omega, not the damping
  expect_decay(damped_scene("kind = \"iwave\"\noperator = \"spectral\"\nalpha = 0.03"), 0.03);
}

TEST(ModelDamping, ShallowWaterIsUndamped) {
  // no friction: the row states 0 and the reference keeps every mode's
  // amplitude; the run loses only the finite volumes' numerical dissipation
  const Scene sc = damped_scene("kind = \"shallow_water\"");
  const Decay d = measure(sc);
  std::printf("[damping] shallow_water: stated %.3g, reference %.3g, run %.3g (numerical)\n", d.stated, d.reference,
              d.run);
  EXPECT_EQ(d.stated, 0.0);
  EXPECT_NEAR(d.reference, 0.0, 1e-9);
  EXPECT_TRUE(require_model(sc).damping_key.empty());
}

// Every model states a rate and, where a key damps it, which key.
TEST(ModelDamping, EveryRowStatesItsRate) {
  for (const auto& row : model_registry()) {
    EXPECT_TRUE(static_cast<bool>(row.damping)) << row.name;
    if (!row.damping_key.empty()) {
      bool declared = false;  // one of the row's own [model] keys
      for (const auto& k : row.keys) declared = declared || "model." + k.name == row.damping_key;
      EXPECT_TRUE(declared) << row.name << ": " << row.damping_key;
    }
  }
}

}  // namespace
}  // namespace wavetank
