#pragma once
// Incompressible Navier–Stokes on the MAC grid (constant ρ; uniform μ unless set), one step:
//   1. predictor, Crank–Nicolson viscosity and Adams–Bashforth-2 advection:
//        (ρ/Δt − (μ/2)∇²) u* = (ρ/Δt) uⁿ − ρ[(1 + r/2)Nⁿ − (r/2)Nⁿ⁻¹] − ∇pⁿ + (μ/2)∇²uⁿ + f,
//      r = Δtⁿ/Δtⁿ⁻¹, solved per component by FFT in x, z + tridiagonal in y (fft_solver.hpp),
//      as φ = u* + uⁿ (no explicit Laplacian; predict_uniform);
//   2. projection: ∇²φ = (ρ/Δt)∇·u* (Neumann walls), u = u* − (Δt/ρ)∇φ;
//   3. pressure update in rotational form: pⁿ⁺¹ = pⁿ + φ − (μ/2)∇·u*.
// Walls: u = w = 0 at y = 0; u = U, w = 0 at y = L_y; v = 0 on both.
// Variable viscosity (λ ≠ 1, set_viscosity): the viscous term is the full ∇·[μ(∇u + ∇uᵀ)] = V(μ, u)
// (viscosity.hpp), Crank–Nicolson with each half at its own time level,
//   ½ V(μⁿ⁺¹, u*) + ½ V(μⁿ, uⁿ),
// so that each velocity field meets the viscosity jump where its own interface is (μ of the
// midpoint front applied to uⁿ puts a spurious stress on a moving interface). Two ways to solve
// the predictor (ViscousScheme):
//   SemiImplicit (default): a constant μ₀ = Viscosity::bound ≥ μ_max is implicit and the rest
//     explicit on the extrapolated velocity ũ = uⁿ + r(uⁿ − uⁿ⁻¹),
//       (ρ/Δt − (μ₀/2)∇²) u* = … + ½[V(μⁿ⁺¹, ũ) − μ₀∇²ũ],
//     one FFT solve per component as for uniform μ. The lagged term is O(Δt²) (u* − ũ = O(Δt²)),
//     so the step stays second order, and a steady flow (ũ = u* = uⁿ) is the exact fixed point
//     of the fully implicit step. Stability, frozen coefficients: for a mode of −∇² eigenvalue K
//     and β = μ/μ₀ ∈ (0, 1] the two-step recursion has roots |z| ≤ 1 for every ρK/Δt (checked
//     over 10⁻³ ≤ μ₀KΔt/ρ ≤ 10⁷; stiff limit z² − (2 − 3β)z + (1 − β) = 0, |z|² = 1 − β for
//     β < 8/9): no time-step limit from the viscous term, and damping of the stiff modes
//     where μ < μ₀. μ₀ < μ_max would be unstable (β > 1), hence the bound.
//   ConjugateGradient: the implicit half solved exactly (to the tolerance) by preconditioned
//     conjugate gradients (viscous_solve.hpp), 14–23 iterations of three FFT solves at λ = 0.2–5.
// Base-flow advection (FluidProperties::base, shear_helmholtz.hpp): the part of Nⁿ linear in the
// Couette profile, L_U u = U(y) δ₂ₓ u, may be taken out of the Adams–Bashforth term and made
// Crank–Nicolson, (ρ/2) L_U (u* + uⁿ), inside the same direct solve (Implicit):
//        (ρ/Δt − (μ/2)∇² + (ρ/2)L_U) u* = (ρ/Δt − (ρ/2)L_U) uⁿ − ρ AB2(N − L_U u) − ∇pⁿ + (μ/2)∇²uⁿ + f.
// Crank–Nicolson is neutral for the imaginary eigenvalues of L_U, so the step has no limit from
// U_top; the explicit rest moves with the disturbance |u − U|. Second order, as before. Built
// for uniform μ and the SemiImplicit scheme (the constant-coefficient operator gains L_U).
// The rotational pressure update uses the local cell-centre μⁿ⁺¹, pⁿ⁺¹ = pⁿ + φ − (μ/2)∇·u*
// (exact for uniform μ, a consistent O(Δt) pressure correction otherwise).
#include <memory>
#include <vector>

#include "fft_solver.hpp"
#include "grid.hpp"
#include "operators.hpp"
#include "step_timers.hpp"
#include "viscosity.hpp"
#include "shear_helmholtz.hpp"
#include "viscous_solve.hpp"

namespace caps::ft {

// How the advection by the Couette profile U(y) = U_top y/L_y is stepped (header comment).
enum class BaseAdvection { Explicit, Implicit };

struct FluidProperties {
  double rho = 0.05;   // ρ = Re in the units of the notes
  double mu = 1.0;
  double U_top = 10.0; // top-wall speed γ̇ L_y
  BaseAdvection base = BaseAdvection::Explicit;
};

enum class ViscousScheme { SemiImplicit, ConjugateGradient };

class FlowSolver {
 public:
  FlowSolver(const Grid& g, FluidProperties props);
  void set_couette();  // u = U y / L_y, v = w = 0, p = 0
  // Advances u, p by dt with the body-force density f (force per volume on the faces), which
  // must be zero outside the y planes f_planes.
  void step(double dt, const Velocity& f, PlaneRange f_planes = PlaneRange::every());
  StepTimers timers;
  // Variable viscosity for the following steps: μⁿ and μⁿ⁺¹ of each step (nullptr: the uniform μ
  // of the properties). The objects must outlive their use; their values change between steps.
  // tolerance: the relative residual of the ConjugateGradient scheme (unused by SemiImplicit).
  // Throws std::invalid_argument for ConjugateGradient with BaseAdvection::Implicit (not built).
  void set_viscosity(const Viscosity* mu_n, const Viscosity* mu_np1, double tolerance = 1e-9,
                     ViscousScheme scheme = ViscousScheme::SemiImplicit);
  // Iterations of the last step's viscous solve (λ ≠ 1): conjugate-gradient iterations, or 1
  // (one constant-coefficient solve) for SemiImplicit.
  int last_viscous_iterations = 0;

  const Grid& grid() const { return g_; }
  Velocity u;
  Field p;
  const FluidProperties& properties() const { return props_; }
  // State for checkpoints: the advection history and the previous step.
  Velocity N_prev;
  Field p_prev;  // λ ≠ 1: pⁿ⁻¹ of the pressure extrapolation
  Velocity u_prev;  // λ ≠ 1, SemiImplicit: uⁿ⁻¹ of the velocity extrapolation ũ
  double dt_prev = 0.0;
  bool have_history = false;

 private:
  Grid g_;
  FluidProperties props_;
  FftSolver solve_u_, solve_v_, solve_p_;
  std::unique_ptr<ShearHelmholtz> shear_u_, shear_v_;  // BaseAdvection::Implicit: u and w, v
  bool implicit_base() const { return props_.base == BaseAdvection::Implicit; }
  // The predictor's direct solve of one component: (a − b∇² [+ (ρ/2)L_U]) x = rhs.
  void solve_component(int c, double a, double b, const Field& rhs, Field& x, double g_top = 0.0);
  Velocity N_, rhs_, lap_;
  Field div_, phi_, rhs_p_;
  AdvectionWork adv_work_;
  const Viscosity *mu_n_ = nullptr, *mu_ = nullptr;  // μⁿ, μⁿ⁺¹
  double viscous_tol_ = 1e-9;
  ViscousScheme scheme_ = ViscousScheme::SemiImplicit;
  Velocity u_ext_;  // ũ (SemiImplicit)
  std::vector<double> zero_plane_;  // f outside its planes (assemble_rhs)
  std::unique_ptr<ViscousSolve> viscous_solve_;
  std::unique_ptr<StressDivergence> stress_div_;
  void assemble_rhs(double a, double r, const Velocity& visc, const Velocity& f, PlaneRange f_planes);
  void predict_uniform(double a);  // rhs_ from predictor_rhs
  void predict_variable(double a, double r, const Velocity& f, PlaneRange f_planes);
  void pressure_extrapolation(double r);
};

}  // namespace caps::ft
