// Drop mesh quality under the run's own motion (mesh/mesh_upkeep.hpp, kDropMeshRelaxation).
// The surface-tension stiffness of a drop's node motion grows as 1/(shortest triangle
// altitude): a sliver makes the step stiff, and the adaptive step's stage count or a fixed
// step's stability then fails (the held Ca = 0.2, λ = 0.5 drop went unstable at t = 5.1 with
// slivers of 0.001–0.03 of the initial altitude). The tangential relaxation must keep the
// triangles from flattening: the bound below, a quarter of the initial shortest altitude,
// keeps the stiffness within 4 × that of the initial mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dynamics.hpp"
#include "io/case_file.hpp"
#include "time_stepper.hpp"

using namespace caps;
using namespace caps::bem;

namespace {

double shortest_altitude(const SurfaceMesh& m, const Points& x) {
  double a = INFINITY;
  for (const auto& t : m.tri) {
    const Vec3 &p = x[t[0]], &q = x[t[1]], &r = x[t[2]];
    const double twice_area = (q - p).cross(r - p).norm();
    const double longest = std::max({(q - p).norm(), (r - q).norm(), (p - r).norm()});
    a = std::min(a, twice_area / longest);
  }
  return a;
}

}  // namespace

TEST(DropMesh, HeldCa02Lambda05DropKeepsItsTrianglesFromFlattening) {
  // The standard suite's drop (642 nodes, Ca = 0.2, λ = 0.5, held at h = 1.5, adaptive step).
  // At relaxation rate 2 its shortest altitude fell below 0.01 of the initial one by t = 2.05.
  Case c;
  c.particle.type = "drop";
  c.particle.mesh_level = 3;
  c.particle.capillary = 0.2;
  c.particle.viscosity_ratio = 0.5;
  c.particle.h0 = 1.5;
  c.run.t_end = 3.0;
  c.run.output_interval = 0.05;
  const Dynamics d(c);
  TimeStepper stepper(d, true);
  const double a0 = shortest_altitude(d.mesh(), d.mesh().x);
  double ratio = 1.0;
  Evaluation e;
  d.evaluate(d.mesh().x, e, true);
  for (long k = 0; k < stepper.samples(); ++k)
    ASSERT_TRUE(stepper.advance(e, k * c.run.output_interval, (k + 1) * c.run.output_interval,
                                [&](const Evaluation&, const Points& xn, double, double) {
                                  ratio = std::min(ratio, shortest_altitude(d.mesh(), xn) / a0);
                                  return ratio >= 0.25;  // stop at the first sliver
                                }))
        << "t = " << (k + 1) * c.run.output_interval << ": shortest altitude " << ratio
        << " of the initial one";
  EXPECT_GE(ratio, 0.25);
}
