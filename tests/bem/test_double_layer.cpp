// The desingularised double layer K[u] = (1/(8π)) ∫ (u − u₀)·T·n dS (double_layer.hpp) with the
// vertex rule: fast kernel vs stress_blake.hpp, the identity PV∫ T·n dS = −4π δ at surface
// nodes, K of rigid-body motions (exactly 0) and of the sphere's normal (K[n] = n).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <omp.h>
#include <random>

#include "double_layer.hpp"
#include "mesh/icosphere.hpp"
#include "stress_blake.hpp"

using namespace caps;
using namespace caps::bem;

namespace {

constexpr double kPi = std::numbers::pi;

// Largest deviation over the nodes of (1/(8π)) Σ_{m ≠ i} T(x_m, x_i)·N_m from −I/2, the vertex
// rule of PV∫ T_ijk n_k dS = −4π δ_ij; reference tensors of stress_blake.hpp.
double pv_identity_error(const SurfaceMesh& m, bool wall) {
  const DoubleLayer K(m.tri, m.x, wall);
  const Points& N = K.vector_areas();
  double worst = 0.0;
  for (int i = 0; i < m.num_nodes(); ++i) {
    Mat3 S = Mat3::Zero();
    for (int n = 0; n < m.num_nodes(); ++n) {
      if (n == i) continue;
      const Tensor3 T = wall ? blake_T(m.x[n], m.x[i]) : stokeslet_stress(m.x[n] - m.x[i]);
      S += double_layer_matrix(T, N[n]);  // S(j, i) = Σ T_ijk N_k
    }
    worst = std::max(worst, (S / (8 * kPi) + 0.5 * Mat3::Identity()).norm());
  }
  return worst;
}

// max |K[u]| / max |u| for u = U + ω × (x − c).
double rigid_error(const SurfaceMesh& m, bool wall) {
  const Vec3 U(0.3, -1.0, 0.7), w(0.5, 0.8, -1.1), c = m.x[0];
  Points u(m.num_nodes()), Ku;
  double umax = 0.0;
  for (int n = 0; n < m.num_nodes(); ++n) {
    u[n] = U + w.cross(m.x[n] - c);
    umax = std::max(umax, u[n].norm());
  }
  DoubleLayer(m.tri, m.x, wall).apply(u, Ku);
  double worst = 0.0;
  for (const auto& v : Ku) worst = std::max(worst, v.norm());
  return worst / umax;
}

}  // namespace

TEST(DoubleLayer, FastImageKernelMatchesReference) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> r(-1, 1);
  for (int k = 0; k < 50; ++k) {
    const Vec3 x(r(gen), 1.5 + r(gen), r(gen)), y(r(gen), 1.2 + 0.5 * r(gen), r(gen));
    const Vec3 d(r(gen), r(gen), r(gen)), n(r(gen), r(gen), r(gen));
    Vec3 fast = Vec3::Zero();
    blake_image_T_apply(x.x(), x.y(), x.z(), y.x(), y.y(), y.z(), d.x(), d.y(), d.z(), n.x(), n.y(),
                        n.z(), fast.x(), fast.y(), fast.z());
    const Vec3 ref = double_layer_matrix(blake_image_T(x, y), n) * d;
    EXPECT_LT((fast - ref).norm(), 1e-12 * (1 + ref.norm()));
  }
}

TEST(DoubleLayer, PrincipalValueIdentityAtSurfaceNodes) {
  // Measured max ‖(1/8π)Σ T·N + I/2‖ (Frobenius), level 2 / 3: free space 0.119 / 0.063,
  // wall (sphere centre at h = 1.5) 0.137 / 0.068: first order, the vertex rule's O(h) loss of
  // the |T·n| = O(1/r) integrand on node i's own area. The operator integrates (u − u₀)·T·n,
  // whose integrand is bounded, so this error does not enter K (next tests: second order).
  double prev[2] = {1.0, 1.0};
  for (int level = 2; level <= 3; ++level) {
    for (int wall = 0; wall < 2; ++wall) {
      const SurfaceMesh m = icosphere(level, 1.0, Vec3(0.1, 1.5, -0.2));
      const double e = pv_identity_error(m, wall != 0);
      std::printf("level %d, %s: max PV-identity error %.3e\n", level, wall ? "wall" : "free", e);
      EXPECT_LT(e, 0.7 * prev[wall]);
      prev[wall] = e;
    }
  }
  EXPECT_LT(prev[0], 0.08);
  EXPECT_LT(prev[1], 0.08);
}

TEST(DoubleLayer, RigidBodyMotionIsAnnihilated) {
  // K[U + ω × x] = 0 exactly for the continuous surface (PV∫ u·T·n = −4π u₀ for rigid u, free
  // space and wall alike). In free space the vertex rule keeps it term by term: the
  // translation cancels in u − u₀ and (ω × r)·r = 0 in T·(ω × r) ∝ r (r·(ω × r)). The image part
  // converges at second order; measured max |K[u]|/max|u|, level 2 / 3: 5.0e-5 / 1.2e-5.
  double prev = 1.0;
  for (int level = 2; level <= 3; ++level) {
    const SurfaceMesh m = icosphere(level, 1.0, Vec3(0.1, 1.5, -0.2));
    const double ef = rigid_error(m, false), ew = rigid_error(m, true);
    std::printf("level %d: max |K[rigid]| / max |u| = %.3e (free), %.3e (wall)\n", level, ef, ew);
    EXPECT_LT(ef, 1e-14);
    EXPECT_LT(ew, 0.4 * prev);
    prev = ew;
  }
  EXPECT_LT(prev, 2e-5);
}

TEST(DoubleLayer, SphereNormalIsTheVolumeMode) {
  // Free space, sphere: (1/4π) PV∫ n·T·n dS = n, i.e. K[n] = n (eigenvalue +1 of the PV
  // operator, the mode deflated in viscous_velocity.hpp). Measured max |K[n] − n|, level 2 / 3:
  // 3.6e-2 / 1.0e-2 (second order).
  double prev = 1.0;
  for (int level = 2; level <= 3; ++level) {
    const SurfaceMesh m = icosphere(level, 0.8, Vec3(0.0, 2.0, 0.0));
    const DoubleLayer K(m.tri, m.x, false);
    Points n(m.num_nodes()), Kn;
    for (int i = 0; i < m.num_nodes(); ++i) n[i] = K.vector_areas()[i].normalized();
    K.apply(n, Kn);
    double worst = 0.0;
    for (int i = 0; i < m.num_nodes(); ++i) worst = std::max(worst, (Kn[i] - n[i]).norm());
    std::printf("level %d: max |K[n] - n| = %.3e\n", level, worst);
    EXPECT_LT(worst, 0.4 * prev);
    prev = worst;
  }
  EXPECT_LT(prev, 0.015);
}

TEST(DoubleLayer, SameResultWithOneAndTwoThreads) {
  const SurfaceMesh m = icosphere(2, 1.0, Vec3(0, 1.4, 0));
  Points u(m.num_nodes()), a, b;
  for (int n = 0; n < m.num_nodes(); ++n) u[n] = Vec3(m.x[n].y() * m.x[n].z(), -m.x[n].x(), 0.3);
  const DoubleLayer K(m.tri, m.x, true);
  omp_set_num_threads(1);
  K.apply(u, a);
  omp_set_num_threads(2);
  K.apply(u, b);
  for (int n = 0; n < m.num_nodes(); ++n) EXPECT_EQ((a[n] - b[n]).norm(), 0.0);
}

TEST(DoubleLayer, SphereStrainMode) {
  // Free space, sphere, u = E·x (E symmetric traceless): K[u] = (2/5) E·x (quadrature of the
  // continuous integral in polar coordinates about x₀, to 1e-7). It sets the instantaneous
  // velocity 5E·x/(3 + 2λ) of a spherical drop without traction jump: u − (1 − λ)K[u] = E·x.
  const Mat3 E = (Mat3() << 0.2, 0.5, 0.0, 0.5, -0.4, 0.3, 0.0, 0.3, 0.2).finished();
  double prev = 1.0;
  for (int level = 2; level <= 3; ++level) {
    const Vec3 c(0.3, 2.0, -0.1);  // K[const] = 0, so K[E·x] = (2/5) E·(x − c)
    const SurfaceMesh m = icosphere(level, 0.8, c);
    Points u(m.num_nodes()), Ku;
    for (int i = 0; i < m.num_nodes(); ++i) u[i] = E * m.x[i];
    DoubleLayer(m.tri, m.x, false).apply(u, Ku);
    double worst = 0.0, umax = 0.0;
    for (int i = 0; i < m.num_nodes(); ++i) {
      worst = std::max(worst, (Ku[i] - 0.4 * E * (m.x[i] - c)).norm());
      umax = std::max(umax, (E * (m.x[i] - c)).norm());
    }
    std::printf("level %d: max |K[Ex] - 0.4 E(x-c)| / max |E(x-c)| = %.3e\n", level, worst / umax);
    EXPECT_LT(worst, 0.4 * prev);
    prev = worst;
  }
}
