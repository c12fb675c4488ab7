// Physics of the boundary-element solver against closed-form theory (physics notes, "Theory to
// compare with"). Each test runs the solver for a few shear times on a 642-node mesh (seconds in
// Release); the suites are named BemPhysics* so slow builds (sanitizers) can skip them by regex.
// Measured numbers quoted below are from level 3 (642 nodes) unless said otherwise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "diagnostics/sample.hpp"
#include "diagnostics/shape.hpp"
#include "diagnostics/tank_treading.hpp"
#include "dynamics.hpp"
#include "io/case_file.hpp"
#include "mesh/geometry.hpp"
#include "state_check.hpp"
#include "theory/theory.hpp"

using namespace caps;
using namespace caps::bem;

namespace {

constexpr char kBaseCase[] = R"(
[particle]
type = "capsule"
law = "neo-hookean"
mesh_level = 3
h0 = 1.2

[flow]
wall = false

[run]
output_interval = 0.05
)";

Case make_case(const std::vector<std::string>& overrides) {
  return parse_case(kBaseCase, "test_bem_physics", overrides);
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

struct Trajectory {
  std::vector<DiagnosticsSample> samples;
  std::vector<double> periods;  // tank-treading periods (capsules)
};

// Steps like run_transient / run_quasi_steady: whole steps per output interval (dt at most the
// automatic one), one sample per interval from the evaluation at that time.
Trajectory simulate(const Case& c, double t_end, bool hold_height) {
  const Dynamics d(c);
  Points x = d.mesh().x;
  const double interval = c.run.output_interval;
  const long per_sample =
      std::max(1L, static_cast<long>(std::ceil(interval / d.automatic_dt() - 1e-9)));
  const double dt = interval / per_sample;
  const long steps = std::lround(t_end / dt);
  TankTreadingTracker tt(TankTreadingTracker::pick_marker(x, centroid(x, d.mesh().tri)));
  Trajectory out;
  Evaluation e;
  for (long k = 0; k <= steps; ++k) {
    const double t = k * dt;
    if (k == steps) d.evaluate(x, e, hold_height);
    else heun_step(d, x, dt, e, hold_height);
    check_state(c, d, e, t);  // throws SolverError on instability
    if (k % per_sample != 0) continue;
    out.samples.push_back(make_sample(t, d.mesh(), e.x, e.F, e.u, c.particle.viscosity_ratio,
                                      c.flow.shear_rate));
    const auto& s = out.samples.back();
    if (!c.is_drop()) tt.sample(t, e.x, Vec3(s.xc, s.yc, s.zc));
  }
  out.periods = tt.periods();
  return out;
}

double mean_D(const Trajectory& r, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (const auto& s : r.samples)
    if (s.t >= t0 - 1e-9 && s.t <= t1 + 1e-9) sum += s.D, ++n;
  EXPECT_GT(n, 0);
  return sum / n;
}

}  // namespace

TEST(BemPhysicsCapsule, SmallDeformationMatchesTheory) {
  // Steady D averaged over t ∈ [3, 4] vs D = 25ε/12 (neo-Hookean, leading order).
  // Measured D/ε: 2.0107 (ε = 0.1), 2.0869 (0.05), 2.0931 (0.025), 2.0847 (0.0125); deviations
  // −3.5%, +0.17%, +0.47%, +0.07%. Level 4 at ε = 0.05 differs from level 3 by 0.14% (t ≤ 1.25,
  // before level 4 develops a membrane-compression excursion); at level 3, D oscillates by up to
  // ±0.4% about its plateau for t ≤ 4 as the mesh tank-treads. Tolerance 1.5% covers both plus the
  // finite-ε correction, ≤ 0.9% at ε = 0.05 scaled as ε² from ε = 0.1 (flow reversal is a mirror
  // image, so D/ε has no O(ε) term).
  struct Point {
    double eps, dev;
  };
  std::vector<Point> pts;
  for (double eps : {0.1, 0.05, 0.025}) {
    const Case c = make_case({"particle.capillary=" + num(eps)});
    const double D = mean_D(simulate(c, 4.0, false), 3.0, 4.0);
    const double Dth = theory::capsule_small_deformation(eps, "neo-hookean");
    pts.push_back({eps, D / Dth - 1.0});
    std::printf("eps = %.3f: D = %.6f, D/eps = %.4f, theory %.4f, deviation %+.3f%%\n", eps, D,
                D / eps, Dth / eps, 100 * pts.back().dev);
  }
  EXPECT_LT(std::abs(pts[1].dev), 0.015);
  EXPECT_LT(std::abs(pts[2].dev), 0.015);
  // The finite-ε correction must shrink as ε decreases. Between 0.05 and 0.025 the measured
  // deviations (0.17%, 0.47%) differ by less than the level-3 oscillation, so the ordering is
  // checked against ε = 0.1, where the correction (−3.5%) stands well above the mesh error.
  EXPECT_LT(std::abs(pts[1].dev), 0.5 * std::abs(pts[0].dev));
  EXPECT_LT(std::abs(pts[2].dev), 0.5 * std::abs(pts[0].dev));
}

TEST(BemPhysicsDrop, DeformationApproachesTaylor) {
  // Steady D averaged over t ∈ [2, 3] (relaxation time 35·5/80 Ca ≤ 0.22) vs D_T = 35Ca/32.
  // Measured deviation from D_T at mesh relaxation rate 10γ̇: level 2 +5.92% (Ca = 0.1),
  // +10.40% (0.05); level 3 +3.00%, +4.44%; level 4 +1.35%, +1.60% (at rate 2γ̇: +10.0%,
  // +16.8%; +3.97%, +5.93%; level 4 at Ca = 0.1 about +1.5%). Level 3 is held to 8%, and it
  // must be closer to D_T than level 2 at both Ca. No ratio between the levels is asserted: the
  // deviation holds the O(Ca²) finite-Ca part, which does not fall with the mesh, so its ratio
  // says little about the order (the former 2×, taken from the measured 2.5–2.8× at rate 2γ̇,
  // failed at 1.97× when the relaxation rate moved). The deviation is not compared across
  // Ca: the mesh error grows with σ = 1/Ca (a sphere at rest shows |u| up to 7.8e-4 σ at level 3)
  // and hides the O(Ca²) finite-Ca correction.
  for (double Ca : {0.1, 0.05}) {
    const double DT = theory::taylor_deformation(Ca, 1.0);
    double dev[2];
    for (int level : {2, 3}) {
      const Case c = make_case({"particle.type=\"drop\"", "particle.capillary=" + num(Ca),
                                "particle.mesh_level=" + std::to_string(level)});
      const double D = mean_D(simulate(c, 3.0, false), 2.0, 3.0);
      dev[level - 2] = D / DT - 1.0;
      std::printf("Ca = %.2f, level %d: D = %.6f, D_T = %.6f, deviation %+.2f%%\n", Ca, level, D,
                  DT, 100 * dev[level - 2]);
    }
    EXPECT_LT(std::abs(dev[1]), 0.08) << "Ca = " << Ca;
    EXPECT_LT(std::abs(dev[1]), std::abs(dev[0])) << "Ca = " << Ca;
  }
}

TEST(BemPhysicsCapsule, TankTreadingPeriodNearSmallDeformationTheory) {
  // ε = 0.05, samples every 0.05 over t ∈ [0, 14]: one full turn of the top marker (the first
  // period includes the start from rest). Measured: 12.843 (+2.2% from 4π); level 2: 12.781
  // (+1.7%). The excess is the finite-ε lengthening of the period; tolerance 4%.
  const Case c = make_case({"particle.capillary=0.05"});
  const Trajectory r = simulate(c, 14.0, false);
  ASSERT_FALSE(r.periods.empty());
  const double T = r.periods.front();
  const double T0 = theory::small_deformation_tank_treading_period(1.0);
  std::printf("tank-treading period %.4f (theory 4pi = %.4f, %+.2f%%)\n", T, T0, 100 * (T / T0 - 1));
  EXPECT_NEAR(T / T0, 1.0, 0.04);
}

TEST(BemPhysicsWall, LateralVelocityFollowsStressletDrift) {
  // ε = 0.1, centre held at h = 2 and 3 for t ≤ 3 (quasi-steady mode); V_lat from the last
  // sample (still rising by 1% per 0.5 at h = 3). Measured, level 3 (level 2 in brackets):
  //   V(2) = 0.02235 (0.02214), V(3) = 0.01053 (0.01043);
  //   V(2)/V(3) = 2.124 (2.122) vs 9/4: −5.6%, the O(a/h) correction to the far field;
  //   V / (−(9/(64π)) S22/h²) = 0.745 at h = 2, 0.870 (0.872) at h = 3, consistent with a
  //   relative correction ≈ −0.4 a/h. Tolerances: 10% on the ratio, 20% on the drift at h = 3.
  double v[2], drift[2];
  for (int i = 0; i < 2; ++i) {
    const double h = 2.0 + i;
    const Case c = make_case({"particle.capillary=0.1", "flow.wall=true", "particle.h0=" + num(h)});
    const Trajectory r = simulate(c, 3.0, true);
    const DiagnosticsSample& s = r.samples.back();
    v[i] = s.vy;
    drift[i] = theory::stresslet_lateral_velocity(s.S_mem(1, 1), s.yc);
    std::printf("h = %.1f: V_lat = %.6f, stresslet drift %.6f, D = %.4f\n", h, v[i], drift[i], s.D);
    EXPECT_GT(v[i], 0.0) << "h = " << h;  // away from the wall
  }
  EXPECT_NEAR(v[0] / v[1], 9.0 / 4.0, 0.10 * 9.0 / 4.0);
  EXPECT_NEAR(v[1], drift[1], 0.20 * std::abs(drift[1]));
}

TEST(BemPhysicsWall, CentroidVelocityIsTheCentroidRate) {
  // V_lat above is make_sample's V, which must be d(x_c)/dt for nodes moving with u, also while
  // the discrete volume drifts (V̇/V ≈ −1e-3 here; the form (1/V)∫ x (u·n) dA is off by x_c V̇/V,
  // 28% of V_lat at h = 3). Reference: central difference of the centroid along u, error
  // O(δ²) + roundoff/δ ≈ 1e-10 for δ = 1e-5.
  const Case c = make_case({"particle.capillary=0.1", "flow.wall=true", "particle.h0=3"});
  const Dynamics d(c);
  const auto& tri = d.mesh().tri;
  Points x = d.mesh().x;
  const double dt = d.automatic_dt();
  Evaluation e;
  for (int k = 0; k < 100; ++k) heun_step(d, x, dt, e, true);  // deformed: D ≈ 0.20
  d.evaluate(x, e, true);
  const DiagnosticsSample s = make_sample(100 * dt, d.mesh(), e.x, e.F, e.u, 1.0, 1.0);
  const double delta = 1e-5;
  Points xp = e.x, xm = e.x;
  for (std::size_t n = 0; n < xp.size(); ++n) xp[n] += delta * e.u[n], xm[n] -= delta * e.u[n];
  const Vec3 rate = (centroid(xp, tri) - centroid(xm, tri)) / (2 * delta);
  std::printf("D = %.4f, V = (%.8f, %.8f), centroid rate (%.8f, %.8f)\n", s.D, s.vx, s.vy,
              rate.x(), rate.y());
  EXPECT_NEAR(s.vx, rate.x(), 1e-8);
  EXPECT_NEAR(s.vy, rate.y(), 1e-8);
}

TEST(BemPhysicsStability, AutomaticStepStaysSmooth) {
  // ε = 0.1, 200 steps at automatic_dt. Measured limit: stable for 400 steps at 1.6× the
  // automatic step, unstable within 155 steps at 1.7× (the same at ε = 0.05). A stable run keeps
  // the largest edge velocity gradient |Δw|/|Δx| at 1.0 (the shear) and the largest one-ring
  // Laplacian of x within 1.23× its initial value (1.28× after 400 steps); an unstable one
  // exceeds 10³ in both. D at t = 2.77 was 0.2005 (D/ε as in the first test: −3.5%); the
  // volume drifted −0.21%.
  const Case c = make_case({"particle.capillary=0.1"});
  const Dynamics d(c);
  const SurfaceMesh& m = d.mesh();
  auto roughness = [&](const Points& p) {
    double r = 0.0;
    for (int n = 0; n < m.num_nodes(); ++n) {
      Vec3 mean = Vec3::Zero();
      for (int k : m.neighbours(n)) mean += p[k];
      r = std::max(r, (mean / static_cast<double>(m.neighbours(n).size()) - p[n]).norm());
    }
    return r;
  };
  Points x = m.x;
  const double r0 = roughness(x), v0 = volume(x, m.tri);
  const double dt = d.automatic_dt();
  double grad = 0.0, rough = 0.0;
  Evaluation e;
  for (int k = 0; k < 200; ++k) {
    heun_step(d, x, dt, e, false);
    ASSERT_NO_THROW(check_state(c, d, e, k * dt)) << "step " << k;
    for (const auto& p : x) ASSERT_TRUE(p.allFinite()) << "step " << k;
    for (const auto& ed : m.edges())
      grad = std::max(grad, (e.w[ed[0]] - e.w[ed[1]]).norm() / (e.x[ed[0]] - e.x[ed[1]]).norm());
    rough = std::max(rough, roughness(x) / r0);
  }
  const double D = shape_axes(x, m.tri).D, dv = volume(x, m.tri) / v0 - 1.0;
  std::printf("dt = %.5f: max edge gradient %.3f, roughness %.3f, D = %.4f, volume change %.2e\n",
              dt, grad, rough, D, dv);
  EXPECT_LT(grad, 2.0);
  EXPECT_LT(rough, 2.0);
  EXPECT_LT(std::abs(dv), 0.01);
  EXPECT_NEAR(D, theory::capsule_small_deformation(0.1, "neo-hookean"), 0.03);
}
