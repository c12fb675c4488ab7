// Navier–Stokes step: Couette flow exactly, the viscous decay of a shear mode at second order,
// the projection, and thread independence.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <omp.h>

#include "flow_solver.hpp"
#include "operators.hpp"

using namespace caps::ft;

namespace {
Velocity zero_force(const Grid& g) { return Velocity(g); }
}  // namespace

TEST(FlowSolver, CouetteFlowIsExact) {
  const Grid g{16, 12, 8, 4.0, 3.0, 2.0};
  FlowSolver fs(g, {0.05, 1.0, 3.0});
  fs.set_couette();
  const Velocity f = zero_force(g);
  for (int s = 0; s < 20; ++s) fs.step(0.01, f);
  double err = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) err = std::max(err, std::abs(fs.u.u(i, j, k) - 3.0 * (j + 0.5) / g.ny));
  EXPECT_LT(err, 1e-12);
  for (double x : fs.u.v.data) EXPECT_LT(std::abs(x), 1e-12);
  for (double x : fs.u.w.data) EXPECT_LT(std::abs(x), 1e-12);
  EXPECT_LT(max_abs_divergence(fs.u), 1e-11);
}

TEST(FlowSolver, ShearModeDecaysAtSecondOrder) {
  // u = A sin(π y/L_y), walls at rest: u(t) = A sin(π y/L_y) exp(−ν π² t/L_y²) exactly for the
  // continuum; advection vanishes identically. Halving dy and dt together must cut the error
  // by ≈ 4 (second order in space and time).
  const double rho = 1.0, mu = 0.5, T = 0.2, Ly = 1.0;
  double prev = 0;
  for (int ny : {8, 16, 32}) {
    const Grid g{4, ny, 4, 1.0, Ly, 1.0};
    FlowSolver fs(g, {rho, mu, 0.0});
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < g.nz; ++k)
        for (int i = 0; i < g.nx; ++i) fs.u.u(i, j, k) = std::sin(std::numbers::pi * (j + 0.5) / ny);
    const Velocity f = zero_force(g);
    const int steps = ny;  // dt ∝ dy
    for (int s = 0; s < steps; ++s) fs.step(T / steps, f);
    const double decay = std::exp(-mu / rho * std::numbers::pi * std::numbers::pi * T / (Ly * Ly));
    double err = 0;
    for (int j = 0; j < ny; ++j)
      err = std::max(err, std::abs(fs.u.u(0, j, 0) - decay * std::sin(std::numbers::pi * (j + 0.5) / ny)));
    if (prev > 0) {
      EXPECT_NEAR(prev / err, 4.0, 0.6) << "ny " << ny;
    }
    prev = err;
  }
  EXPECT_LT(prev, 2e-3);
}

TEST(FlowSolver, ProjectionRemovesDivergenceOfForcedFlow) {
  const Grid g{16, 12, 8, 4.0, 3.0, 2.0};
  FlowSolver fs(g, {0.05, 1.0, 3.0});
  fs.set_couette();
  Velocity f(g);
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) {
        f.u(i, j, k) = std::sin(2 * std::numbers::pi * i / g.nx) * (j + 1);
        if (j > 0) f.v(i, j, k) = std::cos(2 * std::numbers::pi * k / g.nz);
      }
  for (int s = 0; s < 5; ++s) fs.step(0.01, f);
  EXPECT_LT(max_abs_divergence(fs.u), 1e-10 * max_speed(fs.u) / g.dx());
}

TEST(FlowSolver, SameResultWithOneAndTwoThreads) {
  const Grid g{16, 12, 8, 4.0, 3.0, 2.0};
  Velocity f(g);
  for (std::size_t m = 0; m < f.u.data.size(); ++m) f.u.data[m] = std::sin(0.37 * m);
  for (std::size_t m = g.plane(); m + g.plane() < f.v.data.size(); ++m) f.v.data[m] = std::cos(0.11 * m);
  std::vector<double> result[2];
  for (int nt : {1, 2}) {
    omp_set_num_threads(nt);
    FlowSolver fs(g, {0.05, 1.0, 3.0});
    fs.set_couette();
    for (int s = 0; s < 5; ++s) fs.step(0.01, f);
    result[nt - 1] = fs.u.u.data;
    result[nt - 1].insert(result[nt - 1].end(), fs.u.v.data.begin(), fs.u.v.data.end());
    result[nt - 1].insert(result[nt - 1].end(), fs.p.data.begin(), fs.p.data.end());
  }
  omp_set_num_threads(2);
  double diff = 0, scale = 0;
  for (std::size_t m = 0; m < result[0].size(); ++m) {
    diff = std::max(diff, std::abs(result[0][m] - result[1][m]));
    scale = std::max(scale, std::abs(result[0][m]));
  }
  EXPECT_LE(diff, 1e-13 * scale);
}

TEST(Operators, AdvectionConvergesAtSecondOrder) {
  // u = sin(2πx/L_x) g(y), w = cos(2πz/L_z) g(y), v = 0: N_u = ∂(u²)/∂x + ∂(uw)/∂z and
  // N_w = ∂(uw)/∂x + ∂(w²)/∂z in closed form; the central scheme must converge at second order.
  const double Lx = 2.0, Ly = 1.0, Lz = 1.5, kx = 2 * std::numbers::pi / Lx, kz = 2 * std::numbers::pi / Lz;
  auto gy = [](double y) { return 1.0 + 0.5 * y; };
  double prev = 0;
  for (int n : {8, 16, 32}) {
    const Grid g{n, n, n, Lx, Ly, Lz};
    Velocity q(g), N(g);
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (int i = 0; i < n; ++i) {
          const double y = (j + 0.5) * g.dy();
          q.u(i, j, k) = std::sin(kx * i * g.dx()) * gy(y);
          q.w(i, j, k) = std::cos(kz * k * g.dz()) * gy(y);
        }
    advection(q, N);
    double err = 0;
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (int i = 0; i < n; ++i) {
          const double y = (j + 0.5) * g.dy(), G = gy(y);
          const double xu = i * g.dx(), zu = (k + 0.5) * g.dz();  // u point
          const double Nu = 2 * std::sin(kx * xu) * std::cos(kx * xu) * kx * G * G -
                            std::sin(kx * xu) * std::sin(kz * zu) * kz * G * G;
          const double xw = (i + 0.5) * g.dx(), zw = k * g.dz();  // w point
          const double Nw = std::cos(kx * xw) * kx * std::cos(kz * zw) * G * G -
                            2 * std::cos(kz * zw) * std::sin(kz * zw) * kz * G * G;
          err = std::max({err, std::abs(N.u(i, j, k) - Nu), std::abs(N.w(i, j, k) - Nw)});
        }
    for (double x : N.v.data) EXPECT_EQ(x, 0.0);
    if (prev > 0) {
      EXPECT_NEAR(prev / err, 4.0, 0.5) << "n " << n;
    }
    prev = err;
  }
}
