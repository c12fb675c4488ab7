#pragma once
// One front-tracking step (λ = 1), the immersed-boundary midpoint scheme:
//   X^{n+½} = Xⁿ + (Δt/2) Uᵖ,  Uᵖ = I[uⁿ](X^{n−½})   (I: interpolation with the delta kernel)
//   F = F_node(X^{n+½}) (common/),  f = S[F](X^{n+½})  (S: spreading, the adjoint of I)
//   uⁿ⁺¹ = NavierStokes(uⁿ, f)                   (flow_solver.hpp)
//   Xⁿ⁺¹ = Xⁿ + Δt · ½(I[uⁿ] + I[uⁿ⁺¹])(X^{n+½})  (drops: plus the tangential mesh relaxation)
// Second order in time for the front and the fluid. The predictor velocity Uᵖ is the previous
// step's I[uⁿ](X^{n−½}), at the right time level and at a position O(Δt) from Xⁿ: X^{n+½} is
// then within O(Δt²) of the front at t^{n+½}, all the midpoint rule needs, and a step
// interpolates twice instead of three times (I[uⁿ](Xⁿ) and its stencils cost ≈ 6 % of a step at
// the paper's resolution). On the first step, and whenever X was set from outside since the last
// step, Uᵖ = I[uⁿ](Xⁿ) (the earlier predictor); a checkpoint stores Uᵖ, so that a resumed run is
// the uninterrupted one.
// λ ≠ 1: the indicator function (indicator.hpp) of the predicted front X̃ⁿ⁺¹ = Xⁿ + Δt Uᵖ
// gives μⁿ⁺¹ = μ_m[1 + (λ − 1)I] for the second half of the variable-viscosity Crank–Nicolson
// step (flow_solver.hpp); μⁿ of the first half is the previous step's μⁿ⁺¹, so each time level
// has one viscosity and a step computes one indicator, not two. It is that of X̃ⁿ, which differs
// from Xⁿ by O(Δt²): inside the step's second order. Where X was set from outside since the
// last step (the first step, a test), μⁿ is computed from X; a checkpoint stores X̃ⁿ so that a
// resumed run is the uninterrupted one.
#include <memory>
#include <string>

#include "flow_solver.hpp"
#include "io/case_file.hpp"
#include "membrane/particle.hpp"
#include "indicator.hpp"
#include "slip_correction.hpp"
#include "spread_interp.hpp"
#include "viscosity.hpp"

namespace caps::ft {

Grid grid_of(const Case& c);
// fronttrack.kernel by name ("peskin4", "cosine4", "roma3", "bao6").
Kernel kernel_of(const std::string& name);
FluidProperties fluid_of(const Case& c);
// c with an unset particle.x0, z0 (io/case_file.hpp, kCentre) at the box centre L_x/2, L_z/2,
// away from the periodic seam; FrontSolver starts every front there.
Case resolve_box_start(const Case& c);

// Why FrontSolver::set_slip_correction refuses case c (a drop, non-cubic cells, a retraction),
// empty if it does not.
std::string slip_correction_refusal(const Case& c);

class FrontSolver {
 public:
  explicit FrontSolver(const Case& c);
  void step(double dt);
  // Forces and interpolated velocities at the current X (for diagnostics).
  void sample_state(Points& F, Points& U) const;
  double automatic_dt() const;
  // The speed of the advective CFL limit: max(|u|, U_top) with the explicit base-flow advection;
  // with the implicit one max |u − U(y)| + U(y) at the front's highest point (front_solver.cpp).
  double advective_speed() const;
  // Where the force is spread and the velocity interpolated: X − rΔ n (outward node normals n,
  // r = fronttrack.retraction, Δ the smallest spacing); the nodes themselves stay at X. With
  // r > 0 the stresslet the fluid feels is Σ F ⊗ (X − rΔ n − x_c): the diagnostics report it.
  // With fronttrack.retraction_mode = "spread" only the force is spread from there and the
  // velocity is interpolated at X.
  Points transfer_points(const Points& Xs) const;
  double retraction_length() const { return retraction_; }
  // Held (quasi-steady) mode: the front moves with the interpolated velocity minus the
  // centroid's wall-normal velocity, as the boundary-element solver's held mode, so the
  // centroid stays at its height while the shape and the flow evolve.
  void hold_height(bool on) { hold_height_ = on; }
  // The membrane's tangential slip correction (slip_correction.hpp, (S1)): the nodes move with
  // ½(I[uⁿ] + I[uⁿ⁺¹])(X^{n+½}) + c⟨f_t⟩_Δ, the load F the step spreads at X^{n+½}, and the
  // predictor velocity adds the same term at Xⁿ (a second force evaluation a step; second
  // order in time, and the slip part is the plain midpoint rule). An experiment for
  // ft_held_front --slip-correction, not a case-file option. Throws std::invalid_argument with
  // slip_correction_refusal's reason. sample_state's U stays the fluid's interpolated velocity.
  void set_slip_correction(bool on);
  const SlipCorrection* slip_correction() const { return slip_.get(); }
  // The explicit membrane limit of the step (automatic_dt's second limit at safety = 1): the
  // coupling limit kMembraneStability below and, with the slip correction, kSlipStability.
  double membrane_dt_limit() const;

  const Case& case_params() const { return case_; }
  const SurfaceMesh& mesh() const { return particle_.mesh(); }
  const Particle& particle() const { return particle_; }
  FlowSolver& flow() { return flow_; }
  const FlowSolver& flow() const { return flow_; }
  // λ ≠ 1: the indicator and viscosity of the last step (nullptr for λ = 1).
  const Field* indicator() const { return I_.get(); }
  const Viscosity* viscosity() const { return mu_np1_.get(); }
  // λ ≠ 1: X̃ⁿ, the front whose indicator gave the viscosity(); the checkpoint's state.
  Points& viscosity_front() { return X_mu_; }
  const Points& viscosity_front() const { return X_mu_; }
  // The predictor velocity Uᵖ of the next step (header; the fluid's, without the slip
  // correction) and whether it is set (false before the first step); the checkpoint's state.
  Points& predictor_velocity() { return U_pred_; }
  const Points& predictor_velocity() const { return U_pred_; }
  bool& predictor_valid() { return have_predictor_; }
  bool predictor_valid() const { return have_predictor_; }
  // After assigning X and that state (read_checkpoint): marks them as the last step's, so that
  // the next step continues from them, and recomputes the viscosity (λ ≠ 1) from X̃ⁿ.
  void restore_step_state();
  Points X;      // current node positions
  double t = 0;  // current time
  long steps = 0;

 private:
  Case case_;
  Particle particle_;  // reference mesh, interface force, λ
  FlowSolver flow_;
  Velocity f_;  // body force buffer
  PlaneRange f_planes_;  // the y planes of f_ the last spread wrote (the rest are zero)
  DeltaStencils stencils_;  // reused each step (no re-allocation)
  Kernel kernel_;           // fronttrack.kernel
  double retraction_ = 0;   // rΔ
  bool interp_retracted_ = true;  // fronttrack.retraction_mode = "both"
  DeltaStencils spread_stencils_;  // retraction_mode = "spread": the spreading points
  Points Xt_;               // transfer points of the current stencils (r > 0)
  const Points& at_transfer(const Points& Xs);  // Xs itself when r = 0
  std::unique_ptr<IndicatorFunction> indicator_;
  std::unique_ptr<Field> I_;
  std::unique_ptr<Viscosity> mu_n_, mu_np1_;
  Points X_mu_;     // the front of mu_np1_ (X̃ⁿ⁺¹ of the last step)
  Points X_after_;  // X as the last step left it: while X equals it, mu_np1_ is the next μⁿ
                    // and U_pred_ the next predictor velocity
  Points U_pred_;   // Uᵖ (header)
  bool have_predictor_ = false;
  bool hold_height_ = false;
  std::unique_ptr<SlipCorrection> slip_;
  double slip_dt_limit_ = 0.0;
  void update_viscosity(const Points& X, Viscosity& mu);
};

// Limit of the explicit membrane coupling, dt ≤ C μ_m Δ/G_s = C ε Δ/(γ̇a) (capsules; Ca for
// drops; Particle::relaxation_time), Δ the larger of the grid spacing and the shortest edge.
// Measured (NH, ε = 0.05, Δ = a/4, level 3, t = 2): D is unchanged to 1e-4 for dt up to 2εΔ and
// 20% off at 4εΔ; with the default [fronttrack] safety = 0.5 the automatic step is εΔ. For
// λ < 1 the limit is scaled by Particle::damping_factor, (1 + λ)/2.
inline constexpr double kMembraneStability = 2.0;

// Limit of the explicit slip correction, dt ≤ kSlipStability σ²/(c M): a tangential mode of
// wavenumber k relaxes under c⟨f_t⟩_Δ at the rate c M k² exp(−k²σ²/2) (M = K_s + G_s, the
// membrane's small-strain longitudinal modulus; the Gaussian of width σ = Δ), largest at
// k² = 2/σ², 2c M/(e σ²); the midpoint step, whose predictor takes the term at Xⁿ, is stable for
// rate·dt ≤ 2 (with the last step's term in the predictor it would be rate·dt < 1). For NH with peskin4
// (c = 0.381 Δ/μ, M = 4G_s) it is 1.78 εΔ/(γ̇a), a little below kMembraneStability's 2 εΔ;
// for Skalak C = 10 (M = 22 G_s) 0.32 εΔ/(γ̇a).
inline constexpr double kSlipStability = 2.718281828459045;

// Largest viscosity contrast max(λ, 1/λ) stepped by the semi-implicit viscous scheme
// (flow_solver.hpp); beyond it the conjugate-gradient scheme. The semi-implicit step damps the
// stiff modes of the less viscous fluid only by |z| = √(1 − 1/contrast) per step and its lag
// error grows with the contrast; it is verified up to λ = 5 (FrontBemDropLambda) and the paper
// needs λ ≤ 10. The bound is a choice, not a measured limit.
inline constexpr double kSemiImplicitMaxContrast = 100.0;

}  // namespace caps::ft
