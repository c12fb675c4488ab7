// The adaptive Runge–Kutta–Chebyshev step (bem/rkc.hpp) against an exact solution, and the time
// stepper of a run (bem/time_stepper.hpp) on a stiff membrane that a fixed explicit step of
// the old automatic size cannot hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <omp.h>

#include "diagnostics/shape.hpp"
#include "dynamics.hpp"
#include "guards.hpp"
#include "io/case_file.hpp"
#include "io/solver_error.hpp"
#include "rkc.hpp"
#include "state_check.hpp"
#include "time_stepper.hpp"

using namespace caps;
using namespace caps::bem;

namespace {

// y₁' = y₂, y₂' = −y₁ (a rotation: |λ| = 1, imaginary) and y₃' = −k (y₃ − y₁) (stiff, real −k),
// on two "nodes" with different phases. Exact: y₁ = cos(t + φ), y₂ = −sin(t + φ),
// y₃ = α cos(t + φ) + β sin(t + φ) + C e^{−kt}, α = k²/(1 + k²), β = k/(1 + k²).
struct TestOde {
  double k;
  Points exact(double t) const {
    Points y;
    const double a = k * k / (1 + k * k), b = k / (1 + k * k);
    for (double phi : {0.0, 1.0}) {
      const double C = 0.0;  // on the slow manifold: RKC damps a stiff transient only weakly
      y.emplace_back(std::cos(t + phi), -std::sin(t + phi),
                     a * std::cos(t + phi) + b * std::sin(t + phi) + C * std::exp(-k * t));
    }
    return y;
  }
  Rkc::Eval eval() const {
    const double kk = k;
    return rhs_only([kk](const Points& y, Points& w) {
      w.resize(y.size());
      for (std::size_t n = 0; n < y.size(); ++n)
        w[n] = Vec3(y[n].y(), -y[n].x(), -kk * (y[n].z() - y[n].x()));
    });
  }
};

double max_error(const Points& a, const Points& b) {
  double e = 0;
  for (std::size_t n = 0; n < a.size(); ++n) e = std::max(e, (a[n] - b[n]).lpNorm<Eigen::Infinity>());
  return e;
}

struct Result {
  double error;
  RkcStats stats;
};

// Integrate to T with steps of at most h_max (tolerance: adaptive, or 1e30: fixed h_max).
Result integrate(const TestOde& ode, double T, double tol, double h0, double h_max) {
  Rkc rkc(ode.eval(), tol, 1.0, h0);
  Evaluation e;
  ode.eval()(ode.exact(0), e);
  double t = 0;
  while (t < T - 1e-12) t += rkc.step(e, std::min(h_max, T - t));
  return {max_error(e.x, ode.exact(T)), rkc.stats()};
}

}  // namespace

TEST(Rkc, SecondOrderWithStiffComponent) {
  // Fixed steps (the tolerance never rejects): the global error at T = 2 falls 4× per halving
  // of Δt, also with a stiff component k = 1e4 (Δt k up to 500: 20+ stages). Order 2 ± 0.25.
  const double T = 2.0;
  for (double k : {10.0, 1e4}) {
    const TestOde ode{k};
    std::vector<double> err;
    for (double h : {0.05, 0.025, 0.0125}) {
      const Result r = integrate(ode, T, 1e30, h, h);
      err.push_back(r.error);
      std::printf("k = %g, dt = %g: error %.3e, %ld evaluations, %d stages\n", k, h, r.error,
                  r.stats.evaluations, r.stats.max_stages);
    }
    for (int i = 0; i + 1 < 3; ++i) {
      const double order = std::log2(err[i] / err[i + 1]);
      EXPECT_NEAR(order, 2.0, 0.25) << "k = " << k << ", dt = " << 0.05 / (1 << i);
    }
  }
}

TEST(Rkc, ErrorFollowsTheToleranceAndStagesFollowTheStiffness) {
  // Error per step ∝ Δt³ held at tol gives a global error ∝ tol^{2/3}: the slope of log error
  // against log tol is 2/3 (0.45 .. 0.9 allowed). A Heun step would need Δt < 2/k (T k/2 steps
  // of two evaluations); RKC takes far longer steps with about √(1.54 Δt ρ) stages, and the
  // power method finds ρ = k (× 1.2).
  const TestOde ode{1e4};
  const double T = 2.0;
  std::vector<double> err;
  std::vector<long> evals;
  for (double tol : {1e-4, 1e-5, 1e-6}) {
    const Result r = integrate(ode, T, tol, 1e-4, 1.0);
    err.push_back(r.error), evals.push_back(r.stats.evaluations);
    std::printf("tol = %g: error %.3e, %ld steps (%ld rejected), %ld evaluations, rho %.4g\n", tol,
                r.error, r.stats.steps, r.stats.rejected, r.stats.evaluations, r.stats.rho);
    EXPECT_NEAR(r.stats.rho / (1.2 * ode.k), 1.0, 0.02);
    EXPECT_LT(r.stats.evaluations, 0.15 * (T * ode.k / 2) * 2);  // < 15% of Heun's evaluations
    EXPECT_LT(r.error, 100 * tol);
  }
  for (int i = 0; i + 1 < 3; ++i) {
    const double slope = std::log10(err[i] / err[i + 1]);
    EXPECT_GT(slope, 0.45) << i;
    EXPECT_LT(slope, 0.9) << i;
  }
}

namespace {

// A stiffness that grows along the solution, on the first node pair only: y₃' = −k(y₄)(y₃ − y₁),
// y₄' = 1, k = k₀ e^{g y₄}, with the rotation (y₁, y₂) as before (other pairs: k = 0). Between two ρ estimates (Rkc::kRhoInterval steps) k outgrows
// the last estimate, as a deforming drop mesh's stiffness outgrows it; a step whose stage count
// was set by the stale ρ amplifies the stiff mode. The fast part of a step is its change of
// y₃ − y₁ beyond the start velocity's share, the analogue of the run's edge guard.
struct GrowingStiffness {
  double k0, g;
  Rkc::Eval eval() const {
    const double kk = k0, gg = g;
    return rhs_only([kk, gg](const Points& y, Points& w) {
      w.resize(y.size());
      for (std::size_t n = 0; n < y.size(); n += 2) {
        const double k = n == 0 ? kk * std::exp(gg * y[n + 1].x()) : 0.0;
        w[n] = Vec3(y[n].y(), -y[n].x(), -k * (y[n].z() - y[n].x()));
        w[n + 1] = Vec3(1.0, 0.0, 0.0);
      }
    });
  }
  static double fast_change(const Evaluation& from, const Evaluation& to, double h) {
    double worst = 0;
    for (std::size_t n = 0; n < from.x.size(); n += 2) {
      const double d = (to.x[n].z() - to.x[n].x()) - (from.x[n].z() - from.x[n].x());
      const double foreseen = h * (from.w[n].z() - from.w[n].x());
      worst = std::max(worst, std::fmin(std::abs(d), std::abs(d - foreseen)));
    }
    return worst;
  }
};

}  // namespace

TEST(Rkc, StepRefusedByTheStabilityCheckIsRetriedAfterAFreshStiffnessEstimate) {
  // One stiff node pair among 1000: the RMS error norm dilutes its growing fast mode, as a few
  // unstable edges of a 2562-node drop mesh were diluted, so the tolerance alone lets unstable
  // steps through and the run collapses. With the check the accepted steps all pass it and the
  // stiff pair stays on its slow manifold (|y₃ − y₁| ≈ |y₂|/k ≤ 1e-3).
  const GrowingStiffness ode{1e3, 1.0};  // k grows 20× to T
  const double T = 3.0, tol = 1e-3, bound = 1e-2;
  auto run = [&](bool check, double& worst, double& off_manifold) {
    Rkc rkc(ode.eval(), tol, 1.0, 1e-3);
    if (check)
      rkc.set_accept([&](const Evaluation& a, const Evaluation& b, double h) {
        return GrowingStiffness::fast_change(a, b, h) <= bound;
      });
    Evaluation e;
    Points y0{Vec3(1, 0, 1), Vec3(0, 0, 0)};
    const int pairs = 1000;
    for (int n = 1; n < pairs; ++n) y0.insert(y0.end(), {Vec3(0.5, -0.8, 0.5), Vec3(0, 0, 0)});
    ode.eval()(y0, e);
    double t = 0;
    worst = 0, off_manifold = 0;
    while (t < T - 1e-12) {
      const Evaluation before = e;
      double h = 0;
      try {
        h = rkc.step(e, T - t);
      } catch (const SolverError&) {
        off_manifold = INFINITY;  // collapsed: blown up
        break;
      }
      t += h;
      worst = std::max(worst, GrowingStiffness::fast_change(before, e, h));
      off_manifold = std::max(off_manifold, std::abs(e.x[0].z() - e.x[0].x()));
      if (!(off_manifold < 1e3)) break;  // blown up
    }
    return rkc.stats();
  };
  double worst_on = 0, off_on = 0, worst_off = 0, off_off = 0;
  const RkcStats with = run(true, worst_on, off_on), without = run(false, worst_off, off_off);
  std::printf("with the check: %ld steps, %ld refused, %ld rejected, worst fast change %.3g, "
              "|y3 - y1| <= %.3g\nwithout: %ld steps, %ld rejected, worst %.3g, |y3 - y1| <= %.3g\n",
              with.steps, with.refused, with.rejected, worst_on, off_on, without.steps,
              without.rejected, worst_off, off_off);
  EXPECT_GT(with.refused, 0);
  EXPECT_LE(worst_on, bound);
  EXPECT_LT(off_on, 1e-3);
  // The scenario needs the check: without it a step passes that the check refuses, or the
  // stiff mode leaves the manifold (a collapsed run counts as off it).
  EXPECT_TRUE(worst_off > bound || !(off_off < 1e-3)) << worst_off << " " << off_off;
  EXPECT_EQ(without.refused, 0);
}

namespace {

Case stiff_membrane() {
  // Skalak C = 10 at ε = 0.1 (K_s = 21 G_s): the explicit step ε ℓ_min of a neo-Hookean
  // membrane is unstable for it (measured: an edge jump of 1.5e4 shortest edges in 4 steps).
  Case c;
  c.particle.mesh_level = 2;
  c.particle.h0 = 1.5;
  c.particle.capillary = 0.1;
  c.particle.law = "skalak";
  c.particle.law_parameters["C"] = 10.0;
  c.run.t_end = 1.0;
  c.run.output_interval = 0.05;
  return c;
}

// Runs c to t_end with the run's checks; the error message, empty when it held.
std::string run_to_end(const Case& c, double& D, long& evaluations) {
  const Dynamics d(c);
  TimeStepper stepper(d, false);
  const StepGuard guard(d);
  Evaluation e;
  d.evaluate(d.mesh().x, e);
  try {
    for (long k = 0; k < stepper.samples(); ++k)
      stepper.advance(e, k * c.run.output_interval, (k + 1) * c.run.output_interval,
                      [&](const Evaluation& ev, const Points& xn, double t, double dt) {
                        check_state(c, d, ev, t);
                        guard.check(ev, xn, t, dt);
                        return true;
                      });
  } catch (const SolverError& err) {
    return err.what();
  }
  D = shape_axes(e.x, d.mesh().tri).D;
  evaluations = stepper.evaluations();
  return {};
}

}  // namespace

TEST(RkcStepper, StiffMembraneRunsAdaptivelyWhereTheFixedStepBlowsUp) {
  Case c = stiff_membrane();
  const double automatic = Dynamics(c).automatic_dt();
  double D = 0;
  long evals = 0;
  c.bem.dt = automatic;  // the Heun step the automatic rule gives: unstable here
  const std::string fixed = run_to_end(c, D, evals);
  std::printf("fixed dt = %.4g: %s\n", automatic, fixed.c_str());
  EXPECT_NE(fixed, "");
  c.bem.dt = 0;  // adaptive
  const std::string adaptive = run_to_end(c, D, evals);
  std::printf("adaptive: %s D = %.4f, %ld evaluations\n", adaptive.c_str(), D, evals);
  EXPECT_EQ(adaptive, "");
  // A deformed shape, below the neo-Hookean 25ε/12 = 0.21: the stiff area modulus resists.
  EXPECT_GT(D, 0.02);
  EXPECT_LT(D, 0.21);
  // A stable fixed step (a fifth of the automatic one) needs five times its evaluations.
  c.bem.dt = 0.2 * automatic;
  double D_fixed = 0;
  long evals_fixed = 0;
  EXPECT_EQ(run_to_end(c, D_fixed, evals_fixed), "");
  std::printf("fixed dt = %.4g: D = %.4f, %ld evaluations\n", c.bem.dt, D_fixed, evals_fixed);
  EXPECT_NEAR(D, D_fixed, 0.01 * D_fixed);
}

TEST(RkcStepper, SameRunWithOneAndTwoThreads) {
  // A held, adaptive run with the wall: the stages, norms and the power method are serial and
  // the kernels' sums fixed in order, so the thread count changes no bit of the positions.
  Case c = stiff_membrane();
  c.run.t_end = 0.5;
  const Dynamics d(c);
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    TimeStepper stepper(d, true);
    Evaluation e;
    d.evaluate(d.mesh().x, e, true);
    for (long k = 0; k < stepper.samples(); ++k)
      stepper.advance(e, k * c.run.output_interval, (k + 1) * c.run.output_interval,
                      [](const Evaluation&, const Points&, double, double) { return true; });
    return std::make_pair(e.x, stepper.evaluations());
  };
  const int threads = omp_get_max_threads();
  const auto one = run(1), two = run(2);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.second, two.second);
  for (std::size_t n = 0; n < one.first.size(); ++n) ASSERT_EQ(one.first[n], two.first[n]) << n;
}
