// The nonlinear pre-tensioned model approaches the linear reference as the
// amplitude A falls, at the rate the expansion predicts: the vertical spring
// force is c(1-s) dz + c s dz^3 / (2 L^2) + O(dz^5), so (scheme-exact
// reference, which removes the time-stepping error) the relative error is
// ~ A^2: halving A divides it by 4.
#include <gtest/gtest.h>

#include "run/driver.hpp"
#include "integrators/symplectic_euler.hpp"
#include "reference/linear_reference.hpp"
#include "tests/reference/ref_util.hpp"

namespace wavetank {
namespace {

struct Capture final : ResultSink {
  std::vector<std::vector<double>> snaps;
  std::size_t n;
  explicit Capture(std::size_t nn) : n(nn) {}
  void series(const SeriesRow&) override {}
  void snapshot(double, long, const double* z, const double*, const double*) override { snaps.emplace_back(z, z + n); }
};

double rel_error(double amp, const char* model_kind) {
  Scene sc = test::scene_from(test::lattice_toml("periodic", 0.05, amp, 16, 16));
  if (std::string(model_kind) == "spring_mass") {  // free in-plane motion, dt inside its stability limit
    sc = test::scene_from(test::lattice_toml("periodic", 0.05, amp, 16, 16),
                          {"model.kind=\"spring_mass\"", "time.dt=0.2"});
    sc.constraints.clear();
  }
  auto model = make_model<double>(sc);
  SymplecticEuler<double> se;
  Capture cap(sc.params.nodes());
  const auto rep = run_scene(sc, *model, se, integrator_config(sc), &cap);
  EXPECT_EQ(rep.status, RunStatus::completed);
  LinearReference ref(sc, ReferenceKind::scheme);
  std::vector<double> z(sc.params.nodes()), vz(z);
  ref.state_at(sc.record.snapshots.back(), z.data(), vz.data());
  return test::max_diff(cap.snaps.back(), z) / test::max_abs(z);
}

TEST(NonlinearApproach, ErrorFallsAsAmplitudeSquared) {
  for (const char* kind : {"height", "spring_mass"}) {
    const double e4 = rel_error(0.04, kind), e2 = rel_error(0.02, kind), e1 = rel_error(0.01, kind);
    std::printf("[nonlinear %s] rel err vs scheme-exact at t=8: A=0.04 %.3e, A=0.02 %.3e, A=0.01 %.3e\n", kind, e4,
                e2, e1);
    // ratio 4 (1 + O(A^2)); the O(A^2) correction is of the size of e itself (< 1e-2): 10% is ample
    EXPECT_NEAR(e4 / e2, 4.0, 0.4) << kind;
    EXPECT_NEAR(e2 / e1, 4.0, 0.4) << kind;
    // and tiny amplitude: round-off only (relative error ~ C A^2 ~ 1e-12)
    EXPECT_LT(rel_error(1e-6, kind), 1e-9) << kind;
  }
}

}  // namespace
}  // namespace wavetank
