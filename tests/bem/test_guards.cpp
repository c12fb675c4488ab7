// Guards of a boundary-element run (bem/guards.hpp): the start checks refuse a step far above
// the automatic one and a step count that would overflow; the per-step guard stops on a volume
// drift or an edge that jumps, and lets a smooth motion of any size pass.
#include <gtest/gtest.h>

#include <string>

#include "dynamics.hpp"
#include "guards.hpp"
#include "io/case_file.hpp"
#include "run.hpp"
#include "state_check.hpp"
#include "time_stepper.hpp"

using namespace caps;
using namespace caps::bem;

namespace {

Case small_case() {
  Case c;
  c.particle.mesh_level = 2;
  c.particle.h0 = 1.5;
  c.particle.capillary = 0.3;
  c.run.t_end = 1.0;
  return c;
}

std::string start_error(const Case& c) {
  try {
    check_steps(c);
  } catch (const CaseError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(BemGuards, StartRefusesLargeStepsAndEndlessRuns) {
  Case c = small_case();
  EXPECT_EQ(start_error(c), "");
  c.bem.dt = 0.5;  // 25 × the automatic 0.02
  EXPECT_NE(start_error(c).find("bem.dt"), std::string::npos);
  c.bem.dt = 0.02;  // the automatic step itself
  EXPECT_EQ(start_error(c), "");
  c.bem.dt = 1e-4;  // smaller is always allowed
  EXPECT_EQ(start_error(c), "");
  c.bem.dt = 0;
  c.run.t_end = 1e300;  // parse_case refuses it too; the count must not overflow here either
  EXPECT_NE(start_error(c).find("steps"), std::string::npos);
  c.run.t_end = 1.0;
  c.run.output_interval = 1e-300;
  EXPECT_NE(start_error(c).find("steps"), std::string::npos);
}

TEST(BemGuards, StepGuardStopsOnVolumeDriftAndJumpingEdges) {
  const Case c = small_case();
  const Dynamics d(c);
  const StepGuard guard(d);
  Evaluation e;
  d.evaluate(d.mesh().x, e);
  Points next = e.x;
  EXPECT_NO_THROW(guard.check(e, next, 0.0, 0.0));
  // A rigid translation by ten shortest edges is smooth: no edge changes.
  for (auto& p : next) p += Vec3(10 * d.particle().shortest_edge(), 0, 0);
  EXPECT_NO_THROW(guard.check(e, next, 0.0, 0.0));
  // One node jumping by a fifth of the shortest edge against its neighbours: unstable.
  next = e.x;
  next[5] += Vec3(0, 0.2 * d.particle().shortest_edge(), 0);
  EXPECT_THROW(guard.check(e, next, 0.0, 0.0), SolverError);
  // A long adaptive step (Δt = 0.3/γ̇): the shear turns every edge by about γ̇Δt/2 and
  // stretches it, which passes. The bound loosens by 2γ̇Δt × the edge, so a node jump on top
  // must be larger to be caught; an unstable step's jumps grow geometrically (guards.hpp).
  for (double dt : {0.05, 0.3}) {
    Points sheared = e.x;
    for (auto& p : sheared) p += Vec3(dt * (p.y() - 1.5), 0, 0);
    if (dt > 0.1) {
      EXPECT_THROW(guard.check(e, sheared, 0.0, 0.0), SolverError);
    }
    EXPECT_NO_THROW(guard.check(e, sheared, 0.0, dt)) << dt;
    sheared[5] += Vec3(0, (dt < 0.1 ? 0.5 : 1.0) * d.particle().shortest_edge(), 0);
    EXPECT_THROW(guard.check(e, sheared, 0.0, dt), SolverError) << dt;
  }
  // The state about to be written has lost 14% of its volume (5% in radius).
  Evaluation shrunk = e;
  for (auto& p : shrunk.x) p = Vec3(0, 1.5, 0) + 0.95 * (p - Vec3(0, 1.5, 0));
  try {
    guard.check(shrunk, shrunk.x, 2.0, 0.0);
    ADD_FAILURE() << "a 14% volume loss passed";
  } catch (const SolverError& err) {
    EXPECT_NE(std::string(err.what()).find("volume"), std::string::npos) << err.what();
  }
  for (auto& p : shrunk.x) p = Vec3(0, 1.5, 0) + (0.98 / 0.95) * (p - Vec3(0, 1.5, 0));
  EXPECT_NO_THROW(guard.check(shrunk, shrunk.x, 2.0, 0.0));  // −6%: within the bound
}

namespace {

// A held drop at h = 1.5 from the sphere with the run's per-step checks (bem.dt = 0: adaptive,
// the output interval caps its step); the first error, empty when the run reached t_end.
std::string drop_run(double capillary, int level, double dt, double t_end, double interval) {
  Case c;
  c.particle.type = "drop";
  c.particle.mesh_level = level;
  c.particle.h0 = 1.5;
  c.particle.capillary = capillary;
  c.bem.dt = dt;
  c.run.t_end = t_end;
  c.run.output_interval = interval;
  const Dynamics d(c);
  TimeStepper stepper(d, true);
  const StepGuard guard(d);
  Evaluation e;
  d.evaluate(d.mesh().x, e, true);
  try {
    for (long k = 0; k < stepper.samples(); ++k)
      stepper.advance(e, k * c.run.output_interval, (k + 1) * c.run.output_interval,
                      [&](const Evaluation& ev, const Points& xn, double t, double h) {
                        check_state(c, d, ev, t);
                        guard.check(ev, xn, t, h);
                        return true;
                      });
  } catch (const SolverError& err) {
    return err.what();
  }
  return {};
}

}  // namespace

TEST(BemGuards, DropEdgeMovingWithItsStartVelocityPasses) {
  // A drop's mesh has fast, smooth local motions: in the held Ca = 0.3 drop (642 nodes) an edge
  // swings at 3.4 shortest edges per 1/γ̇, and in the Ca = 0.2, λ = 0.5 drop at up to 5.6, at the
  // fixed automatic step as at the adaptive one (guards.hpp). Over a step of 0.05 that is 0.25
  // shortest edges, beyond the shear's 0.1 + 2γ̇Δt × the edge; the start velocity foresees it.
  Case c = small_case();
  c.particle.type = "drop";
  const Dynamics d(c);
  const StepGuard guard(d);
  const double l_min = d.particle().shortest_edge(), dt = 0.05;
  Evaluation e;
  d.evaluate(d.mesh().x, e);
  Evaluation fast = e;
  fast.w[5] += Vec3(0, 5.0 * l_min, 0);  // node 5 at 5 shortest edges per 1/γ̇ across
  Points next = fast.x;
  for (std::size_t n = 0; n < next.size(); ++n) next[n] += dt * fast.w[n];
  EXPECT_NO_THROW(guard.check(fast, next, 0.0, dt));
  // Second order on top (1% of the step's change per node): still foreseen.
  for (std::size_t n = 0; n < next.size(); ++n) next[n] += 0.01 * dt * fast.w[n];
  EXPECT_NO_THROW(guard.check(fast, next, 0.0, dt));
  // The same displacement where the start velocity does not show it is a jump: stopped.
  EXPECT_THROW(guard.check(e, next, 0.0, dt), SolverError);
  // And a jump of a fifth of the shortest edge that the velocity does not foresee, also on
  // top of the fast motion.
  next[17] += Vec3(0.2 * l_min, 0, 0);
  EXPECT_THROW(guard.check(fast, next, 0.0, dt), SolverError);
}

TEST(BemGuards, DropUnstableStepIsStopped) {
  // Heun steps of a Ca = 0.05 drop (162 nodes) at 12 × the automatic step are unstable: the
  // change of an edge beyond its start velocity's grows 0.11, 0.18, 0.31, 0.56, 1.2, 1.9 shortest
  // edges a step, its total change 0.06 … 0.45; the guard stops the run at t = 1 (step 9) on the
  // edge, long before a node speed of 10³ γ̇a. At 4 × the automatic step it runs to the end.
  // (bemcapsule refuses bem.dt above 1.5 × the automatic step; TimeStepper takes any.)
  const double automatic = [] {
    Case c;
    c.particle.type = "drop";
    c.particle.mesh_level = 2;
    c.particle.capillary = 0.05;
    return Dynamics(c).automatic_dt();
  }();
  const std::string unstable = drop_run(0.05, 2, 12 * automatic, 2.0, 0.5);
  EXPECT_NE(unstable.find("an edge changed"), std::string::npos) << unstable;
  EXPECT_EQ(drop_run(0.05, 2, 4 * automatic, 2.0, 0.5), "");
}

TEST(BemGuards, HeldCa03DropRunsThroughItsFastMeshMotion) {
  // The suite's held Ca = 0.3 drop (642 nodes, h = 1.5, adaptive step), which the former bound
  // stopped at t = 6.25 (0.11 shortest edges beyond the shear), runs past it.
  EXPECT_EQ(drop_run(0.3, 3, 0.0, 6.5, 0.05), "");
}
