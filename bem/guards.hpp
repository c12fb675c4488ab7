#pragma once
// Guards of a boundary-element run beyond state_check.hpp, so that no wrong row is written:
//   - at the start (CaseError, exit 2): bem.dt at most kMaxDtOverAutomatic × the automatic
//     step, and at most kMaxSteps steps (t_end = 1e300 would overflow the step counter);
//   - every step, before the row of its start time is written (SolverError, exit 3): the
//     volume drift (common/diagnostics/volume_guard.hpp) and the change of any edge vector
//     in one step (beyond what its start velocity foresees) against the shortest edge and the
//     shear over the step.
#include "dynamics.hpp"
#include "io/case_file.hpp"

namespace caps::bem {

// Measured (dynamics.hpp): 1.6 × the automatic step is stable, 1.7 × fails; so a user step
// may be at most 1.5 × it (smaller is always allowed).
inline constexpr double kMaxDtOverAutomatic = 1.5;
// About 1.5 years at the 50 ms of one 2562-node evaluation pair; beyond it t_end or the step
// is a mistake (and the step count overflows long near 9.2e18).
inline constexpr double kMaxSteps = 1e9;
// Smooth motion changes an edge vector by ≈ γ̇Δt × its length per step: measured at most 0.03
// shortest edges (capsules ε = 0.3 and 2, a Ca = 0.1 drop, 642 nodes). An unstable step grows
// it geometrically (Skalak C = 10, ε = 0.1, 162 nodes: 0.05, 0.23, 1.1, 1.5e4 in four steps).
inline constexpr double kMaxEdgeChange = 0.1;  // × the shortest edge of the initial mesh
// An adaptive step may be long: smooth motion then turns and stretches an edge by about γ̇Δt
// times its length (the largest edge velocity gradient is 1.0 γ̇, BemPhysicsStability), which
// the bound allows twice over on top of kMaxEdgeChange.
inline constexpr double kMaxEdgeStrain = 2.0;  // × γ̇Δt × the edge's length
// The change of an edge vector is measured from the nearer of two references: no motion, and
// Δt (w_a − w_b), the change that the start velocities of its ends foresee. A drop's mesh has
// fast, smooth local motions (a short edge swinging round as the tension evens the mesh out):
// in the held Ca = 0.3 drop (642 nodes, h = 1.5) an edge of 0.56 shortest edges swings at
// 3.4 shortest edges per 1/γ̇ near t = 6.2, at the fixed automatic step (1/60) as at the
// adaptive one (0.05: 3.5); Ca = 0.2, λ = 0.5: up to 5.6 at the fixed step. Per adaptive step
// that is 0.18 (λ = 0.5: 0.15) shortest edges, 0.11 (0.10) beyond the shear's allowance, which
// stopped both runs. What the start velocity does not foresee is at most 0.035 (λ = 0.5:
// 0.078, up to 19 stages) shortest edges a step to t = 12; beyond the allowance 0 (0.054).
// An unstable step is not foreseen: for Heun beyond its limit (R = 1 + z + z²/2 > 1 at
// z = Δtλ < −2) the unforeseen part R − 1 − z exceeds the change R − 1, so the change itself
// decides as before (a Ca = 0.05 drop at 12 × the automatic step: unforeseen 0.11, 0.18, 0.31,
// 0.56, 1.2, 1.9, stopped at the same step). The no-motion reference keeps the stiff modes
// that an RKC step damps (|R| ≤ 1 while the start velocity overshoots, z ≪ −1) passing.

// Throws CaseError when bem.dt is too large or the run needs too many steps.
void check_steps(const Case& c);

class StepGuard {
 public:
  explicit StepGuard(const Dynamics& d);
  // e: the evaluation at time t (its row is next); x_next: the positions after the step dt.
  void check(const Evaluation& e, const Points& x_next, double t, double dt) const;
  // The largest change of an edge vector in the step beyond the shear's and the start
  // velocity's share, in shortest edges (NaN when a position is); above kMaxEdgeChange the
  // step is unstable. The adaptive step retries such a step (rkc.hpp) before check fails it.
  double edge_change(const Evaluation& e, const Points& x_next, double dt) const;

 private:
  const Dynamics& d_;
  double V0_;
};

}  // namespace caps::bem
