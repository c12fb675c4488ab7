// The implicit base-flow advection (shear_helmholtz.hpp, flow_solver.hpp): the direct solver
// inverts its operator, the split-off term is exactly the Couette-linear part of the discrete
// advection, and the implicit step converges at second order in time to the same solution as the
// explicit one, with a step the explicit scheme's CFL limit does not allow.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "fft_solver.hpp"
#include "flow_solver.hpp"
#include "operators.hpp"
#include "shear_helmholtz.hpp"

using namespace caps::ft;

namespace {

constexpr double kPi = std::numbers::pi;

Field smooth_field(const Grid& g, Loc loc, double seed) {
  Field f(g, planes_of(g, loc));
  for (std::size_t m = 0; m < f.data.size(); ++m) f.data[m] = std::sin(seed * m + 0.3) + 0.2;
  if (loc == Loc::YFace) {  // walls carry nothing
    std::fill(f.data.begin(), f.data.begin() + g.plane(), 0.0);
    std::fill(f.data.end() - g.plane(), f.data.end(), 0.0);
  }
  return f;
}

double max_abs_diff(const Field& a, const Field& b) {
  double m = 0;
  for (std::size_t n = 0; n < a.data.size(); ++n) m = std::max(m, std::abs(a.data[n] - b.data[n]));
  return m;
}

double max_abs(const Field& a) {
  double m = 0;
  for (double x : a.data) m = std::max(m, std::abs(x));
  return m;
}

// Couette U_top y/L_y plus a discretely divergence-free disturbance from a streamfunction ψ on the
// x–y edges (ψ = 0 on the walls): u′ = δ_y ψ, v = −δ_x ψ, w = 0.
Velocity couette_plus_vortex(const Grid& g, double U_top, double A) {
  Velocity q(g);
  auto psi = [&](int i, int j, int k) {
    const double x = i * g.dx(), y = j * g.dy(), z = (k + 0.5) * g.dz();
    return A * std::sin(2 * kPi * x / g.Lx) * std::pow(std::sin(kPi * y / g.Ly), 2) *
           (1.0 + 0.5 * std::cos(2 * kPi * z / g.Lz));
  };
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i)
        q.u(i, j, k) = U_top * (j + 0.5) * g.dy() / g.Ly + (psi(i, j + 1, k) - psi(i, j, k)) / g.dy();
  for (int j = 1; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i)
        q.v(i, j, k) = -(psi(wrap(i + 1, g.nx), j, k) - psi(i, j, k)) / g.dx();
  return q;
}

}  // namespace

TEST(ShearHelmholtz, SolveInvertsTheOperator) {
  // A strong shear term (c U/Δx ≈ 30 a) and wall values: a wrong sign or a wrong U(y) of the
  // imaginary diagonal leaves a residual of the order of the shear term. The odd grid has planes
  // of 105 values (every second one off a 16-byte boundary) and no Nyquist column.
  const double a = 5.0, b = 0.5, c = 1.5, U_top = 10.0;
  for (const Grid& g : {Grid{24, 16, 8, 10.0, 10.0, 5.0}, Grid{15, 9, 7, 10.0, 10.0, 5.0}}) {
    for (Loc loc : {Loc::Centre, Loc::YFace}) {
      const double gb = loc == Loc::Centre ? 0.7 : 0.0, gt = loc == Loc::Centre ? -1.3 : 0.0;
      const Field f = smooth_field(g, loc, 0.173);
      Field x(g, planes_of(g, loc)), back(g, planes_of(g, loc));
      ShearHelmholtz solver(g, loc, U_top);
      solver.solve(a, b, c, f, x, gb, gt);
      apply_shear_operator(loc, a, b, c, U_top, x, back, gb, gt);
      EXPECT_LT(max_abs_diff(back, f), 1e-11 * max_abs(f))
          << (loc == Loc::Centre ? "centre " : "y-face ") << g.nx;
    }
  }
}

TEST(ShearHelmholtz, ReducesToTheFftSolverWithoutShear) {
  const Grid g{16, 12, 8, 4.0, 3.0, 2.0};
  for (Loc loc : {Loc::Centre, Loc::YFace}) {
    const Field f = smooth_field(g, loc, 0.091);
    Field x(g, planes_of(g, loc)), y(g, planes_of(g, loc));
    ShearHelmholtz(g, loc, 3.0).solve(2.0, 0.5, 0.0, f, x, 0.0, loc == Loc::Centre ? 1.0 : 0.0);
    FftSolver(g, loc, Bc::Dirichlet, Planning::Estimate).solve(2.0, 0.5, f, y, 0.0, loc == Loc::Centre ? 1.0 : 0.0);
    EXPECT_LT(max_abs_diff(x, y), 1e-12 * max_abs(y));
  }
}

TEST(ShearHelmholtz, SameResultWithOneTwoAndThreeThreads) {
  // 160 modes: blocks split unevenly between three threads. One and two threads take the
  // pipelined halves, three the split by planes and blocks of modes.
  const Grid g{30, 14, 10, 10.0, 10.0, 5.0};
  const int saved = omp_get_max_threads();
  for (Loc loc : {Loc::Centre, Loc::YFace}) {
    const Field f = smooth_field(g, loc, 0.057);
    std::vector<double> out[3];
    for (int nt : {1, 2, 3}) {
      omp_set_num_threads(nt);
      Field x(g, planes_of(g, loc));
      ShearHelmholtz(g, loc, 10.0).solve(4.0, 0.5, 0.7, f, x, 0.0, loc == Loc::Centre ? 2.0 : 0.0);
      out[nt - 1] = x.data;
    }
    EXPECT_EQ(out[0], out[1]);
    EXPECT_EQ(out[0], out[2]);
  }
  omp_set_num_threads(saved);
}

TEST(Operators, BaseAdvectionIsTheCouetteLinearPartOfAdvection) {
  // For u = U e_x + u′ divergence-free: N(u) = U δ₂ₓ u + U′ v̄ˣʸ e_x + N(u′) exactly (the identity
  // in shear_helmholtz.hpp), so N(u) − L_U u − U′ v̄ˣʸ − N(u′) vanishes to round-off.
  const Grid g{16, 12, 8, 8.0, 6.0, 4.0};
  const double U_top = 6.0, dUdy = U_top / g.Ly;
  const Velocity q = couette_plus_vortex(g, U_top, 0.4);
  Velocity qp = q;  // u′
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) qp.u(i, j, k) -= U_top * (j + 0.5) * g.dy() / g.Ly;
  Velocity N(g), Np(g);
  advection(q, N);
  advection(qp, Np);
  add_base_advection(q, U_top, -1.0, N);
  double worst = 0, scale = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) {
        const int im = wrap(i - 1, g.nx);
        const double vbar = 0.25 * (q.v(im, j, k) + q.v(i, j, k) + q.v(im, j + 1, k) + q.v(i, j + 1, k));
        worst = std::max({worst, std::abs(N.u(i, j, k) - dUdy * vbar - Np.u(i, j, k)),
                          std::abs(N.w(i, j, k) - Np.w(i, j, k))});
        if (j > 0) worst = std::max(worst, std::abs(N.v(i, j, k) - Np.v(i, j, k)));
        scale = std::max(scale, std::abs(N.u(i, j, k)));
      }
  EXPECT_GT(scale, 0.1);
  EXPECT_LT(worst, 1e-12 * scale * g.nx);
}

TEST(FlowSolver, ImplicitBaseAdvectionKeepsCouetteExact) {
  const Grid g{16, 12, 8, 4.0, 3.0, 2.0};
  FlowSolver fs(g, {0.05, 1.0, 3.0, BaseAdvection::Implicit});
  fs.set_couette();
  const Velocity f(g);
  for (int s = 0; s < 20; ++s) fs.step(0.05, f);
  double err = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) err = std::max(err, std::abs(fs.u.u(i, j, k) - 3.0 * (j + 0.5) / g.ny));
  EXPECT_LT(err, 1e-12);
  EXPECT_LT(max_abs_divergence(fs.u), 1e-11);
}

TEST(FlowSolver, ImplicitBaseAdvectionConvergesToTheExplicitSolutionAtSecondOrder) {
  // An inertial case (ρ = 1, cell Reynolds number U_top Δx ρ/μ = 6): a vortex carried by the
  // Couette flow for T = 1. Both schemes approximate the same semi-discrete equations, so the
  // implicit step at Δt = 0.1, 0.05, 0.025 (5.3, 2.7, 1.3 × the explicit scheme's automatic step
  // cfl Δx/U_top = 0.019) must converge at order 2 to an explicit run at Δt = 0.0005.
  const Grid g{16, 16, 8, 10.0, 10.0, 5.0};
  const double U_top = 10.0, T = 1.0;
  const Velocity f(g);
  auto run = [&](BaseAdvection base, double dt) {
    FlowSolver fs(g, {1.0, 0.1, U_top, base});
    fs.u = couette_plus_vortex(g, U_top, 0.5);
    const int n = static_cast<int>(std::lround(T / dt));
    for (int s = 0; s < n; ++s) fs.step(dt, f);
    return fs.u;
  };
  const Velocity ref = run(BaseAdvection::Explicit, 0.0005);
  std::vector<double> err;
  for (double dt : {0.1, 0.05, 0.025}) {
    const Velocity q = run(BaseAdvection::Implicit, dt);
    err.push_back(std::max({max_abs_diff(q.u, ref.u), max_abs_diff(q.v, ref.v), max_abs_diff(q.w, ref.w)}));
    EXPECT_LT(max_abs_divergence(q), 1e-9);
  }
  // Order 2 within 10 % (1.8): the sequence is asymptotic at these steps; the reference's own
  // error is (0.0005/0.025)² = 4e-4 of the finest one's.
  for (std::size_t m = 1; m < err.size(); ++m)
    EXPECT_GT(std::log2(err[m - 1] / err[m]), 1.8) << "errors " << err[m - 1] << ", " << err[m];
  EXPECT_LT(err.back(), 0.01);  // of a disturbance of amplitude ≈ 0.5
}

TEST(FlowSolver, ImplicitBaseAdvectionSameResultWithOneAndTwoThreads) {
  const Grid g{16, 12, 8, 4.0, 3.0, 2.0};
  Velocity f(g);
  for (std::size_t m = 0; m < f.u.data.size(); ++m) f.u.data[m] = std::sin(0.37 * m);
  for (std::size_t m = g.plane(); m + g.plane() < f.v.data.size(); ++m) f.v.data[m] = std::cos(0.11 * m);
  std::vector<double> result[2];
  const int saved = omp_get_max_threads();
  for (int nt : {1, 2}) {
    omp_set_num_threads(nt);
    FlowSolver fs(g, {0.05, 1.0, 3.0, BaseAdvection::Implicit});
    fs.set_couette();
    for (int s = 0; s < 5; ++s) fs.step(0.02, f);
    result[nt - 1] = fs.u.u.data;
    result[nt - 1].insert(result[nt - 1].end(), fs.u.v.data.begin(), fs.u.v.data.end());
    result[nt - 1].insert(result[nt - 1].end(), fs.p.data.begin(), fs.p.data.end());
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(result[0], result[1]);
}
