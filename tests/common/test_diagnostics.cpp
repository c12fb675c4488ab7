// Shape diagnostics, stresslets and the tank-treading tracker against exact geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "diagnostics/shape.hpp"
#include "diagnostics/stresslet.hpp"
#include "diagnostics/tank_treading.hpp"
#include "membrane/drop_tension.hpp"
#include "mesh/geometry.hpp"
#include "mesh/icosphere.hpp"

using namespace caps;

namespace {
// Ellipsoid with semi-axes (a, b, c) rotated by φ about z and centred at c0.
Points ellipsoid(const Points& unit, double a, double b, double c, double phi, const Vec3& c0) {
  const Mat3 R = Eigen::AngleAxisd(phi, Vec3::UnitZ()).toRotationMatrix();
  Points y;
  for (const auto& p : unit) y.push_back(c0 + R * Vec3(a * p.x(), b * p.y(), c * p.z()));
  return y;
}
}  // namespace

TEST(Shape, EllipsoidAxesDeformationAndInclination) {
  const double a = 1.4, b = 0.8, c = 0.9, phi = 0.35;
  const double D_exact = (a - b) / (a + b);
  double prev = 1.0;
  for (int level = 3; level <= 6; ++level) {
    const SurfaceMesh m = icosphere(level);
    const Points y = ellipsoid(m.x, a, b, c, phi, Vec3(2, 1.5, -1));
    const ShapeAxes s = shape_axes(y, m.tri);
    const double err = std::max({std::abs(s.L - a), std::abs(s.B - b), std::abs(s.W - c)});
    EXPECT_LT(err, prev) << "level " << level;
    prev = err;
    EXPECT_NEAR(s.phi, phi, 1e-10) << "symmetry fixes the axis direction exactly";
    EXPECT_NEAR(centroid(y, m.tri).x(), 2.0, 1e-12);
    EXPECT_NEAR(centroid(y, m.tri).y(), 1.5, 1e-12);
  }
  EXPECT_LT(prev, 2e-4);  // level 6: inscribed-polyhedron error ~ edge² ≈ 1e-3 × axis
  // D uses the two shear-plane axes even though the z axis (c = 0.9) lies between them.
  const SurfaceMesh m = icosphere(6);
  const ShapeAxes s = shape_axes(ellipsoid(m.x, a, b, c, phi, Vec3::Zero()), m.tri);
  EXPECT_NEAR(s.D, D_exact, 2e-4);
}

TEST(Shape, SimpleShearOfSphereGivesHalfTheShear) {
  // x → x + s y maps the sphere to an ellipsoid with shear-plane semi-axes the singular values
  // of F = [[1, s], [0, 1]]: L, B = √(1 + s²/2 ± s√(1 + s²/4)), tan 2φ = 2/s; D ≈ s/2.
  const SurfaceMesh m = icosphere(5);
  for (double s : {0.01, 0.1, 0.5}) {
    Points y = m.x;
    for (auto& p : y) p.x() += s * p.y();
    const ShapeAxes ax = shape_axes(y, m.tri);
    const double r = s * std::sqrt(1 + s * s / 4), L = std::sqrt(1 + s * s / 2 + r),
                 B = std::sqrt(1 + s * s / 2 - r);
    EXPECT_NEAR(ax.D, (L - B) / (L + B), 1e-3 * s);  // polyhedral error ~ 6e-4 relative
    EXPECT_NEAR(ax.phi, 0.5 * std::atan(2 / s), 1e-3);
  }
}

TEST(Shape, NegativeInclinationAndVolume) {
  const SurfaceMesh m = icosphere(5);
  const Points y = ellipsoid(m.x, 1.5, 0.7, 0.95, -0.6, Vec3::Zero());
  EXPECT_NEAR(shape_axes(y, m.tri).phi, -0.6, 1e-10);
  // An affine map scales the polyhedron's volume exactly by its determinant.
  EXPECT_NEAR(volume(y, m.tri), 1.5 * 0.7 * 0.95 * volume(m.x, m.tri), 1e-12);
}

TEST(Shape, NodeNormalsOfSphere) {
  const SurfaceMesh m = icosphere(4);
  const Points n = node_normals(m, m.x);
  for (int i = 0; i < m.num_nodes(); ++i) EXPECT_GT(n[i].dot(m.x[i]), 0.999);
}

TEST(Stresslet, SphericalDropHasNoTracelessStresslet) {
  const SurfaceMesh m = icosphere(4);
  Points F;
  DropTension(m, 1.0).forces(m.x, F);
  const Mat3 S = stresslet_membrane(m.x, F, centroid(m.x, m.tri));
  // The icosphere has the symmetry of the icosahedron, so the traceless part vanishes exactly.
  EXPECT_LT(S.norm(), 1e-12);
}

TEST(Stresslet, DropStretchedAlongXHasNegativeS22AndDriftsAway) {
  // Rosenkilde's identity (4.14): S^mem' = σ ∫ (δ − nn) dA. For a prolate drop along x the
  // normals lie mostly in y, z, so S₂₂ < 0 and (4.17) gives V_lat > 0 (away from the wall).
  const SurfaceMesh m = icosphere(5);
  const Points y = ellipsoid(m.x, 1.3, 0.88, 0.88, 0.0, Vec3(0, 2, 0));
  Points F;
  const double sigma = 2.0;
  DropTension(m, sigma).forces(y, F);
  const Mat3 S = stresslet_membrane(y, F, centroid(y, m.tri));
  EXPECT_LT(S(1, 1), 0.0);
  EXPECT_GT(stresslet_drift(S, 2.0).y(), 0.0);
  Mat3 R = Mat3::Zero();  // (4.14) on the same mesh, per-triangle normals
  for (const auto& t : m.tri) {
    const Vec3 nA = 0.5 * (y[t[1]] - y[t[0]]).cross(y[t[2]] - y[t[0]]);
    R += sigma * (nA.norm() * Mat3::Identity() - nA * nA.transpose() / nA.norm());
  }
  R = symmetric_traceless(R);
  EXPECT_LT((S - R).norm(), 2e-3 * R.norm());
  EXPECT_NEAR(S(0, 1), 0.0, 1e-12);
}

TEST(Stresslet, ViscosityRatioTermOfRigidRotationVanishes) {
  // u = ω × r is rigid: ∫ (u n + n u) dA = 0 on a closed surface; a pure strain is not.
  const SurfaceMesh m = icosphere(4);
  Points u;
  for (const auto& p : m.x) u.push_back(Vec3(0, 0, 1).cross(p));
  EXPECT_LT(stresslet_viscosity_ratio(m.x, m.tri, u, 5.0).norm(), 1e-12);
  for (auto& v : u) v = Vec3(0, 0, 0);
  Points e;  // u = E·x with E = diag(1, −1, 0): ∫(u n + n u) dA = 2 E V
  for (const auto& p : m.x) e.push_back(Vec3(p.x(), -p.y(), 0));
  const Mat3 S = stresslet_viscosity_ratio(m.x, m.tri, e, 3.0);
  EXPECT_NEAR(S(0, 0), -(1 - 3.0) * 2 * volume(m.x, m.tri), 1e-10);
}

TEST(Stresslet, DriftCoefficientIsNineOver64Pi) {
  Mat3 S = Mat3::Zero();
  S(1, 1) = -1.0;
  EXPECT_NEAR(stresslet_drift(S, 1.0).y(), 0.04476, 1e-5);  // not the seed's 0.4476
}

TEST(TankTreading, RigidRotationGivesTwoPiOverOmega) {
  // A sphere rotating rigidly at ω = γ̇/2 (clockwise) has period 4π/γ̇, the ε → 0 limit.
  const SurfaceMesh m = icosphere(3);
  const Vec3 c(0.5, 2, 0);
  Points x = m.x;
  for (auto& p : x) p += c;
  TankTreadingTracker tt(TankTreadingTracker::pick_marker(x, c));
  const double omega = 0.5, dt = 0.01;
  for (int k = 0; k <= 3000; ++k) {
    const Mat3 R = Eigen::AngleAxisd(-omega * k * dt, Vec3::UnitZ()).toRotationMatrix();
    Points y;
    for (const auto& p : m.x) y.push_back(c + R * p);
    tt.sample(k * dt, y, c);
  }
  ASSERT_EQ(tt.periods().size(), 2u);
  for (double T : tt.periods()) EXPECT_NEAR(T, 4 * std::numbers::pi, 1e-9);
}

TEST(TankTreading, HeldPeriodTimesTurnsAfterSteadiness) {
  // Rigid rotation at ω: with run.turns = 0 the point stops at the steady sample; with 1 it runs
  // on for one full turn timed from that sample (period 2π/ω), and drops never time a turn.
  const SurfaceMesh m = icosphere(2);
  const Vec3 c(0, 2, 0);
  const double omega = 0.5, dt = 0.01, t_steady = 3.0;
  auto at = [&](double t) {
    const Mat3 R = Eigen::AngleAxisd(-omega * t, Vec3::UnitZ()).toRotationMatrix();
    Points y;
    for (const auto& p : m.x) y.push_back(c + R * p);
    return y;
  };
  for (int turns : {0, 1}) {
    for (bool capsule : {true, false}) {
      HeldPeriod hp(turns, capsule, at(0), c);
      double t_stop = -1;
      for (int k = 0; k <= 3000 && t_stop < 0; ++k) {
        const double t = k * dt;
        if (hp.sample(t, at(t), c, std::abs(t - t_steady) < 0.5 * dt)) t_stop = t;
      }
      EXPECT_TRUE(hp.steady());
      if (turns == 0 || !capsule) {
        EXPECT_NEAR(t_stop, t_steady, 1e-9);
        EXPECT_TRUE(std::isnan(hp.period()));  // stopped before a full turn from t = 0
      } else {
        EXPECT_NEAR(hp.period(), 4 * std::numbers::pi, 1e-6);
        EXPECT_NEAR(t_stop, t_steady + 4 * std::numbers::pi, 2 * dt);
      }
    }
  }
}
