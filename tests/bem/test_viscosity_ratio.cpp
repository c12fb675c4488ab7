// The λ ≠ 1 second-kind equation (viscous_velocity.hpp): λ = 1 against the single layer,
// GMRES convergence for λ ∈ [0.1, 10] with and without the volume-mode deflation, a rigid
// translation under uniform traction, drops against Taylor's D_T(λ), and the capsule's wall
// lift against λ. Level 2 (162 nodes) keeps the dynamic tests to seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "diagnostics/sample.hpp"
#include "diagnostics/stresslet.hpp"
#include "dynamics.hpp"
#include "io/case_file.hpp"
#include "mesh/icosphere.hpp"
#include "state_check.hpp"
#include "theory/theory.hpp"
#include "viscous_velocity.hpp"

using namespace caps;
using namespace caps::bem;

namespace {

constexpr double kPi = std::numbers::pi;

// One-third nodal areas.
std::vector<double> node_areas(const SurfaceMesh& m) {
  std::vector<double> A(m.num_nodes(), 0.0);
  for (const auto& t : m.tri) {
    const double a = 0.5 * (m.x[t[1]] - m.x[t[0]]).cross(m.x[t[2]] - m.x[t[0]]).norm();
    for (int k : t) A[k] += a / 3.0;
  }
  return A;
}

// A smooth load with normal and tangential parts, zero net force not required.
Points test_forces(const SurfaceMesh& m, const Vec3& c) {
  const std::vector<double> A = node_areas(m);
  Points F(m.num_nodes());
  for (int n = 0; n < m.num_nodes(); ++n) {
    const Vec3 r = m.x[n] - c, nh = r.normalized();
    F[n] = A[n] * (-(r.x() * r.y() + 0.5 * r.z() * r.z()) * nh + Vec3(r.z(), 0.3 * r.x(), -r.y()));
  }
  return F;
}

double max_norm(const Points& u) {
  double m = 0.0;
  for (const auto& v : u) m = std::max(m, v.norm());
  return m;
}

constexpr char kBaseCase[] = R"(
[particle]
type = "capsule"
law = "neo-hookean"
mesh_level = 2
h0 = 2.0

[flow]
wall = false

[run]
output_interval = 0.05
)";

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Heun steps at dt_factor × the automatic dt, one sample per output interval (as
// test_bem_physics.cpp).
std::vector<DiagnosticsSample> simulate(const Case& c, double t_end, bool hold_height,
                                        double dt_factor = 1.0) {
  const Dynamics d(c);
  Points x = d.mesh().x;
  const double interval = c.run.output_interval;
  const long per_sample =
      std::max(1L, static_cast<long>(std::ceil(interval / (dt_factor * automatic_dt(c, d.min_edge())) - 1e-9)));
  const double dt = interval / per_sample;
  const long steps = std::lround(t_end / dt);
  std::vector<DiagnosticsSample> out;
  Evaluation e;
  for (long k = 0; k <= steps; ++k) {
    const double t = k * dt;
    if (k == steps) d.evaluate(x, e, hold_height);
    else heun_step(d, x, dt, e, hold_height);
    check_state(c, d, e, t);
    if (k % per_sample != 0) continue;
    out.push_back(make_sample(t, d.mesh(), e.x, e.F, e.u, c.particle.viscosity_ratio, c.flow.shear_rate));
    if (getenv("VR_DEBUG")) {
      const auto st = viscous_solve_stats();
      double lmin = 1e9, lmax = 0;
      for (const auto& ed : d.mesh().edges()) { const double l = (x[ed[0]] - x[ed[1]]).norm(); lmin = std::min(lmin, l); lmax = std::max(lmax, l); }
      std::printf("  t = %.3f D = %.5f solves %ld its %ld max %d edges %.4f %.4f vol %.5f\n", t, out.back().D, st.solves, st.iterations, st.max_iterations, lmin, lmax, out.back().volume);
    }
  }
  return out;
}

double mean_D(const std::vector<DiagnosticsSample>& r, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (const auto& s : r)
    if (s.t >= t0 - 1e-9 && s.t <= t1 + 1e-9) sum += s.D, ++n;
  return n ? sum / n : NAN;
}

}  // namespace

TEST(ViscosityRatio, LambdaOneReproducesSingleLayer) {
  // At λ = 1 the operator is the identity: one GMRES step from any guess.
  const SurfaceMesh m = icosphere(2, 1.0, Vec3(0.2, 1.6, 0.0));
  const Points F = test_forces(m, Vec3(0.2, 1.6, 0.0));
  Points ref, u(m.num_nodes(), Vec3(1.0, -2.0, 0.5));  // a poor warm start
  SingleLayer(m, {true, 1.0, 1.0, 6}).velocity(m.x, F, ref);
  ViscousVelocityOptions o;
  const GmresResult r = ViscousVelocity(m, o).velocity(m.x, F, u);
  double err = 0.0;
  for (int n = 0; n < m.num_nodes(); ++n) err = std::max(err, (u[n] - ref[n]).norm());
  std::printf("lambda = 1: %d iterations, residual %.2e, max |u - u_SL| / max |u_SL| = %.2e\n",
              r.iterations, r.residual, err / max_norm(ref));
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.iterations, 1);
  EXPECT_LT(err, 10 * o.gmres.tol * max_norm(ref));
}

TEST(ViscosityRatio, GmresConvergesFromPointOneToTen) {
  // Level 3 sphere at h = 1.5 above the wall, shear plus a smooth load; tolerance 1e-8.
  // Without deflation the volume mode (eigenvalue λ of I − (1 − λ)K) slows λ < 1; with it the
  // counts stay flat. Measured iterations are printed (deflated / not).
  const Vec3 c(0.0, 1.5, 0.0);
  const SurfaceMesh m = icosphere(3, 1.0, c);
  const Points F = test_forces(m, c);
  for (double lambda : {0.1, 0.3, 3.0, 10.0}) {
    Points u[2];
    int its[2];
    for (int deflate = 1; deflate >= 0; --deflate) {
      ViscousVelocityOptions o;
      o.viscosity_ratio = lambda;
      o.deflate_volume = deflate != 0;
      const GmresResult r = ViscousVelocity(m, o).velocity(m.x, F, u[deflate]);
      EXPECT_TRUE(r.converged) << "lambda = " << lambda << ", deflate " << deflate;
      its[deflate] = r.iterations;
    }
    // Volume flux of the solution: ∫ u·n dS = 0 for both (deflation does not change the solution
    // beyond discretisation error).
    double flux = 0.0, diff = 0.0;
    const std::vector<double> A = node_areas(m);
    for (int n = 0; n < m.num_nodes(); ++n) {
      flux += u[1][n].dot((m.x[n] - c).normalized()) * A[n];
      diff = std::max(diff, (u[1][n] - u[0][n]).norm());
    }
    std::printf("lambda = %4.1f: iterations %d deflated, %d not; flux %.2e; max |u_d - u| / max |u| "
                "= %.2e\n", lambda, its[1], its[0], flux, diff / max_norm(u[1]));
    EXPECT_LE(its[1], 30) << "lambda = " << lambda;
    EXPECT_LT(std::abs(flux), 1e-2 * max_norm(u[1]));
    EXPECT_LT(diff, 2e-2 * max_norm(u[1]));
  }
}

TEST(ViscosityRatio, WarmStartSavesIterations) {
  const Vec3 c(0.0, 1.5, 0.0);
  const SurfaceMesh m = icosphere(2, 1.0, c);
  const Points F = test_forces(m, c);
  ViscousVelocityOptions o;
  o.viscosity_ratio = 5.0;
  const ViscousVelocity vv(m, o);
  Points u;
  const int cold = vv.velocity(m.x, F, u).iterations;
  Points x = m.x;  // a slightly moved surface, as after one time step
  for (auto& p : x) p.x() += 0.01 * p.y();
  const int warm = vv.velocity(x, F, u).iterations;
  Points u2;
  const int cold2 = vv.velocity(x, F, u2).iterations;
  std::printf("iterations: cold %d, cold (moved) %d, warm (moved) %d\n", cold, cold2, warm);
  EXPECT_LT(warm, cold2);
}

TEST(ViscosityRatio, UniformTractionTranslatesRigidlyAtAnyLambda) {
  // A uniform traction jump moves a drop of any λ as a rigid sphere, u = F/(6πμa): the
  // interior does not deform, so λ does not enter. Free space, level 3. The error is the single
  // layer's (λ = 1, measured 0.80%) plus the double layer's of the nearly uniform u.
  const double a = 0.8;
  const SurfaceMesh m = icosphere(3, a, Vec3(0, 5, 0));
  const std::vector<double> A = node_areas(m);
  const Vec3 Ftot(1.0, -0.5, 2.0), exact = Ftot / (6 * kPi * a);
  Points F(m.num_nodes());
  for (int n = 0; n < m.num_nodes(); ++n) F[n] = Ftot / (4 * kPi * a * a) * A[n];
  for (double lambda : {0.1, 1.0, 5.0}) {
    ViscousVelocityOptions o;
    o.wall = false, o.shear_rate = 0.0, o.viscosity_ratio = lambda;
    Points u;
    const GmresResult r = ViscousVelocity(m, o).velocity(m.x, F, u);
    double worst = 0.0;
    for (const auto& v : u) worst = std::max(worst, (v - exact).norm() / exact.norm());
    std::printf("lambda = %.1f: %d iterations, max relative error %.3e\n", lambda, r.iterations, worst);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(worst, 0.015);
  }
}

TEST(ViscosityRatio, SphericalDropInShearWithoutLoad) {
  // No traction jump, u∞ = γ̇ y e_x = γ̇ y_c e_x + Ω×(x − c) + E·(x − c): the exact surface
  // velocity is γ̇ y_c e_x + Ω×(x − c) + 5/(3 + 2λ) E·(x − c) (K[E·x] = (2/5) E·x on a sphere,
  // the classical Ca = ∞ deformation rate). Free space, level 3.
  const Vec3 c(0.1, 1.5, -0.2);
  const SurfaceMesh m = icosphere(3, 1.0, c);
  const Points F(m.num_nodes(), Vec3::Zero());
  const Mat3 E = (Mat3() << 0, 0.5, 0, 0.5, 0, 0, 0, 0, 0).finished();
  const Vec3 Om(0, 0, -0.5);
  for (double lambda : {0.1, 1.0, 5.0}) {
    ViscousVelocityOptions o;
    o.wall = false, o.viscosity_ratio = lambda;
    Points u;
    const GmresResult r = ViscousVelocity(m, o).velocity(m.x, F, u);
    double worst = 0.0;
    for (int n = 0; n < m.num_nodes(); ++n) {
      const Vec3 d = m.x[n] - c;
      const Vec3 exact = Vec3(c.y(), 0, 0) + Om.cross(d) + 5.0 / (3.0 + 2.0 * lambda) * E * d;
      worst = std::max(worst, (u[n] - exact).norm());
    }
    // S_vrat (4.12b) of this u: −μ(1 − λ) (8πa³/3) 5/(3 + 2λ) E (the rotation drops out).
    const Mat3 S = stresslet_viscosity_ratio(m.x, m.tri, u, lambda);
    const Mat3 S_exact = -(1.0 - lambda) * (8.0 * kPi / 3.0) * 5.0 / (3.0 + 2.0 * lambda) * E;
    std::printf("lambda = %.1f: %d iterations, max |u - exact| = %.3e, S_vrat12 = %.4f (exact %.4f)\n",
                lambda, r.iterations, worst, S(0, 1), S_exact(0, 1));
    EXPECT_LT(worst, 5e-3);
    EXPECT_NEAR(S(0, 1), S_exact(0, 1), 0.03 * std::abs(S_exact(0, 1)) + 1e-12);
    EXPECT_LT((S - S_exact).norm(), 0.03 * E.norm() * (8.0 * kPi / 3.0) * std::abs(1.0 - lambda) + 1e-12);
  }
}

TEST(ViscosityRatio, DropDeformationFollowsTaylor) {
  // Unbounded shear, Ca = 0.1, level 2, D averaged over t ∈ [3, 4] (relaxation time
  // (2λ+3)(19λ+16)/(40(1+λ)) Ca ≤ 0.6). Level 2 overestimates D by ≈ 10% at λ = 1 (measured
  // in test_bem_physics.cpp), so λ enters through D(λ)/D(1) against Taylor's
  // (16 + 19λ)/(16(1 + λ)) / (35/32).
  const std::vector<double> lambdas = {getenv("VR_L") ? atof(getenv("VR_L")) : 0.1, 1.0, 5.0};
  std::vector<double> D;
  reset_viscous_solve_stats();
  for (double lambda : lambdas) {
    const Case c = parse_case(kBaseCase, "test_viscosity_ratio",
                              {"particle.type=\"drop\"", "particle.capillary=0.1",
                               "particle.viscosity_ratio=" + num(lambda), std::string("particle.mesh_level=") + (getenv("VR_LEV") ? getenv("VR_LEV") : "2")});
    const auto r = simulate(c, 4.0, false, getenv("VR_DTF") ? atof(getenv("VR_DTF")) : 1.0);
    D.push_back(mean_D(r, 3.0, 4.0));
    const double DT = theory::taylor_deformation(0.1, lambda);
    std::printf("lambda = %.1f: D = %.5f, D_T = %.5f (%+.2f%%), S_vrat12 = %.4f\n", lambda, D.back(),
                DT, 100 * (D.back() / DT - 1), r.back().S_vrat(0, 1));
  }
  const ViscousSolveStats st = viscous_solve_stats();
  std::printf("GMRES: %ld solves, %.2f iterations on average, at most %d\n", st.solves,
              static_cast<double>(st.iterations) / std::max(1L, st.solves), st.max_iterations);
  for (std::size_t i = 0; i < lambdas.size(); ++i) {
    const double ratio = D[i] / D[1];
    const double taylor = theory::taylor_deformation(0.1, lambdas[i]) / theory::taylor_deformation(0.1, 1.0);
    std::printf("lambda = %.1f: D/D(1) = %.4f, Taylor %.4f\n", lambdas[i], ratio, taylor);
    EXPECT_NEAR(ratio, taylor, 0.03) << "lambda = " << lambdas[i];
    EXPECT_NEAR(D[i] / theory::taylor_deformation(0.1, lambdas[i]), 1.0, 0.15);
  }
}

TEST(ViscosityRatio, CapsuleWallLiftFallsWithLambda) {
  // Neo-Hookean capsule, ε = 0.1, centre held at h = 2 above the wall for t ≤ 2, level 2:
  // V_lat (last sample) must decrease with λ (paper (4.19)).
  std::vector<double> V;
  for (double lambda : {0.3, 1.0, 3.0}) {
    const Case c = parse_case(kBaseCase, "test_viscosity_ratio",
                              {"particle.capillary=0.1", "flow.wall=true",
                               "particle.viscosity_ratio=" + num(lambda)});
    const auto r = simulate(c, 2.0, true);
    V.push_back(r.back().vy);
    std::printf("lambda = %.1f: V_lat = %.6f, D = %.4f, S_vrat22 = %.5f\n", lambda, V.back(),
                r.back().D, r.back().S_vrat(1, 1));
    EXPECT_GT(V.back(), 0.0);
  }
  EXPECT_GT(V[0], V[1]);
  EXPECT_GT(V[1], V[2]);
}
