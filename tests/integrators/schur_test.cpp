// CVODE's Newton solve through the velocity Schur complement
// (integrators/sundials_schur.hpp): the solve of (I - gamma J) dy = b equals
// the dense LU of the same first-order matrix, assembled from the model's
// Jacobian triplets, to round-off, on a lattice with everything that enters
// the reduction (held nodes of an island and fixed edges, damping, a sponge,
// a stretched non-rest state so that K is the full nonlinear stiffness); and
// cvode_bdf_schur follows cvode_bdf_klu (the same BDF, the same Jacobian, a
// different linear algebra) to within the tolerance both run at.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "integrators/registry.hpp"
#include "integrators/sundials_schur.hpp"
#include "io/scene_io.hpp"
#include "run/driver.hpp"

namespace wavetank {
namespace {

const char* kScene =
    "[grid]\nnx = 9\nny = 8\n[model]\ns = 0.9\ngamma = 0.3\n[boundary]\nkind = \"fixed\"\nwest = \"absorbing\"\n"
    "sponge_width = 2.0\nsponge_rate = 0.5\n[time]\nt_end = 6.0\nrtol = 1e-8\natol = 1e-10\n"
    "[[constraint]]\nkind = \"fixed\"\nshape = \"disc\"\ncenter = [5.0, 4.0]\nradius = 1.0\n"
    "[[disturbance]]\nkind = \"velocity\"\namplitude = 0.5\ncenter = [3.0, 3.0]\nradius = 1.5\n";

TEST(SchurSolve, EqualsTheDenseLuOfTheFirstOrderMatrix) {
  const Scene sc = parse_scene(kScene, "t.toml");
  auto model = make_model<double>(sc);
  const auto& so = *model->second_order();
  const std::size_t n = so.state_size(), nd = so.ndof();
  // a stretched state: every free component moved (held ones stay put)
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<double> y(n, 0.0);
  for (std::size_t d = 0; d < nd; ++d)
    if (so.is_free(d)) y[d] = u(rng), y[nd + d] = u(rng);
  std::vector<Eigen::Triplet<double>> trip;
  so.rhs_jacobian_triplets(0.0, y.data(), trip);
  for (const double gamma : {0.01, 0.2, 1.5}) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (const auto& e : trip) A(e.row(), e.col()) -= gamma * e.value();
    Eigen::VectorXd b(static_cast<Eigen::Index>(n));
    for (std::size_t q = 0; q < n; ++q) b[Eigen::Index(q)] = u(rng);  // held rows too
    const Eigen::VectorXd ref = A.partialPivLu().solve(b);
    sundials_detail::SchurSolver schur(so, nullptr);
    ASSERT_TRUE(schur.factor(y.data(), gamma));
    Eigen::VectorXd got(static_cast<Eigen::Index>(n));
    schur.apply(b.data(), got.data());
    // both are backward stable solves of a matrix whose condition number
    // is modest here (I plus gamma-scaled springs): agreement to 1e-12
    // relative is round-off, a wrong block (a missing held coupling, the
    // damping or the mass) is O(1)
    EXPECT_LT((got - ref).norm() / ref.norm(), 1e-12) << "gamma " << gamma;
  }
}

TEST(SchurSolve, CvodeBdfSchurFollowsCvodeBdfKlu) {
  const Scene sc = parse_scene(kScene, "t.toml");
  auto run = [&](const std::string& name) {
    auto model = make_model<double>(sc);
    auto integ = make_integrator<double>(name);
    AlignedVector<double> final_state;
    const RunReport r = run_observed<double>(sc, *model, *integ, integrator_config(sc), nullptr, &final_state);
    EXPECT_EQ(r.status, RunStatus::completed) << name << ": " << r.message;
    return std::vector<double>(final_state.begin(), final_state.end());
  };
  const auto a = run("cvode_bdf_schur"), b = run("cvode_bdf_klu");
  ASSERT_EQ(a.size(), b.size());
  double diff = 0, scale = 0;
  for (std::size_t q = 0; q < a.size(); ++q) diff = std::max(diff, std::abs(a[q] - b[q])), scale = std::max(scale, std::abs(b[q]));
  // each is within its error control of the true solution: rtol 1e-8 per
  // step, accumulated over the run's steps; 1e-5 of the state's size is far
  // above that accumulation and far below any difference in the method
  EXPECT_LT(diff, 1e-5 * scale) << "largest difference " << diff << " of " << scale;
}

}  // namespace
}  // namespace wavetank
