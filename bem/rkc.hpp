#pragma once
// Adaptive second-order Runge–Kutta–Chebyshev step (Sommeijer, Shampine & Verwer 1997, "RKC: an
// explicit solver for parabolic PDEs", J. Comput. Appl. Math. 88) for the autonomous node motion
// x' = w(x). The membrane's stiff modes have a nearly real spectrum (w = S·F with the single
// layer S symmetric positive and −∂F/∂x the energy Hessian), the case the Chebyshev stages are
// built for: s stages are stable for Δt ρ ≤ β(s) ≈ 0.65 s², so the stage count follows the
// stiffness (s ≈ √(Δt ρ/0.65)) while the error estimate alone sets Δt.
//   - Δt: local error estimate Est = 0.8 (xₙ − xₙ₊₁) + 0.4 Δt (wₙ + wₙ₊₁) in the RMS norm against
//     tolerance × scale (a length); the standard RKC controller (err^{1/3}, with history).
//   - ρ: the spectral radius of ∂w/∂x by a nonlinear power method on finite differences of w
//     (one evaluation per iteration), × 1.2; re-estimated every kRhoInterval steps and after a
//     rejection.
//   - Evaluations per step: s (the last one, at xₙ₊₁, is the next step's first: FSAL).
//   - A step within the tolerance may still be refused by the caller's stability check
//     (set_accept: the run's edge guard): ρ can grow between estimates faster than the error
//     estimate notices (a 2562-node Ca = 0.4 drop at h/a = 1.5 went unstable at t′ = 6.6). A
//     refused step is retried at half the length after a fresh ρ estimate, at most
//     kUnstableRetries times; the last try is returned for the caller's guard to judge.
#include <functional>
#include <utility>

#include "dynamics.hpp"

namespace caps::bem {

struct RkcStats {
  long steps = 0, rejected = 0, evaluations = 0, rho_estimates = 0, rho_evaluations = 0;
  long refused = 0;  // steps within the tolerance that the stability check refused (retried)
  int max_stages = 0;
  double rho = 0;  // the last spectral-radius estimate (with the 1.2 safety)
};

class Rkc {
 public:
  // eval(x, e): the evaluation at x into e (e.w = x'); e holds the previous stage's evaluation
  // on entry (a warm start for λ ≠ 1).
  using Eval = std::function<void(const Points& x, Evaluation& e)>;
  // accept(from, to, h): false refuses a step from `from` to `to` that met the tolerance.
  using Accept = std::function<bool(const Evaluation& from, const Evaluation& to, double h)>;
  // h0: the first trial step; max_stages: the most Chebyshev stages (2 = a two-stage RK2 whose
  // step the stability limit caps).
  Rkc(Eval eval, double tolerance, double scale, double h0, int max_stages = kMaxStages);
  // One accepted step of at most h_max from (e.x, e); on return e is the evaluation at the new
  // positions. Returns the step taken. Throws SolverError when the step collapses.
  double step(Evaluation& e, double h_max);
  void set_accept(Accept accept) { accept_ = std::move(accept); }
  const RkcStats& stats() const { return stats_; }
  double next_step() const { return h_; }

  static constexpr int kMaxStages = 200;     // round-off stays bounded (RKC is internally stable)
  static constexpr int kRhoInterval = 25;    // steps between spectral-radius estimates
  static constexpr double kMinStepFraction = 1e-6;  // of h0: below it the step has collapsed
  static constexpr int kUnstableRetries = 4;        // refused tries of one step: down to h/16

 private:
  void estimate_rho(const Evaluation& e);
  // The s-stage step of length h from e into out (out.x the new positions, evaluated).
  void stages(const Evaluation& e, double h, int s, Evaluation& out);
  double error_norm(const Evaluation& e, const Evaluation& next, double h) const;

  Eval eval_;
  Accept accept_;
  double tol_, scale_, h_, h0_;
  int max_stages_;
  double h_old_ = 0, err_old_ = 0;
  long since_rho_ = -1;  // steps since the last ρ estimate; < 0: none yet
  Points v_;             // the last dominant eigenvector estimate (power-method start)
  Evaluation y1_, y2_, work_;
  RkcStats stats_;
};

// A test ODE for Rkc: the right-hand side as a function of the positions alone.
Rkc::Eval rhs_only(std::function<void(const Points&, Points&)> f);

}  // namespace caps::bem
