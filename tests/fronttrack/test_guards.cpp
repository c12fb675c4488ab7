// Guards of a front-tracking run (fronttrack/guards.hpp): the particle must fit the box, a
// user step may not exceed the stability limit (which is the automatic step at cfl = safety =
// 1), and the per-step guard stops on a volume drift or a node moving more than a cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "front_solver.hpp"
#include "guards.hpp"
#include "io/case_file.hpp"
#include "run.hpp"

using namespace caps;
using namespace caps::ft;

namespace {

const char* kCase = R"(
[particle]
capillary = 0.3
mesh_level = 2
h0 = 2.5
[fronttrack]
cells = [16, 16, 8]
[run]
t_end = 1.0
snapshot_interval = 0.0
)";

std::string geometry_error(const std::vector<std::string>& ov) {
  try {
    check_geometry(parse_case(kCase, "case.toml", ov), "case.toml");
  } catch (const CaseError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(FrontGuards, ParticleMustFitTheBox) {
  EXPECT_EQ(geometry_error({}), "");
  EXPECT_EQ(geometry_error({"particle.h0=1.2"}), "");  // the paper's gap, 0.2 a > 0.25 Δy
  // Radius 2.4 in L_z = 4: the particle overlaps its periodic image.
  std::string e = geometry_error({"particle.radius=2.4", "particle.h0=5", "fronttrack.domain=[10, 10, 4]"});
  EXPECT_NE(e.find("L_z"), std::string::npos) << e;
  EXPECT_NE(e.find("particle.radius"), std::string::npos) << e;
  e = geometry_error({"particle.h0=9.5"});  // through the top wall y = 10
  EXPECT_NE(e.find("top wall"), std::string::npos) << e;
  e = geometry_error({"particle.h0=8.95"});  // within 0.25 Δy = 0.156 of it
  EXPECT_NE(e.find("top wall"), std::string::npos) << e;
  e = geometry_error({"particle.h0=1.1"});  // within 0.25 Δy of the bottom wall
  EXPECT_NE(e.find("y = 0"), std::string::npos) << e;
}

TEST(FrontGuards, KernelReachAndRetractionMustFit) {
  // Δz = 0.625: L_z = 5 holds 2a + 4Δ = 4.5 (4-point kernels) but not 2a + 6Δ = 5.75 (bao6).
  EXPECT_EQ(geometry_error({"fronttrack.kernel=\"roma3\""}), "");
  std::string e = geometry_error({"fronttrack.kernel=\"bao6\""});
  EXPECT_NE(e.find("L_z"), std::string::npos) << e;
  EXPECT_NE(e.find("6 cells"), std::string::npos) << e;
  // rΔ at most a/4.
  EXPECT_EQ(geometry_error({"fronttrack.retraction=0.3"}), "");
  e = geometry_error({"fronttrack.retraction=0.5"});
  EXPECT_NE(e.find("fronttrack.retraction"), std::string::npos) << e;
}

TEST(FrontGuards, StableStepIsTheAutomaticStepAtUnitFactors) {
  for (const char* lambda : {"particle.viscosity_ratio=1", "particle.viscosity_ratio=0.2"})
    for (const char* eps : {"particle.capillary=0.3", "particle.capillary=0.01"}) {
      const Case c = parse_case(kCase, "c", {lambda, eps, "fronttrack.cfl=1", "fronttrack.safety=1"});
      const FrontSolver s(c);
      EXPECT_DOUBLE_EQ(StepGuard(s).stable_dt(s), s.automatic_dt()) << lambda << " " << eps;
    }
}

TEST(FrontGuards, ImplicitBaseAdvectionLimitFollowsTheFrontNotTheTopWall) {
  // Couette start (no disturbance): the limit is one cell per step at the front's highest point,
  // Δ L_y/(U_top y_max) = 0.625/y_max with y_max ≈ h0 + a = 3.5, against Δ/U_top = 0.0625 with
  // the explicit base-flow advection.
  const FrontSolver s(parse_case(kCase, "c", {"fronttrack.base_advection=\"implicit\""}));
  double ymax = 0;
  for (const auto& x : s.X) ymax = std::max(ymax, x.y());
  EXPECT_NEAR(ymax, 3.5, 1e-9);
  EXPECT_DOUBLE_EQ(StepGuard(s).stable_dt(s), 0.625 / ymax);
  const FrontSolver e(parse_case(kCase, "c", {"fronttrack.base_advection=\"explicit\""}));
  EXPECT_DOUBLE_EQ(StepGuard(e).stable_dt(e), 0.0625);
}

TEST(FrontGuards, ImplicitBaseAdvectionNeedsTheSemiImplicitViscousStep) {
  std::string e = geometry_error({"particle.viscosity_ratio=200"});
  EXPECT_NE(e.find("fronttrack.base_advection"), std::string::npos) << e;
  EXPECT_EQ(geometry_error({"particle.viscosity_ratio=200", "fronttrack.base_advection=\"explicit\""}), "");
  EXPECT_EQ(geometry_error({"particle.viscosity_ratio=100"}), "");
}

TEST(FrontGuards, UserStepAboveTheLimitIsRefusedAtTheStart) {
  // Δ = 0.625, U = γ̇L_y = 10, explicit base-flow advection: the limit is one cell per step, 0.0625.
  const Case big = parse_case(kCase, "c", {"fronttrack.dt=0.25", "fronttrack.base_advection=\"explicit\""});
  const FrontSolver s(big);
  const StepGuard g(s);
  EXPECT_DOUBLE_EQ(g.stable_dt(s), 0.0625);
  EXPECT_THROW(g.check_start(s), CaseError);
  EXPECT_THROW(g.before_step(s, 0.25), SolverError);
  EXPECT_NO_THROW(g.before_step(s, 0.05));  // a landing step below the limit
  const Case fine = parse_case(kCase, "c", {"fronttrack.dt=0.001"});
  const FrontSolver s2(fine);
  EXPECT_NO_THROW(StepGuard(s2).check_start(s2));
}

TEST(FrontGuards, StepGuardStopsOnVolumeDriftAndLongJumps) {
  FrontSolver s(parse_case(kCase, "c"));
  const StepGuard g(s);
  const Points X0 = s.X;
  EXPECT_NO_THROW(g.after_step(s, X0));
  for (auto& x : s.X) x += Vec3(0.6, 0, 0);  // 0.96 cells: allowed
  EXPECT_NO_THROW(g.after_step(s, X0));
  s.X = X0;
  s.X[3] += Vec3(0, 0, 0.7);  // 1.12 cells in z
  EXPECT_THROW(g.after_step(s, X0), SolverError);
  s.X = X0;
  const Vec3 c(0, 2.5, 0);
  for (auto& x : s.X) x = c + 1.04 * (x - c);  // +12.5% volume
  const Points before = s.X;                   // (no displacement in this step)
  try {
    g.after_step(s, before);
    ADD_FAILURE() << "a 12% volume gain passed";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("volume"), std::string::npos) << e.what();
  }
}
