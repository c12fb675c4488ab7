// Time order of the variable-viscosity step (flow_solver.hpp, λ ≠ 1): the SemiImplicit scheme
// (μ₀ ≥ μ_max implicit, the remainder explicit on ũ = uⁿ + r(uⁿ − uⁿ⁻¹)) and, as the control, the
// exact Crank–Nicolson solve by conjugate gradients.
//
// A fixed viscosity blob of ratio λ (the same Viscosity for μⁿ and μⁿ⁺¹, so that the only time
// error is the scheme's) in a Couette flow with a divergence-free disturbance, driven by a body
// force oscillating in time, Re = ρ = 0.05 as in the physics runs. u(T) at Δt, Δt/2, Δt/4, Δt/8
// is compared with a run of the same scheme at Δt/64 (its error, (1/8)² of the finest one's, moves
// an observed order by < 0.02). Δt = T/64 is in the asymptotic range (measured: the orders of
// the velocity error are 1.99–2.02 at every pair for both schemes and λ = 5, 0.2; at Δt = T/16
// the SemiImplicit error is still 0.2 with |u| = 1.7 at λ = 5) and still stiff: μ₀ K Δt/ρ ≈ 60
// (λ = 5; 12 at λ = 0.2) for the shortest grid mode. Both schemes must tend to the same
// semi-discrete solution: their reference runs agree within the reference errors.
//
// The step's pressure belongs to the half step: pⁿ⁺¹ − pⁿ = φ − (μ/2)∇·u* is the Crank–Nicolson
// increment of p(t − Δt/2) (the body force enters at tⁿ⁺½ and the pressure balances it), so
// p(T) is compared with the reference's pressure at T − Δt/2. Read as p(T) it is first order
// (measured orders 1.05–1.17, with uniform μ as well; with uniform μ and the force taken at
// tⁿ⁺¹ instead, p(T) is second order and the velocity first). Without the pressure extrapolation
// (p̃ = pⁿ) the velocity stays second order, but at λ = 5 the half-step pressure is 12 times less
// accurate at T/512 and not yet asymptotic (orders 1.56–1.89): this test fails then too.
//
// Bound: each observed order ≥ 1.8, i.e. 2 less 10 %, the spread of a sequence that is
// asymptotic (the measured orders lie within 0.03 of 2 for the velocity, 2.06–2.74 for the
// half-step pressure). The bound fails a first-order scheme: with ũ = uⁿ (r = 0 in
// predict_variable) the lagged term ½(μ₀∇² − V)(u* − ũ) is O(Δt): the SemiImplicit velocity
// orders measured 0.87, 0.98, 1.06 (λ = 5) and 0.98, 1.03, 1.09 (λ = 0.2), the half-step pressure
// ≈ 1, and the two references 1.9e-4 apart; both tests fail.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "flow_solver.hpp"
#include "viscosity.hpp"

using namespace caps::ft;

namespace {

const Grid kGrid{16, 16, 8, 4.0, 2.0, 2.0};
constexpr double kT = 0.1, kRho = 0.05, kU = 1.0;
constexpr double kForce = 10.0, kOmega = 20.0;  // f ∝ sin(ω t): ω T = 2
constexpr int kCoarse = 64, kLevels = 4, kRefFactor = 64;  // Δt = T/64 … T/512, reference T/4096
constexpr double kMinOrder = 1.8;

// μ = 1 + (λ − 1) I with a smooth blob I of radius 0.6 and width 0.3 (≈ 2 cells) at the centre.
void blob_viscosity(Viscosity& mu, double lambda) {
  const Grid& g = kGrid;
  Field I(g, g.ny);
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) {
        const double x = (i + 0.5) * g.dx() - 0.5 * g.Lx, y = (j + 0.5) * g.dy() - 0.5 * g.Ly,
                     z = (k + 0.5) * g.dz() - 0.5 * g.Lz;
        I(i, j, k) = 0.5 * (1.0 - std::tanh((std::sqrt(x * x + y * y + z * z) - 0.6) / 0.3));
      }
  mu.set_from_indicator(I, 1.0, lambda);
}

// Couette flow plus (u, v) = (∂ψ/∂y, −∂ψ/∂x) of ψ = sin(2πx/L_x) sin²(πy/L_y)(1 + ½cos(2πz/L_z))
// at the xy edges: discretely divergence-free, v = 0 and ∂ψ/∂y = 0 on the walls.
void initial_state(FlowSolver& fs) {
  const Grid& g = kGrid;
  const double kx = 2 * std::numbers::pi / g.Lx, ky = std::numbers::pi / g.Ly,
               kz = 2 * std::numbers::pi / g.Lz;
  auto psi = [&](int i, int j, int k) {
    return std::sin(kx * i * g.dx()) * std::pow(std::sin(ky * j * g.dy()), 2) *
           (1.0 + 0.5 * std::cos(kz * (k + 0.5) * g.dz()));
  };
  fs.set_couette();
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) fs.u.u(i, j, k) += (psi(i, j + 1, k) - psi(i, j, k)) / g.dy();
  for (int j = 1; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i)
        fs.u.v(i, j, k) = -(psi((i + 1) % g.nx, j, k) - psi(i, j, k)) / g.dx();
}

// f(t) = F sin(ω t) sin(πy/L_y) (cos(2πz/L_z), 0, sin(2πx/L_x)): not divergence-free, so the
// pressure takes part of it.
void body_force(double t, Velocity& f) {
  const Grid& g = kGrid;
  const double kx = 2 * std::numbers::pi / g.Lx, ky = std::numbers::pi / g.Ly,
               kz = 2 * std::numbers::pi / g.Lz, s = kForce * std::sin(kOmega * t);
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) {
        const double a = s * std::sin(ky * (j + 0.5) * g.dy());
        f.u(i, j, k) = a * std::cos(kz * (k + 0.5) * g.dz());
        f.w(i, j, k) = a * std::sin(kx * (i + 0.5) * g.dx());
      }
}

struct Run {
  Velocity u{kGrid};
  std::vector<Field> p;  // p[b]: the pressure b steps before the end (b < keep)
};

Run integrate(double lambda, ViscousScheme scheme, int steps, int keep,
              BaseAdvection base = BaseAdvection::Explicit) {
  Viscosity mu(kGrid);
  blob_viscosity(mu, lambda);
  FlowSolver fs(kGrid, {kRho, 1.0, kU, base});
  fs.set_viscosity(&mu, &mu, 1e-12, scheme);
  initial_state(fs);
  Velocity f(kGrid);
  const double dt = kT / steps;
  Run run;
  run.p.assign(keep, fs.p);
  for (int n = 0; n < steps; ++n) {
    body_force((n + 0.5) * dt, f);  // the midpoint force of Crank–Nicolson
    fs.step(dt, f);
    if (steps - 1 - n < keep) run.p[steps - 1 - n] = fs.p;
  }
  run.u = fs.u;
  return run;
}

double max_diff(const Velocity& a, const Velocity& b) {
  double e = 0;
  for (auto [x, y] : {std::pair{&a.u, &b.u}, std::pair{&a.v, &b.v}, std::pair{&a.w, &b.w}})
    for (std::size_t m = 0; m < x->data.size(); ++m)
      e = std::max(e, std::abs(x->data[m] - y->data[m]));
  return e;
}

// max |a − b| with each field's mean removed (p is defined up to a constant).
double max_diff_zero_mean(const Field& a, const Field& b) {
  double d = 0;
  for (std::size_t m = 0; m < a.data.size(); ++m) d += a.data[m] - b.data[m];
  d /= static_cast<double>(a.data.size());
  double e = 0;
  for (std::size_t m = 0; m < a.data.size(); ++m)
    e = std::max(e, std::abs(a.data[m] - b.data[m] - d));
  return e;
}

struct Sequence {
  Velocity u_ref{kGrid};
  std::vector<double> err_u, err_p_half;
};

// The reference step's pressure approximates p(t − Δt_ref/2): p(T − Δt/2) is the mean of the
// reference pressures B and B − 1 steps before the end, B = (Δt/2)/Δt_ref.
Sequence measure(double lambda, ViscousScheme scheme, const char* name,
                 BaseAdvection base = BaseAdvection::Explicit) {
  const auto t0 = std::chrono::steady_clock::now();
  const int ref_steps = kCoarse * kRefFactor, B0 = kRefFactor / 2;
  Run ref = integrate(lambda, scheme, ref_steps, B0 + 1, base);
  Sequence s;
  s.u_ref = ref.u;
  for (int l = 0; l < kLevels; ++l) {
    const Run run = integrate(lambda, scheme, kCoarse << l, 1, base);
    const int B = B0 >> l;
    Field p_half = ref.p[B];
    for (std::size_t m = 0; m < p_half.data.size(); ++m)
      p_half.data[m] = 0.5 * (p_half.data[m] + ref.p[B - 1].data[m]);
    s.err_u.push_back(max_diff(run.u, ref.u));
    s.err_p_half.push_back(max_diff_zero_mean(run.p[0], p_half));
    const double full = max_diff_zero_mean(run.p[0], ref.p[0]);
    std::printf("%s lambda = %g dt = T/%d: |u − u_ref| = %.4e, |p − p_ref(T − dt/2)| = %.4e, "
                "|p − p_ref(T)| = %.4e\n",
                name, lambda, kCoarse << l, s.err_u.back(), s.err_p_half.back(), full);
  }
  std::printf("%s lambda = %g: %.1f s\n", name, lambda,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return s;
}

void expect_second_order(const std::vector<double>& err, const char* what) {
  for (std::size_t l = 0; l + 1 < err.size(); ++l) {
    const double order = std::log2(err[l] / err[l + 1]);
    std::printf("  %s order T/%d → T/%d: %.3f\n", what, kCoarse << l, kCoarse << (l + 1), order);
    EXPECT_GE(order, kMinOrder) << what << ", dt = T/" << (kCoarse << l);
  }
  // Far above round-off, so that the orders are the scheme's.
  EXPECT_GT(err.back(), 1e-9) << what;
}

}  // namespace

TEST(ViscousTimeOrder, SemiImplicitAndConjugateGradientAreSecondOrderAtLambda5) {
  const Sequence semi = measure(5.0, ViscousScheme::SemiImplicit, "SemiImplicit");
  expect_second_order(semi.err_u, "SemiImplicit velocity");
  expect_second_order(semi.err_p_half, "SemiImplicit pressure at t − dt/2");
  const Sequence cg = measure(5.0, ViscousScheme::ConjugateGradient, "ConjugateGradient");
  expect_second_order(cg.err_u, "ConjugateGradient velocity");
  expect_second_order(cg.err_p_half, "ConjugateGradient pressure at t − dt/2");
  // The same Δt → 0 limit: each reference is within (1/8)² of its finest run's error; twice that
  // bounds their distance.
  const double d = max_diff(semi.u_ref, cg.u_ref);
  std::printf("|u_ref(SemiImplicit) − u_ref(ConjugateGradient)| = %.3e\n", d);
  EXPECT_LT(d, 2.0 * (semi.err_u.back() + cg.err_u.back()) / 64.0);
}

TEST(ViscousTimeOrder, SemiImplicitIsSecondOrderAtLambdaFifth) {
  const Sequence semi = measure(0.2, ViscousScheme::SemiImplicit, "SemiImplicit");
  expect_second_order(semi.err_u, "SemiImplicit velocity");
  expect_second_order(semi.err_p_half, "SemiImplicit pressure at t − dt/2");
}

TEST(ViscousTimeOrder, SemiImplicitWithImplicitBaseAdvectionIsSecondOrderAtLambda5) {
  // The production combination: the Couette advection Crank–Nicolson inside the same solve
  // (flow_solver.hpp). Second order, and the same Δt → 0 limit as the explicit base advection.
  const Sequence imp = measure(5.0, ViscousScheme::SemiImplicit, "SemiImplicit+implicit base",
                               BaseAdvection::Implicit);
  expect_second_order(imp.err_u, "SemiImplicit (implicit base) velocity");
  const Sequence exp = measure(5.0, ViscousScheme::SemiImplicit, "SemiImplicit");
  const double d = max_diff(imp.u_ref, exp.u_ref);
  std::printf("|u_ref(implicit base) − u_ref(explicit base)| = %.3e\n", d);
  EXPECT_LT(d, 2.0 * (imp.err_u.back() + exp.err_u.back()) / 64.0);
}
