// Volume conservation of both solvers over a long run (Particle::node_velocity applies
// mesh/mesh_upkeep.hpp's conserve_volume). Without it the BEM lost 0.125% of V per γ̇⁻¹ (642
// nodes, ε = 0.6, unbounded) and the front tracking gained 1.4% over 50 γ̇⁻¹. With it dV/dt = 0
// holds exactly for the velocity of each stage, so what remains is the time-integration error,
// O(Δt²) per unit time: the bound 1e-4 is far below the uncorrected drift (≈ 1e-2 here).
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics.hpp"
#include "front_solver.hpp"
#include "io/case_file.hpp"
#include "mesh/geometry.hpp"

using namespace caps;

TEST(VolumeConservation, BoundaryElementsUnboundedShearToTen) {
  const Case c = parse_case("[particle]\ncapillary = 0.6\nmesh_level = 2\n[flow]\nwall = false\n", "vol");
  const bem::Dynamics d(c);
  Points x = d.mesh().x;
  const double V0 = volume(x, d.mesh().tri);
  bem::Evaluation e;
  const double dt = d.automatic_dt();
  const int steps = static_cast<int>(std::lround(10.0 / dt));
  double worst = 0.0;
  for (int s = 0; s < steps; ++s) {
    bem::heun_step(d, x, dt, e, false);
    worst = std::max(worst, std::abs(volume(x, d.mesh().tri) / V0 - 1.0));
  }
  std::printf("BEM, 162 nodes, t = %.2f: max |V/V0 - 1| = %.2e\n", steps * dt, worst);
  EXPECT_LT(worst, 1e-4);
}

TEST(VolumeConservation, FrontTrackingToFive) {
  // Also with the slip correction (front_solver.hpp): the same bound. (node_velocity's
  // conserve_volume removes any volume rate, so this checks that the corrected step stays inside
  // the time-integration error; that the correction has no volume rate of its own is
  // SlipCorrection.VelocityHasNoVolumeRate.)
  for (bool slip : {false, true}) {
  const Case c = parse_case(R"(
[particle]
capillary = 0.3
mesh_level = 2
h0 = 3.0
[fronttrack]
domain = [8.0, 6.0, 4.0]
cells = [32, 24, 16]
)", "vol");
  ft::FrontSolver s(c);
  s.set_slip_correction(slip);
  const double V0 = volume(s.X, s.mesh().tri);
  double worst = 0.0;
  while (s.t < 5.0 - 1e-12) {
    s.step(std::min(s.automatic_dt(), 5.0 - s.t));
    worst = std::max(worst, std::abs(volume(s.X, s.mesh().tri) / V0 - 1.0));
  }
  std::printf("FT, 162 nodes, Δ = a/4, slip correction %d, t = %.2f: max |V/V0 - 1| = %.2e\n",
              slip, s.t, worst);
  EXPECT_LT(worst, 1e-4) << "slip correction " << slip;
  }
}
