#pragma once
// Membrane velocity at any viscosity ratio λ = μ_in/μ_m: the second-kind boundary-integral
// equation (physics notes; Pozrikidis 1992, §5.3)
//   u_j(x₀) = (2/(1+λ)) u∞_j − (1/(4πμ(1+λ))) ∫ f_i G_ij dS + (κ/(4π)) PV∫ u_i T_ijk n_k dS,
// κ = (1 − λ)/(1 + λ). With PV∫ u T n dS = 8π K[u] − 4π u₀ (double_layer.hpp) and
// 1 + κ = 2/(1 + λ) it becomes
//   u − (1 − λ) K[u] = u∞ + u^SL,      u^SL = SingleLayer::disturbance (the λ = 1 velocity),
// so λ = 1 is the single layer itself. The spectrum of I − (1 − λ)K lies in [min(1, λ),
// max(1, λ)]; its end λ is the volume mode (K[n] = n on a sphere). n is the left eigenvector of
// that eigenvalue (∫ n·K[u] dS = ∫ n·u dS: the interior double-layer flow has no net flux), so
// removing the flux of K[u],
//   K[u] → K[u] − n̂(x₀) (1/S) ∫ K[u]·n dS,
// moves that eigenvalue to 0 (eigenvalue 1 of the system) and keeps the others (Wielandt-type
// deflation by projection). The solution is unchanged where the identity holds, and the
// discrete system conserves volume exactly: Σ u·N = Σ (u∞ + u^SL)·N (nodal vector areas N),
// whereas without deflation the quadrature error of the identity enters the flux divided by λ.
// Rigid-body modes have K = 0 (eigenvalue 1) and need no deflation for λ ≤ 10. Solved by
// matrix-free GMRES, warm-started.
#include "gmres.hpp"
#include "single_layer.hpp"

namespace caps::bem {

struct ViscousVelocityOptions {
  bool wall = true;            // Blake kernel (wall at y = 0) or free space
  double shear_rate = 1;       // u∞ = (γ̇ y, 0, 0)
  double viscosity = 1;        // μ_m
  double viscosity_ratio = 1;  // λ
  int duffy_order = 6;         // single-layer singular quadrature
  bool deflate_volume = true;
  GmresOptions gmres{30, 300, 1e-8};
};

class ViscousVelocity {
 public:
  ViscousVelocity(const SurfaceMesh& mesh, ViscousVelocityOptions opt);
  // F: nodal forces on the fluid at positions x; u: on entry the initial guess when it has one
  // entry per node (warm start, e.g. the previous step's velocity), otherwise u∞ + u^SL is used;
  // on return the membrane velocity.
  GmresResult velocity(const Points& x, const Points& F, Points& u) const;
  const ViscousVelocityOptions& options() const { return opt_; }

 private:
  std::vector<Triangle> tri_;
  SingleLayer single_layer_;
  ViscousVelocityOptions opt_;
};

// Totals over all ViscousVelocity::velocity calls of the process (thread-safe counters).
struct ViscousSolveStats {
  long solves = 0;
  long iterations = 0;
  int max_iterations = 0;
};
ViscousSolveStats viscous_solve_stats();
void reset_viscous_solve_stats();

}  // namespace caps::bem
