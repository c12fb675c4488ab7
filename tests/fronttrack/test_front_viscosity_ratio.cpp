// Front tracking at λ ≠ 1: thread independence and resume of the variable-viscosity step, the
// drop's deformation against the boundary-element solver, and the capsule's migration vs λ.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <filesystem>

#include "diagnostics/sample.hpp"
#include "diagnostics/shape.hpp"
#include "dynamics.hpp"
#include "front_solver.hpp"
#include "io/case_file.hpp"
#include "io/diagnostics_read.hpp"
#include "mesh/geometry.hpp"
#include "resume_check.hpp"
#include "run.hpp"

using namespace caps;

namespace {

const char* kCapsule = R"(
[particle]
capillary = 0.3
mesh_level = 2
h0 = 1.5
viscosity_ratio = 5.0
[flow]
reynolds = 0.05
[fronttrack]
domain = [8.0, 6.0, 4.0]
cells = [32, 24, 16]
[run]
t_end = 0.2
output_interval = 0.05
snapshot_interval = 0.0
)";

}  // namespace

TEST(FrontViscosityRatio, OneAndTwoThreadsGiveTheSameRun) {
  const Case c = parse_case(kCapsule, "test");
  const int saved = omp_get_max_threads();
  Points X[2];
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    ft::FrontSolver s(c);
    for (int n = 0; n < 10; ++n) s.step(0.005);
    X[t] = s.X;
  }
  omp_set_num_threads(saved);
  double d = 0;
  for (std::size_t n = 0; n < X[0].size(); ++n) d = std::max(d, (X[0][n] - X[1][n]).norm());
  // Spreading, the FFT solves and the CG inner products are summed in a fixed order.
  EXPECT_EQ(d, 0.0);
}

TEST(FrontViscosityRatio, ResumeReproducesUninterruptedRun) {
  // The checkpoint must carry pⁿ⁻¹ of the pressure extrapolation too.
  expect_resume_reproduces_run(parse_case(kCapsule, "test"), 0.1, "caps_ft_resume_lambda",
                               {"t", "yc", "D", "vy", "v_slip", "viscous_iterations"});
}

namespace {

const char* kDrop = R"(
[particle]
type = "drop"
capillary = 0.1
mesh_level = 3
h0 = 4.0
[flow]
reynolds = 0.05
[fronttrack]
domain = [8.0, 8.0, 6.0]
cells = [32, 32, 24]
)";

double ft_drop_D(const Case& c, double t_end) {
  ft::FrontSolver s(c);
  while (s.t < t_end - 1e-12) s.step(std::min(s.automatic_dt(), t_end - s.t));
  return shape_axes(s.X, s.mesh().tri).D;
}

double bem_drop_D(Case c, double t_end) {
  c.flow.wall = false;
  const bem::Dynamics d(c);
  Points x = d.mesh().x;
  bem::Evaluation e;
  const int steps = static_cast<int>(std::ceil(t_end / d.automatic_dt()));
  for (int s = 0; s < steps; ++s) bem::heun_step(d, x, t_end / steps, e, false);
  return shape_axes(x, d.mesh().tri).D;
}

}  // namespace

class FrontBemDropLambda : public ::testing::TestWithParam<double> {};

TEST_P(FrontBemDropLambda, DeformationConvergesToBoundaryElements) {
  // Drop (Ca = 0.1, 642 nodes) at mid-height of an 8a-tall box, t = 1, against the unbounded
  // boundary-element solution of the same mesh. Measured FT − BEM gaps of D on grids Δ = a/4,
  // a/6 (and a/8 for λ = 5): λ = 0.2: +19%, +6%; λ = 1: +26%, +11%; λ = 5: +37%, +20%, +13%,
  // i.e. order 1.5-3 convergence onto the BEM value: the smeared jumps of σ and of μ (4Δ wide)
  // are the error, largest for the viscous drop. The test asserts that the gap is positive,
  // shrinks at least at first order ((a/6)/(a/4) = 2/3) and is below 25% at Δ = a/6. The walls
  // at 4a change D by < 1% ((4.5)), the BEM mesh error is 2.6% (λ = 5, 162 → 642 nodes).
  const double lambda = GetParam();
  Case c = parse_case(kDrop, "test");
  c.particle.viscosity_ratio = lambda;
  const double t_end = 1.0;
  const double D_bem = bem_drop_D(c, t_end);
  const double D4 = ft_drop_D(c, t_end);
  c.fronttrack.cells = {48, 48, 36};
  const double D6 = ft_drop_D(c, t_end);
  const double g4 = D4 / D_bem - 1, g6 = D6 / D_bem - 1;
  std::printf("lambda = %g: D_bem %.5f, D_ft %.5f (a/4), %.5f (a/6): gaps %+.3f, %+.3f\n", lambda,
              D_bem, D4, D6, g4, g6);
  EXPECT_GT(g6, 0.0);
  EXPECT_LT(g6, 2.0 / 3.0 * g4);
  EXPECT_LT(g6, 0.25);
}

INSTANTIATE_TEST_SUITE_P(Lambda, FrontBemDropLambda, ::testing::Values(0.2, 1.0, 5.0));

TEST(FrontViscosityRatio, CapsuleMigrationFallsWithLambda) {
  // Capsule (ε = 0.3, 162 nodes) released at h0 = 1.5a: the distance migrated by t' = 3 falls
  // with λ, as V_lat does in the paper's Fig. 10(a) and in the boundary-element solver (642
  // nodes, same start: 0.110, 0.071, 0.019 for λ = 0.2, 1, 5, from `bemcapsule run
  // validation/cases/quickstart.toml --set particle.viscosity_ratio=λ --set run.t_end=3`,
  // the capsule's y_c − 1.5 at t' = 3). Measured here on the coarse grid
  // (Δ = a/4): 0.149, 0.130, 0.082; the mesh-pattern oscillation of V_lat moves y_c by < 0.003,
  // well inside both gaps.
  Case c = parse_case(kCapsule, "test");
  c.run.t_end = 3.0;
  double dy[3];
  const double lambdas[3] = {0.2, 1.0, 5.0};
  for (int m = 0; m < 3; ++m) {
    c.particle.viscosity_ratio = lambdas[m];
    ft::FrontSolver s(c);
    while (s.t < c.run.t_end - 1e-12) s.step(std::min(s.automatic_dt(), c.run.t_end - s.t));
    dy[m] = centroid(s.X, s.mesh().tri).y() - c.particle.h0;
    std::printf("lambda = %g: y_c - h0 = %.4f at t' = 3\n", lambdas[m], dy[m]);
  }
  EXPECT_GT(dy[0], dy[1] + 0.01);
  EXPECT_GT(dy[1], dy[2] + 0.01);
  EXPECT_GT(dy[2], 0.0);
}

namespace {

// Max over the nodes of |X_a − X_b|.
double max_distance(const Points& a, const Points& b) {
  double d = 0;
  for (std::size_t n = 0; n < a.size(); ++n) d = std::max(d, (a[n] - b[n]).norm());
  return d;
}

Points front_at(const Case& c, double T, int steps) {
  ft::FrontSolver s(c);
  for (int n = 0; n < steps; ++n) s.step(T / steps);
  return s.X;
}

}  // namespace

TEST(FrontViscosityRatio, FrontIsSecondOrderInTime) {
  // The step is second order in time at λ ≠ 1 (front_solver.hpp) although μⁿ is the previous
  // step's μⁿ⁺¹, computed on the predicted front X̃ⁿ = Xⁿ + O(Δt²). The capsule above (λ = 5 and
  // 0.2) to T = 0.2 at Δt = T/8, T/16, T/32, T/64, against Δt = T/256 (its error, (1/4)² of the
  // finest one's, moves an observed order by < 0.1). Bound: each order ≥ 1.8, 2 less 10 % as in
  // ViscousTimeOrder. Measured: orders 1.94, 2.24, 2.03 (λ = 5) and 2.10, 2.00, 2.06 (λ = 0.2);
  // with μⁿ computed afresh from Xⁿ (two indicator functions a step) the errors are the same
  // within 0.5 %. A viscosity lagged by a step (μⁿ⁺¹ from Xⁿ instead of the predicted front) is
  // an O(Δt) error in the viscous term: orders 0.97–1.25, and the test fails. The predictor
  // velocity of every λ is the last step's I[uⁿ](X^{n−½}) (front_solver.hpp); λ = 1 at T/32,
  // T/64, T/128 against T/1024 measures 1.86, 1.96, 2.05. A predictor left at the first step's
  // value (never renewed) gives orders 1.3–1.7 at every λ, and the test fails.
  for (double lambda : {5.0, 0.2, 1.0}) {
    Case c = parse_case(kCapsule, "test");
    c.particle.viscosity_ratio = lambda;
    const double T = 0.2;
    // λ = 1 (the constant-μ path) reaches its asymptotic range later: orders 1.46, 1.71, 1.93
    // from T/8, the same to 0.1 % with the earlier predictor I[uⁿ](Xⁿ); its sequence starts
    // two halvings finer.
    const int n0 = lambda == 1.0 ? 32 : 8, nref = 32 * n0;
    const Points ref = front_at(c, T, nref);
    double e[4];
    for (int m = 0; m < 4; ++m) e[m] = max_distance(front_at(c, T, n0 << m), ref);
    for (int m = 0; m < 3; ++m) {
      const double order = std::log2(e[m] / e[m + 1]);
      std::printf("lambda = %g: dt = T/%d error %.3e, order %.3f\n", lambda, n0 << m, e[m], order);
      EXPECT_GE(order, 1.8) << "lambda " << lambda << ", dt = T/" << (n0 << m);
    }
  }
}
