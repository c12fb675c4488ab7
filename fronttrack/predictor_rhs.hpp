#pragma once
// The right-hand side of the uniform-μ predictor (flow_solver.hpp, step 1, solved as
// φ = u* + uⁿ by predict_uniform) and the advection Nⁿ, in one pass over the grid:
//   Nⁿ  = ∇·(uⁿuⁿ) [− L_U uⁿ, the base-flow part, when U_top ≠ 0: BaseAdvection::Implicit]
//   rhs = a₂ uⁿ − ρ[(1 + r/2)Nⁿ − (r/2)Nⁿ⁻¹] + f − ∇pⁿ,   a₂ = 2ρ/Δt.
// Every value is formed as advection(), add_base_advection(), the AB2 sum and add_gradient()
// form it (Operators.PredictorRhsIsTheComposition checks the two ways agree), but Nⁿ, f and pⁿ
// are each read once instead of in four passes, and f only on t.f_planes. The wall faces of v
// get Nⁿ = 0.
#include "grid.hpp"
#include "operators.hpp"

namespace caps::ft {

struct PredictorTerms {
  double a2 = 0.0;     // 2ρ/Δt
  double rho = 0.0;    // ρ
  double r = 1.0;      // Δtⁿ/Δtⁿ⁻¹
  double U_top = 0.0;  // 0: the base flow stays in Nⁿ (BaseAdvection::Explicit)
  bool first = false;  // no Nⁿ⁻¹ yet: use Nⁿ in its place (forward Euler advection)
  // The planes where f may be nonzero (those a spread wrote): f is not read outside them.
  PlaneRange f_planes = PlaneRange::every();
};

// N holds Nⁿ⁻¹ on entry (read only when !t.first) and Nⁿ on return: the advection is written in
// place of its history, which saves the write of a separate field in this memory-bound pass.
// Writes rhs. work: the advection's edge planes.
void predictor_rhs(const Velocity& u, const Velocity& f, const Field& p, const PredictorTerms& t,
                   AdvectionWork& work, Velocity& N, Velocity& rhs);

}  // namespace caps::ft
