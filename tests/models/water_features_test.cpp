// The water models' shared scene features (models/water.hpp): bathymetry
// fields, the absorbing edges' sponge, wave makers; and their refusals by
// models that lack them.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/registry.hpp"
#include "io/scene_io.hpp"
#include "models/water.hpp"
#include "run/driver.hpp"

namespace wavetank {
namespace {

std::string refused_key(const std::string& toml) {
  try {
    parse_scene(toml, "t.toml");
  } catch (const SceneError& e) {
    return e.key();
  }
  return "<accepted>";
}

TEST(WaterFeatures, DepthFields) {
  Scene sc = parse_scene("[grid]\nnx = 11\nny = 3\n", "t.toml");
  sc.bathymetry.kind = BathymetryKind::slope;
  sc.bathymetry.depth = 1.0;
  sc.bathymetry.shallow = -0.2;
  sc.bathymetry.x_start = 2.0;
  sc.bathymetry.x_end = 8.0;
  auto d = depth_field(sc);
  EXPECT_DOUBLE_EQ(d[0], 1.0);
  EXPECT_DOUBLE_EQ(d[2], 1.0);
  EXPECT_DOUBLE_EQ(d[5], 1.0 + 0.5 * (-0.2 - 1.0));  // halfway down the slope
  EXPECT_DOUBLE_EQ(d[10], -0.2);                      // dry land at the end
  sc.bathymetry.kind = BathymetryKind::bar;
  sc.bathymetry.center = 5.0;
  sc.bathymetry.width = 2.0;
  d = depth_field(sc);
  EXPECT_DOUBLE_EQ(d[5], -0.2);  // the crest
  EXPECT_DOUBLE_EQ(d[0], 1.0);
  EXPECT_DOUBLE_EQ(d[4], 1.0 + (-0.2 - 1.0) * 0.5 * (1 + std::cos(M_PI * 0.5)));
}

TEST(WaterFeatures, SpongeDampsOnlyInsideItsLayer) {
  const Scene sc = parse_scene("[grid]\nnx = 41\nny = 41\n[boundary]\nkind = \"vertical\"\nwest = \"absorbing\"\n"
                               "sponge_width = 10.0\nsponge_rate = 2.0\n",
                               "t.toml");
  const auto r = sponge_rate_field(sc);
  ASSERT_EQ(r.size(), 41u * 41u);
  EXPECT_DOUBLE_EQ(r[20 * 41 + 0], 2.0);       // at the wall: the full rate
  EXPECT_DOUBLE_EQ(r[20 * 41 + 10], 0.0);      // at the layer's edge: none
  EXPECT_DOUBLE_EQ(r[20 * 41 + 5], 2.0 * 0.25);  // (1 - 5/10)^2
  EXPECT_DOUBLE_EQ(r[20 * 41 + 40], 0.0);      // the east edge reflects
  auto model = make_second_order_model<double>(sc);
  EXPECT_DOUBLE_EQ(model->damping_rate(2 * model->nodes() + 20 * 41 + 30), 0.05 / 4.0);
  EXPECT_DOUBLE_EQ(model->damping_rate(2 * model->nodes() + 20 * 41 + 5), 0.05 / 4.0 + 0.5);
}

// Energy left in the pre-tensioned lattice after a central pulse has reached
// the edges, with reflecting or absorbing edges of a given width.
double energy_after(const std::string& edges, double width) {
  std::string toml = "[grid]\nnx = 61\nny = 61\n[model]\ns = 0.8\ngamma = 0.0\n[boundary]\nkind = \"" + edges +
                     "\"\nsponge_width = " + std::to_string(width) +
                     "\nsponge_rate = 1.0\n[time]\nt_end = 120.0\n[record]\nseries_dt = 120.0\n"
                     "[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n[[disturbance]]\namplitude = 0.01\n";
  Scene sc = parse_scene(toml, "t.toml", {"model.kind=height"});
  auto model = make_model<double>(sc);
  auto integ = make_integrator<double>("symplectic_euler");
  double e = NAN;
  CallbackObserver<double> obs([&](const Sample<double>& s) {
    e = s.energy.total() - 0.0;
    return true;
  });
  const RunReport rep = run_observed<double>(sc, *model, *integ, integrator_config(sc), &obs);
  EXPECT_EQ(rep.status, RunStatus::completed) << rep.message;
  const AlignedVector<double> zero(model->state_size(), 0.0);
  return e - model->energy(zero.data()).potential;
}

TEST(WaterFeatures, AbsorbingEdgesTakeTheEnergyOut) {
  // c0 = sqrt(3 c (1-s) / m) ~ 1.02: by t = 120 the pulse has crossed the
  // 30 h to every wall and back several times; undamped, a reflecting box
  // keeps all of its energy. The kick (radius 2 h) excites k h up to ~1, so
  // omega up to ~1: a peak rate of 1 damps those waves within a period inside
  // the layer. How much a layer reflects against its width is measured by
  // the models experiment; here each width must remove nearly everything.
  const double reflecting = energy_after("vertical", 10.0);
  const double thin = energy_after("absorbing", 1.0), narrow = energy_after("absorbing", 4.0),
               wide = energy_after("absorbing", 12.0);
  std::printf("[sponge] energy left: reflecting %.3e, width 1: %.3e, 4: %.3e, 12: %.3e\n", reflecting, thin, narrow,
              wide);
  EXPECT_GT(reflecting, 0);
  for (double left : {thin, narrow, wide}) EXPECT_LT(left, 0.05 * reflecting);
}

TEST(WaterFeatures, WavemakerDrivesItsEdgeAndTheWaveEnters) {
  const Scene sc = parse_scene("[grid]\nnx = 60\nny = 5\n[model]\ns = 0.8\n[boundary]\nkind = \"vertical\"\n"
                               "south = \"periodic\"\nnorth = \"periodic\"\n[time]\nt_end = 40.0\n"
                               "[[constraint]]\nkind = \"vertical\"\nshape = \"all\"\n"
                               "[[wavemaker]]\nedge = \"west\"\namplitude = 0.01\nperiod = 10.0\n",
                               "t.toml", {"model.kind=height"});
  auto model = make_model<double>(sc);
  ASSERT_TRUE(model->has_objects());  // a moving constraint, imposed every constraint_dt
  auto integ = make_integrator<double>("symplectic_euler");
  const Wavemaker& w = model->wavemakers().at(0);
  double far_before = 0, far_after = 0;
  CallbackObserver<double> obs([&](const Sample<double>& s) {
    for (std::size_t q = 0; q < w.nodes().size(); ++q)  // the driven edge, exactly
      EXPECT_DOUBLE_EQ(s.y[w.nodes()[q]], w.eta(s.t, q)) << "t = " << s.t;
    const double z = std::abs(s.y[2 * 60 + 40]);          // 40 h downstream
    (s.t < 20.0 ? far_before : far_after) = std::max(s.t < 20.0 ? far_before : far_after, z);
    return true;
  });
  ASSERT_EQ(run_observed<double>(sc, *model, *integ, integrator_config(sc), &obs).status, RunStatus::completed);
  // c0 ~ 1.02 h per time unit: the front needs ~40 time units to get 40 h in
  EXPECT_LT(far_before, 1e-6);
  EXPECT_GT(far_after, 1e-4);
}

// Every height-field and shallow-water model with wave makers: the train
// enters and keeps its amplitude along a channel whose far edge absorbs
// (iWave's kernel once masked its own driven edge, so nothing entered).
// Ten seconds: iWave's P = 6 kernel has growing modes at the grid scale
// (docs/theory.md s.11; at h = 0.1 m, e-folding in about 1.2 s) that a
// longer run lets grow to the wave's size (the driver's driven-run bound,
// tests/run/detector_test.cpp).
TEST(WaterFeatures, EveryModelsWavemakerSendsTheTrainIn) {
  struct Case {
    std::string model, integrator, keys;
  };
  for (const Case& c : {Case{"wave_equation", "velocity_verlet", ""},
                        Case{"iwave", "velocity_verlet", "operator = \"kernel\"\ndispersion = \"finite_depth\"\n"},
                        Case{"shallow_water", "ssp_rk3", ""}}) {
    // depth 0.5 m, period 1.5 s: k ~ 1.9 / m, a wavelength ~ 3 m; the
    // sponge is a wavelength wide (it reflects a few per cent, see the
    // models experiment's sponge.csv), 6 m of channel in front of it
    const Scene sc = parse_scene(
        "[grid]\nnx = 91\nny = 4\nh = 0.1\n[model]\nkind = \"" + c.model + "\"\n" + c.keys +
            "[boundary]\nwest = \"vertical\"\neast = \"absorbing\"\nsouth = \"periodic\"\nnorth = \"periodic\"\n"
            "sponge_width = 3.0\nsponge_rate = 12.0\n[bathymetry]\ndepth = 0.5\n[time]\ndt = 0.005\nt_end = 10.0\n"
            "integrator = \"" + c.integrator + "\"\n[record]\nseries_dt = 0.05\n"
            "[[wavemaker]]\nedge = \"west\"\namplitude = 0.001\nperiod = 1.5\nramp = 3.0\n",
        "t.toml");
    auto model = make_model<double>(sc);
    auto integ = make_integrator<double>(c.integrator);
    std::vector<double> z(model->nodes());
    double peak_early = 0, peak_late = 0;
    CallbackObserver<double> obs([&](const Sample<double>& s) {
      s.model.heights(s.y, z.data());
      const double at3 = std::abs(z[30]);  // x = 3 m, row 0
      if (s.t < 1.0) peak_early = std::max(peak_early, at3);  // before the front can arrive (c ~ 2.2 m/s)
      if (s.t > 6.0) peak_late = std::max(peak_late, at3);  // the front passed at ~2 s, the ramp ended at 3 s
      return true;
    });
    ASSERT_EQ(run_observed<double>(sc, *model, *integ, integrator_config(sc), &obs).status, RunStatus::completed)
        << c.model;
    // the train's crest at x = 3 m: the wave maker's amplitude, give or take
    // what the layer sends back (a few per cent) and the scheme's damping
    // over two wavelengths (the shallow-water finite volumes: a few per cent)
    EXPECT_LT(peak_early, 1e-5) << c.model;
    EXPECT_GT(peak_late, 0.8e-3) << c.model;
    EXPECT_LT(peak_late, 1.2e-3) << c.model;
  }
}

TEST(WaterFeatures, ModelsRefuseWhatTheyLack) {
  EXPECT_EQ(refused_key("[bathymetry]\nkind = \"slope\"\nx_end = 10.0\n"), "bathymetry.kind");  // no depth in springs
  EXPECT_EQ(refused_key("[boundary]\nkind = \"periodic\"\n[[wavemaker]]\nedge = \"west\"\n"), "wavemaker[0].edge");
  EXPECT_EQ(refused_key("[grid]\nnx = 10\nny = 10\n[boundary]\nwest = \"absorbing\"\n"), "boundary.sponge_width");
  EXPECT_EQ(refused_key("[bathymetry]\nkind = \"map\"\n"), "bathymetry.file");
  EXPECT_EQ(refused_key("[[wavemaker]]\nperiod = -1.0\n"), "wavemaker[0].period");
}

}  // namespace
}  // namespace wavetank
