#pragma once
// Incompressible Navier–Stokes on the MAC grid (constant ρ; uniform μ unless set), one step:
//   1. predictor, Crank–Nicolson viscosity and Adams–Bashforth-2 advection:
//        (ρ/Δt − (μ/2)∇²) u* = (ρ/Δt) uⁿ − ρ[(1 + r/2)Nⁿ − (r/2)Nⁿ⁻¹] − ∇pⁿ + (μ/2)∇²uⁿ + f,
//      r = Δtⁿ/Δtⁿ⁻¹, solved per component by FFT in x, z + tridiagonal in y (fft_solver.hpp);
//   2. projection: ∇²φ = (ρ/Δt)∇·u* (Neumann walls), u = u* − (Δt/ρ)∇φ;
//   3. pressure update in rotational form: pⁿ⁺¹ = pⁿ + φ − (μ/2)∇·u*.
// Walls: u = w = 0 at y = 0; u = U, w = 0 at y = L_y; v = 0 on both.
// Variable viscosity (λ ≠ 1, set_viscosity): the viscous term is the full ∇·[μ(∇u + ∇uᵀ)]
// (viscosity.hpp), Crank–Nicolson with each half at its own time level,
//   ½ ∇·[μⁿ⁺¹(∇u* + ∇u*ᵀ)] + ½ ∇·[μⁿ(∇uⁿ + ∇uⁿᵀ)],
// so that each velocity field meets the viscosity jump where its own interface is (μ of the
// midpoint front applied to uⁿ puts a spurious stress on a moving interface). The predictor is
// solved by preconditioned conjugate gradients (viscous_solve.hpp); the rotational pressure
// update uses the local cell-centre μⁿ⁺¹, pⁿ⁺¹ = pⁿ + φ − (μ/2)∇·u* (exact for uniform μ, a
// consistent O(Δt) pressure correction otherwise).
#include <memory>

#include "fft_solver.hpp"
#include "grid.hpp"
#include "operators.hpp"
#include "step_timers.hpp"
#include "viscosity.hpp"
#include "viscous_solve.hpp"

namespace caps::ft {

struct FluidProperties {
  double rho = 0.05;   // ρ = Re in the units of the notes
  double mu = 1.0;
  double U_top = 10.0; // top-wall speed γ̇ L_y
};

class FlowSolver {
 public:
  FlowSolver(const Grid& g, FluidProperties props);
  void set_couette();  // u = U y / L_y, v = w = 0, p = 0
  // Advances u, p by dt with the body-force density f (force per volume on the faces).
  void step(double dt, const Velocity& f);
  StepTimers timers;
  // Variable viscosity for the following steps: μⁿ and μⁿ⁺¹ of each step (nullptr: the uniform μ
  // of the properties). The objects must outlive their use; their values change between steps.
  void set_viscosity(const Viscosity* mu_n, const Viscosity* mu_np1, double tolerance = 1e-9);
  int last_viscous_iterations = 0;  // conjugate-gradient iterations of the last step (λ ≠ 1)

  const Grid& grid() const { return g_; }
  Velocity u;
  Field p;
  const FluidProperties& properties() const { return props_; }
  // State for checkpoints: the advection history and the previous step.
  Velocity N_prev;
  Field p_prev;  // λ ≠ 1: pⁿ⁻¹ of the pressure extrapolation
  double dt_prev = 0.0;
  bool have_history = false;

 private:
  Grid g_;
  FluidProperties props_;
  FftSolver solve_u_, solve_v_, solve_p_;
  Velocity N_, rhs_, lap_;
  Field div_, phi_, rhs_p_;
  AdvectionWork adv_work_;
  const Viscosity *mu_n_ = nullptr, *mu_ = nullptr;  // μⁿ, μⁿ⁺¹
  double viscous_tol_ = 1e-9;
  std::unique_ptr<ViscousSolve> viscous_solve_;
  std::unique_ptr<StressDivergence> stress_div_;
  void assemble_rhs(double a, double r, const Velocity& visc, const Velocity& f);
  void predict_uniform(double a, double r, const Velocity& f);
  void predict_variable(double a, double r, const Velocity& f);
};

}  // namespace caps::ft
