// Guards of a boundary-element run (bem/guards.hpp): the start checks refuse a step far above
// the automatic one and a step count that would overflow; the per-step guard stops on a volume
// drift or an edge that jumps, and lets a smooth motion of any size pass.
#include <gtest/gtest.h>

#include <string>

#include "dynamics.hpp"
#include "guards.hpp"
#include "io/case_file.hpp"
#include "run.hpp"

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
