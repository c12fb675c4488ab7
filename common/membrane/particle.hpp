#pragma once
// The particle of a case, once for both solvers: its reference mesh, its interface force, its
// modulus (G_s = μ_m γ̇ a/ε for a capsule, σ_s = μ_m γ̇ a/Ca for a drop), its viscosity ratio
// λ, and the time scales that the solvers' step limits are built from. `particle.capillary`
// and `particle.viscosity_ratio` are read here and nowhere else in the solvers.
#include <memory>

#include "io/case_file.hpp"
#include "membrane/interface_force.hpp"

namespace caps {

// Tangential mesh relaxation rate of drops, in units of γ̇ (mesh/mesh_upkeep.hpp).
// D of a Ca = 0.1 drop changed by < 1% between rates 0, 1, 2 and 5 (level 3, t = 6). The rate
// must outpace the surface flow's straining of the mesh: in the held Ca = 0.2, λ = 0.5 drop
// (642 nodes, h = 1.5) the shortest triangle altitude fell to 0.001–0.03 of its initial value
// from t = 2 on at rate 2 (0 at rate 0), and the surface-tension stiffness, ∝ 1/altitude, rose
// from ρ = 16 to 10³–10⁴ until the run went unstable at t = 5.1; at rate 5 it stays ≥ 0.17 (t ≤ 3,
// ρ ≤ 44), at 10 ≥ 0.26 to steadiness (ρ ≤ 31). The relaxation's own stiffness, ≤ 2 × rate,
// stays below the 0.02/γ̇ step cap's limit (Heun: 2/0.02 = 100).
inline constexpr double kDropMeshRelaxation = 10.0;

class ElasticMembrane;

class Particle {
 public:
  explicit Particle(const Case& c);

  const SurfaceMesh& mesh() const { return mesh_; }  // reference (undeformed) configuration
  const InterfaceForce& force() const { return *force_; }
  // The capsule's membrane (per-element strains and its law); nullptr for a drop.
  const ElasticMembrane* membrane() const;
  bool is_drop() const { return drop_; }
  double modulus() const { return modulus_; }          // G_s or σ_s
  double viscosity_ratio() const { return lambda_; }   // λ = μ_in/μ_m
  bool variable_viscosity() const { return lambda_ != 1.0; }
  double shortest_edge() const { return shortest_edge_; }
  double mean_edge() const { return mean_edge_; }

  // Relaxation time of a membrane (or interface) mode of length ℓ: μ_m ℓ/G_s (μ_m ℓ/σ_s),
  // = ε ℓ/(γ̇a) in the case's units; the explicit stability limit of both solvers scales with it.
  double relaxation_time(double length) const { return kOuterViscosity * length / modulus_; }
  // The fastest membrane mode is damped by the viscosities on both sides, (μ_in + μ_m)/2 for
  // λ < 1; λ > 1 is bounded by the outer fluid alone: min(1, (1 + λ)/2).
  double damping_factor() const { return std::min(1.0, 0.5 * (1.0 + lambda_)); }

  // Node velocity w from the fluid velocity u at the nodes x: u for a capsule's material points;
  // for a drop u plus the tangential mesh relaxation; then the volume-conserving correction of
  // mesh/mesh_upkeep.hpp (both solvers, every λ).
  void node_velocity(const Points& x, const Points& u, Points& w) const;

  static constexpr double kOuterViscosity = 1.0;  // μ_m, the unit of viscosity

 private:
  SurfaceMesh mesh_;
  std::unique_ptr<InterfaceForce> force_;
  bool drop_;
  double modulus_, lambda_, shear_rate_;
  double shortest_edge_, mean_edge_;
};

}  // namespace caps
