// A program outside the project that uses the installed wavetank package
// (find_package(wavetank), tests/package/CMakeLists.txt installs and builds
// it): a scene from a TOML file, runs of it through the one driver with an
// integrator from the registry, the exact lattice reference of the same
// scene, and compare. usage: consumer SCENE.toml INTEGRATOR
//
// What it checks, and why that is the method's own yardstick: against the
// exact solution of the linearised lattice, a run's error is the method's
// time-stepping error C dt^p (p its registered order) plus the scene's
// nonlinearity, which its small amplitude keeps near 5e-6 relative
// (experiments/scenes/pretensioned_periodic.toml; a method exact for the
// linear lattice, gautschi, sees only that). Where C dt^p dominates it,
// halving dt divides the error by 2^p: the observed order log2(e(dt) /
// e(dt/2)) must be p within 0.3, room for the next term of the expansion,
// while a wrong method, a lost step or a broken reference is off by a whole
// order. It applies to methods whose leading term dominates at the scene's
// dt (tests/package/CMakeLists.txt runs two), not to those near the floor
// (fourth order and up) nor to symplectic Euler, whose first-order and
// second-order error terms are of one size there.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <wavetank/integrators/registry.hpp>
#include <wavetank/io/scene_io.hpp>
#include <wavetank/reference/compare.hpp>
#include <wavetank/reference/linear_reference.hpp>
#include <wavetank/reference/record.hpp>
#include <wavetank/run/check.hpp>
#include <wavetank/run/driver.hpp>
#include <wavetank/run/meta.hpp>

namespace {

using namespace wavetank;

// The snapshots of a run or a reference, in memory, as compare reads them.
struct Snapshots final : ResultSink {
  ResultData data;
  explicit Snapshots(const Scene& sc) {
    data.nx = sc.params.nx;
    data.ny = sc.params.ny;
  }
  void series(const SeriesRow&) override {}
  void snapshot(double t, long, const double* h, const double*, const double*) override {
    data.times.push_back(t);
    data.heights.insert(data.heights.end(), h, h + static_cast<std::size_t>(data.nx) * data.ny);
  }
};

// The largest relative L2 error over the snapshots after the first (t = 0
// holds the same state in both).
double worst_rel_l2(const ResultData& run, const ResultData& ref) {
  double worst = 0;
  for (const auto& e : compare_results(run, ref))
    if (e.index > 0) worst = std::max(worst, e.rel_l2);
  return worst;
}

ResultData run(const std::string& path, const std::string& integrator, double dt_factor) {
  const double dt = load_scene(path).time.dt * dt_factor;
  const Scene sc = load_scene_with(path, {{"time.integrator", integrator}, {"time.dt", dt}});
  check_runnable(sc);
  auto model = make_model<double>(sc);
  auto integ = make_integrator<double>(sc.time.integrator);
  const IntegratorConfig cfg = integrator_config(sc);
  Snapshots out(sc);
  const RunReport rep = run_scene<double>(sc, *model, *integ, cfg, &out);
  if (rep.status != RunStatus::completed) throw std::runtime_error("run did not complete: " + rep.message);
  out.data.meta = run_meta<double>(sc, *model, rep, cfg);
  return out.data;
}

ResultData lattice(const std::string& path) {
  const Scene sc = load_scene(path);
  validate_scene(sc);
  LinearReference ref(sc, ReferenceKind::lattice);
  Snapshots out(sc);
  record_reference(sc, [&](double t, double* z, double* vz) { ref.state_at(t, z, vz); }, out);
  out.data.meta = result_meta("reference", sc);
  return out.data;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer SCENE.toml INTEGRATOR\n");
    return 2;
  }
  try {
    const std::string scene = argv[1], name = argv[2];
    const IntegratorInfo* info = find_integrator(name);
    if (!info) {
      std::fprintf(stderr, "consumer: no integrator '%s' in the registry\n", name.c_str());
      return 2;
    }
    const ResultData ref = lattice(scene);
    const double e1 = worst_rel_l2(run(scene, name, 1.0), ref);
    const double e2 = worst_rel_l2(run(scene, name, 0.5), ref);
    const double order = std::log2(e1 / e2);
    std::printf("%s: rel_l2 vs lattice %.3e (dt), %.3e (dt/2): observed order %.3f, registered %d\n",
                info->name.c_str(), e1, e2, order, info->order);
    if (!(std::fabs(order - info->order) < 0.3)) {
      std::fprintf(stderr, "consumer: observed order %.3f is not the registered %d\n", order, info->order);
      return 1;
    }
    return 0;
  } catch (const SceneError& e) {  // a bad scene file is bad input
    std::fprintf(stderr, "consumer: scene error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
