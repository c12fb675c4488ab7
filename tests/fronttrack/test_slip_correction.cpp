// The regularised membrane's tangential slip (slip_correction.hpp): (S1) against the front
// tracking's own spread, FFT Stokes solve and interpolation of a flat sheet, where the exact
// velocity is known; the correction's smoothed tangential load on a sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <tuple>

#include <omp.h>

#include "fft_solver.hpp"
#include "front_solver.hpp"
#include "io/case_file.hpp"
#include "laws/law.hpp"
#include "mesh/geometry.hpp"
#include "mesh/icosphere.hpp"
#include "slip_correction.hpp"
#include "spread_interp.hpp"

using namespace caps;
using namespace caps::ft;

namespace {

// A flat sheet of nodes at height Y, one per x–z cell (the kernels' partition of unity makes
// the spread load uniform in x and z), loaded by f per area along x, between walls at rest:
// the interpolated velocity minus the exact sheet velocity f Y (L − Y)/(μ L).
double sheet_slip(Kernel k, double Y, double f, double mu) {
  const Grid g{8, 64, 8, 0.5, 4.0, 0.5};
  const double d = g.dx();
  Points X, F;
  for (int i = 0; i < g.nx; ++i)
    for (int kz = 0; kz < g.nz; ++kz) {
      X.emplace_back((i + 0.3) * d, Y, (kz + 0.7) * d);
      F.emplace_back(f * d * d, 0.0, 0.0);
    }
  Velocity load(g), u(g);
  spread(g, X, F, load, k);
  FftSolver solve(g, Loc::Centre, Bc::Dirichlet, Planning::Estimate);
  solve.solve(0.0, mu, load.u, u.u);  // −μ ∇²u = f: steady Stokes, no pressure for this load
  Points U;
  interpolate(g, u, X, U, k);
  const double exact = f * Y * (g.Ly - Y) / (mu * g.Ly);
  double mean = 0.0;
  for (const auto& v : U) mean += v.x();
  return mean / static_cast<double>(U.size()) - exact;
}

}  // namespace

TEST(SlipCorrection, SheetSlipIsTheDiscreteSolversSlip) {
  // The discrete Stokes velocity of the smeared sheet is exactly piecewise linear with kinks at
  // the grid points, and the kernels reproduce linear functions, so (S1) holds to round-off at
  // every offset: a factor, the Δ or the 1/2 wrong fails by far more than the tolerance.
  const double f = 1.7, mu = 0.8, d = 4.0 / 64;
  for (Kernel k : {Kernel::Roma3, Kernel::Peskin4, Kernel::Bao6})
    for (int q = 0; q < 5; ++q) {
      const double Y = 2.0 + 0.2 * q * d + 0.05 * d;
      const double xi = Y / d - 0.5;  // u is cell-centred in y
      const double predicted = -f * d / (2.0 * mu) * sheet_slip_sum(k, xi - std::floor(xi));
      EXPECT_NEAR(sheet_slip(k, Y, f, mu), predicted, 1e-9 * f * d / mu)
          << "kernel " << static_cast<int>(k) << ", q " << q;
    }
}

TEST(SlipCorrection, MeanSlipOfTheKernels) {
  // The offset means quoted in slip_correction.hpp; wider kernels slip more.
  EXPECT_NEAR(sheet_slip_mean(Kernel::Roma3), 0.532, 0.0015);
  EXPECT_NEAR(sheet_slip_mean(Kernel::Peskin4), 0.762, 0.0015);
  EXPECT_NEAR(sheet_slip_mean(Kernel::Bao6), 0.905, 0.0015);
  const SlipCorrection s(icosphere(2), 0.1, 2.0, Kernel::Peskin4);
  EXPECT_DOUBLE_EQ(s.coefficient(), 0.1 * sheet_slip_mean(Kernel::Peskin4) / 4.0);
}

TEST(SlipCorrection, AddsTheSmoothedTangentialLoad) {
  // On the unit sphere with Δ = 0.1: a load per area t + p n, t = e_z × x (tangential, smooth)
  // and p = 3 (normal). The correction is c t, less the Gaussian average's inward pull
  // ≈ σ²/R² = 1 % (tolerance 3 %); the normal part contributes only through the mesh's
  // asymmetry about a node (tolerance 2 % of c p).
  const SurfaceMesh m = icosphere(4);
  const double c_mu = 1.0, d = 0.1, p = 3.0;
  const SlipCorrection s(m, d, c_mu, Kernel::Peskin4);
  std::vector<double> A(m.x.size(), 0.0);
  for (const auto& t : m.tri) {
    const double a3 = (m.x[t[1]] - m.x[t[0]]).cross(m.x[t[2]] - m.x[t[0]]).norm() / 6.0;
    for (int q = 0; q < 3; ++q) A[t[q]] += a3;
  }
  Points Ft(m.x.size()), Fn(m.x.size()), U(m.x.size(), Vec3::Zero()), Un(m.x.size(), Vec3::Zero());
  for (std::size_t n = 0; n < m.x.size(); ++n) {
    Ft[n] = A[n] * Vec3::UnitZ().cross(m.x[n]);
    Fn[n] = A[n] * p * m.x[n].normalized();
  }
  s.add(m.x, Ft, U);
  s.add(m.x, Fn, Un);
  double err_t = 0.0, err_n = 0.0;
  for (std::size_t n = 0; n < m.x.size(); ++n) {
    const Vec3 t = Vec3::UnitZ().cross(m.x[n]);
    if (t.norm() > 0.5) err_t = std::max(err_t, (U[n] - s.coefficient() * t).norm() / (s.coefficient() * t.norm()));
    err_n = std::max(err_n, Un[n].norm() / (s.coefficient() * p));
  }
  EXPECT_LT(err_t, 0.03);
  EXPECT_LT(err_n, 0.02);
}

TEST(SlipCorrection, RefusesBadArguments) {
  const SurfaceMesh m = icosphere(1);
  EXPECT_THROW(SlipCorrection(m, 0.0, 1.0, Kernel::Peskin4), std::invalid_argument);
  EXPECT_THROW(SlipCorrection(m, 0.1, -1.0, Kernel::Peskin4), std::invalid_argument);
  const SlipCorrection s(m, 0.1, 1.0, Kernel::Peskin4);
  Points F(m.x.size() - 1, Vec3::Zero()), U(m.x.size(), Vec3::Zero());
  EXPECT_THROW(s.add(m.x, F, U), std::invalid_argument);
}

TEST(SlipCorrection, VelocityHasNoVolumeRate) {
  // On a deformed mesh with an arbitrary load, Σ_n W_n·∂V/∂X_n = 0 (∂V/∂X_n is the node's summed
  // area vector, along node_normals): the correction moves the membrane along itself. Without
  // the final projection on the tangent plane the rate is of the order of Σ |W||∂V/∂X| (fails).
  const SurfaceMesh m = icosphere(3);
  Points X = m.x, F(m.x.size());
  for (std::size_t n = 0; n < X.size(); ++n) {
    X[n] = Vec3(1.3 * X[n].x(), 0.8 * X[n].y(), X[n].z()) + 0.01 * Vec3(std::sin(7.0 * n), 0, 0);
    F[n] = Vec3(std::cos(3.0 * n), std::sin(5.0 * n), 0.5) * 1e-3;
  }
  const SlipCorrection s(m, 0.15, 1.0, Kernel::Peskin4);
  const Points W = s.velocity(X, F), dV = node_area_vectors(m, X);
  double rate = 0.0, scale = 0.0;
  for (std::size_t n = 0; n < X.size(); ++n) rate += W[n].dot(dV[n]), scale += W[n].norm() * dV[n].norm();
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(std::abs(rate), 1e-12 * scale);
}

namespace {

const char* kHeldCapsule = R"(
[particle]
capillary = 0.3
mesh_level = 2
h0 = 2.5
[fronttrack]
domain = [8.0, 5.0, 4.0]
cells = [32, 20, 16]
)";

}  // namespace

TEST(FrontSlipCorrection, OneAndTwoThreadsGiveTheSameFront) {
  // The correction's smoothing is parallel over nodes, each summing its own neighbours in a
  // fixed order: the held front after 20 steps is the same bits with 1 and 2 threads, and it
  // differs from the uncorrected one.
  const Case c = parse_case(kHeldCapsule, "test");
  const int saved = omp_get_max_threads();
  Points X[3];
  for (int run = 0; run < 3; ++run) {
    omp_set_num_threads(run == 1 ? 2 : 1);
    ft::FrontSolver s(c);
    s.hold_height(true);
    s.set_slip_correction(run < 2);
    const double dt = s.automatic_dt();
    for (int n = 0; n < 20; ++n) s.step(dt);
    X[run] = s.X;
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(X[0], X[1]);
  EXPECT_NE(X[0], X[2]);
}

TEST(FrontSlipCorrection, StabilityLimitFollowsTheLongitudinalModulus) {
  // dt ≤ e σ²/(c M), M = K_s + G_s (front_solver.hpp), enters the membrane limit. The expected
  // values are written from the laws' small-strain moduli, not from area_modulus_ratio: NH,
  // M = 4G_s, with peskin4 (c = 0.381 Δ/μ) is 1.78 εΔ, just below the coupling limit;
  // Skalak C = 10, M = 22 G_s, is 0.32 εΔ. A limit that ignored K_s, or the law's C, fails.
  const double e = std::exp(1.0), cbar = 0.5 * sheet_slip_mean(Kernel::Peskin4);
  for (auto [law, C, M_over_G] : {std::tuple{"neo-hookean", 1.0, 4.0}, std::tuple{"skalak", 10.0, 22.0}}) {
    Case c = parse_case(kHeldCapsule, "test");
    c.particle.law = law;
    c.particle.law_parameters["C"] = C;
    ft::FrontSolver s(c);
    const double plain = s.membrane_dt_limit();
    s.set_slip_correction(true);
    const double d = s.flow().grid().dx(), G = s.particle().modulus();
    const double expected = e * d * d / (cbar * d * M_over_G * G);  // μ = 1
    EXPECT_NEAR(s.membrane_dt_limit(), std::min(plain, expected), 1e-9 * expected) << law;
    EXPECT_LT(s.membrane_dt_limit(), plain) << law;
  }
}
