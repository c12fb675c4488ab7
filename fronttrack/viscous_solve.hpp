#pragma once
// Implicit variable-viscosity solve of the Crank–Nicolson predictor (λ ≠ 1):
//   (a − c ∇·[μ(∇ + ∇ᵀ)]₀) x = b,   a = ρ/Δt, c = ½,
// the subscript 0 meaning homogeneous wall values (the top wall's U is in b). The operator is SPD
// (viscosity.hpp), solved by preconditioned conjugate gradients. Preconditioner: the
// constant-coefficient problem (a − c μ_max ∇²_h) per velocity component, solved directly by
// FFT + Thomas (fft_solver.hpp); the preconditioned operator's spectrum then lies in about
// [μ_min/μ_max, 1], so the iteration count grows like √(μ_max/μ_min) ln(1/tol) and not with
// the grid (the step is never diffusion-limited: the solve is implicit at any Δt).
// Stopping test: ‖r‖₂ ≤ tol ‖b‖₂; since ‖A⁻¹‖ ≤ 1/a, the velocity error is then below
// tol ‖b‖/a ≈ tol ‖u‖ in the same norm. Inner products are summed plane by plane in a fixed
// order: the result is bitwise independent of the number of threads.
#include "fft_solver.hpp"
#include "grid.hpp"
#include "viscosity.hpp"

namespace caps::ft {

class ViscousSolve {
 public:
  explicit ViscousSolve(const Grid& g);
  // Solves for x, starting from the x given. Returns the number of iterations; throws
  // std::runtime_error if tol is not reached in max_iterations.
  int solve(double a, double c, const Viscosity& mu, const Velocity& b, Velocity& x, double tol,
            int max_iterations = 500);
  // y = (a − c ∇·τ₀) x.
  void apply(double a, double c, const Viscosity& mu, const Velocity& x, Velocity& y);
  double last_residual = 0.0;  // ‖r‖/‖b‖ at exit

 private:
  Grid g_;
  FftSolver pre_cell_, pre_face_;  // u, w (cell-centred in y) and v (y-faces)
  StressDivergence div_;
  Velocity r_, z_, p_, q_;
  std::vector<double> partial_;  // per-plane partial sums
  double dot(const Velocity& x, const Velocity& y);
};

}  // namespace caps::ft
