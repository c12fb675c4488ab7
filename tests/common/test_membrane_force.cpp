// Element forces: exact gradient of the discrete energy, equilibrium, Laplace law, drops.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <omp.h>
#include <random>

#include "membrane/drop_tension.hpp"
#include "membrane/elastic_membrane.hpp"
#include "mesh/geometry.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_upkeep.hpp"

using namespace caps;

namespace {

Points randomly_deformed(const Points& x, double amp, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  Points y = x;
  for (auto& p : y) {
    p = Vec3(1.3 * p.x(), 0.8 * p.y(), p.z());  // a smooth stretch plus noise
    p += Vec3(u(gen), u(gen), u(gen));
  }
  return y;
}

std::vector<std::shared_ptr<const MembraneLaw>> laws() {
  return {make_law("neo-hookean", 1.0), make_law("skalak", 1.0, {{"C", 1.0}}),
          make_law("skalak", 1.0, {{"C", 10.0}}), make_law("evans-skalak", 1.0, {{"A", 3.0}}),
          make_law("mooney-rivlin", 1.0, {{"psi", 0.5}})};
}

void expect_gradient(const InterfaceForce& model, const Points& x, const std::string& what) {
  Points F;
  model.forces(x, F);
  const double h = 1e-6;
  double fmax = 0.0;
  for (const auto& f : F) fmax = std::max(fmax, f.norm());
  for (int n = 0; n < static_cast<int>(x.size()); n += 7)
    for (int d = 0; d < 3; ++d) {
      Points xp = x, xm = x;
      xp[n][d] += h;
      xm[n][d] -= h;
      const double dE = (model.energy(xp) - model.energy(xm)) / (2 * h);
      // Central differences: truncation O(h²) and cancellation ~ 1e-16 E/h.
      EXPECT_NEAR(F[n][d], -dE, 1e-6 * fmax) << what << " node " << n << " dir " << d;
    }
}

}  // namespace

TEST(MembraneForce, ForcesAreMinusEnergyGradient) {
  const SurfaceMesh m = icosphere(2);
  const Points y = randomly_deformed(m.x, 0.03, 7);
  for (const auto& law : laws()) expect_gradient(ElasticMembrane(m, law), y, std::string(law->name()));
  expect_gradient(DropTension(m, 2.5), y, "drop");
}

TEST(MembraneForce, ZeroInReferenceState) {
  const SurfaceMesh m = icosphere(3);
  for (const auto& law : laws()) {
    Points F;
    ElasticMembrane(m, law).forces(m.x, F);
    for (const auto& f : F) EXPECT_LT(f.norm(), 1e-13);
  }
}

TEST(MembraneForce, ZeroNetForceAndTorque) {
  const SurfaceMesh m = icosphere(3);
  const Points y = randomly_deformed(m.x, 0.02, 11);
  for (const auto& law : laws()) {
    Points F;
    ElasticMembrane(m, law).forces(y, F);
    Vec3 net = Vec3::Zero(), torque = Vec3::Zero();
    double scale = 0.0;
    for (std::size_t n = 0; n < y.size(); ++n) {
      net += F[n];
      torque += y[n].cross(F[n]);
      scale += F[n].norm();
    }
    EXPECT_LT(net.norm(), 1e-12 * scale) << law->name();
    EXPECT_LT(torque.norm(), 1e-12 * scale) << law->name();
  }
}

TEST(MembraneForce, InflatedSphereObeysLaplaceLaw) {
  // Uniform stretch λ of a sphere of radius a: isotropic tension τ(λ, λ), radius λa, so the
  // pressure jump Δp = 2τ/(λa). Discretely Δp ≈ |Σ F·n| / (deformed area); the error is the
  // discretisation error of the inscribed polyhedron and must shrink with the level.
  const double stretch = 1.2;
  for (const auto& law : laws()) {
    const double tau = law->tensions(stretch, stretch).t1;
    const double dp_exact = 2.0 * tau / stretch;
    double prev = 1.0;
    for (int level = 2; level <= 5; ++level) {
      const SurfaceMesh m = icosphere(level);
      Points y = m.x;
      for (auto& p : y) p *= stretch;
      Points F;
      ElasticMembrane(m, law).forces(y, F);
      double normal = 0.0;
      for (std::size_t n = 0; n < y.size(); ++n) normal += -F[n].dot(y[n].normalized());
      const double dp = normal / (4 * std::numbers::pi * stretch * stretch);
      const double err = std::abs(dp / dp_exact - 1.0);
      EXPECT_LT(err, prev) << law->name() << " level " << level;
      prev = err;
    }
    EXPECT_LT(prev, 2e-3) << law->name();
  }
}

TEST(MembraneForce, SphericalDropForceDensity) {
  // f = σ(∇·n)n = (2σ/a) n outward; the nodal force F = −f dA points inward. With mixed
  // Voronoi nodal areas the density converges pointwise at first order (error ratio ≈ 2 per
  // level, limited by the mesh's irregularity); with one-third areas only its mean converges
  // (at second order) while the valence-5 nodes stay ~15% off.
  const double sigma = 3.0, a = 1.5, f0 = 2 * sigma / a;
  double prev_max = 0.0, prev_mean = 0.0;
  for (int level = 2; level <= 6; ++level) {
    const SurfaceMesh m = icosphere(level, a);
    Points F;
    DropTension(m, sigma).forces(m.x, F);
    const auto Av = node_areas_voronoi(m, m.x);
    const auto Ab = node_areas(m, m.x);
    double worst = 0.0, mean = 0.0;
    for (int n = 0; n < m.num_nodes(); ++n) {
      const Vec3 nrm = m.x[n].normalized();
      worst = std::max(worst, (-F[n] / Av[n] - f0 * nrm).norm() / f0);
      mean += (-F[n] / Ab[n] - f0 * nrm).norm() / f0 / m.num_nodes();
    }
    if (level >= 4) {
      EXPECT_GT(prev_max / worst, 1.8) << "level " << level;
      EXPECT_GT(prev_mean / mean, 3.0) << "level " << level;
    }
    prev_max = worst;
    prev_mean = mean;
  }
  EXPECT_LT(prev_max, 0.01);
}

TEST(MembraneForce, SameForcesWithOneAndTwoThreads) {
  const SurfaceMesh m = icosphere(4);
  const Points y = randomly_deformed(m.x, 0.01, 3);
  for (const auto& law : laws()) {
    Points F1, F2;
    const ElasticMembrane mem(m, law);
    omp_set_num_threads(1);
    mem.forces(y, F1);
    omp_set_num_threads(2);
    mem.forces(y, F2);
    for (std::size_t n = 0; n < y.size(); ++n) EXPECT_EQ((F1[n] - F2[n]).norm(), 0.0);
  }
  Points D1, D2;
  const DropTension drop(m, 1.0);
  omp_set_num_threads(1);
  drop.forces(y, D1);
  omp_set_num_threads(2);
  drop.forces(y, D2);
  for (std::size_t n = 0; n < y.size(); ++n) EXPECT_EQ((D1[n] - D2[n]).norm(), 0.0);
  // The area is an OpenMP reduction: equal to rounding (its partial sums differ in order).
  omp_set_num_threads(1);
  const double E1 = drop.energy(y);
  omp_set_num_threads(2);
  const double E2 = drop.energy(y);
  EXPECT_NEAR(E1, E2, 1e-13 * E1);
  // The drop's mesh velocity (mesh/mesh_upkeep.hpp): one node per iteration, no reduction.
  Points u = randomly_deformed(m.x, 0.1, 5), W1, W2;
  omp_set_num_threads(1);
  drop_mesh_velocity(m, y, u, 10.0, W1);
  omp_set_num_threads(2);
  drop_mesh_velocity(m, y, u, 10.0, W2);
  for (std::size_t n = 0; n < y.size(); ++n) EXPECT_EQ((W1[n] - W2[n]).norm(), 0.0);
}
