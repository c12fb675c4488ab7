#pragma once
// The tangential slip of the regularised membrane, and its correction (an experiment:
// FrontSolver::set_slip_correction, used by ft_held_front --slip-correction; not a case-file
// option, so ftcapsule does not use it).
//
// Spreading a membrane's load through δ_h and reading the velocity back through δ_h (spread_interp.hpp)
// moves the membrane with the kernel average of the velocity of its own smeared load. For a
// flat sheet aligned with the grid, with a tangential load f_t per area, the discrete Stokes
// velocity of the smeared sheet is −(f_t/2μ)|y − y′| plus a linear part, which the kernels
// reproduce exactly (first moment 0), so the interpolated velocity differs from the sheet's exact
// velocity by
//   δu_t = −c f_t,   c = (Δ/2μ) S(u),   S(u) = Σ_ij w_i(u) w_j(u) |i − j|,            (S1)
// w(u) the kernel's weights at the sheet's offset u in its cell. Averaged over u, S̄ = 0.532
// (roma3), 0.762 (peskin4), 0.905 (bao6): c = 0.27, 0.38, 0.45 Δ/μ. Measured on held capsules
// (validation/ft/tangential_velocity.py), the FT velocity differs from the BEM's of the same shape
// by −c f_t with the smooth part of f_t, c = 0.27, 0.34, 0.38 Δ, R² ≥ 0.98 at t′ ≤ 1.
// The membrane thus responds to its own tangential load with a mobility too small by c: its
// tangential strain relaxes too slowly, and at ε = 0.6 37–43 % of it ends in compression.
//
// The correction adds c ⟨f_t⟩_Δ to the node velocities, ⟨·⟩_Δ an area-weighted Gaussian average
// of width σ = Δ over the surface: the sheet model holds for loads smooth on the grid scale, and
// the mesh-scale part of f_t is not what the fluid misses (its fitted coefficient is ≈ 0).
#include <vector>

#include "delta_kernel.hpp"
#include "mesh/surface_mesh.hpp"

namespace caps::ft {

// S(u) of (S1) at offset u ∈ [0, 1), and its mean over u (midpoint rule, `samples` points).
double sheet_slip_sum(Kernel k, double u);
double sheet_slip_mean(Kernel k, int samples = 256);
// c of (S1), averaged over the offset: spacing × sheet_slip_mean(k) / (2 mu).
double sheet_slip(Kernel k, double spacing, double mu);

class SlipCorrection {
 public:
  // reference: the membrane mesh at rest, whose nodes fix each node's neighbours (within 4σ);
  // spacing: Δ (cubic cells); mu: the fluid's viscosity.
  SlipCorrection(const SurfaceMesh& reference, double spacing, double mu, Kernel k);
  double coefficient() const { return c_; }  // c of (S1), averaged over the offset
  // The tangential part of the load per area, f_t = (I − nn) F_n / A_n, at X (nodal forces F
  // on the fluid; node_normals and node_areas of mesh/geometry.hpp),
  // averaged with the Gaussian of width Δ and projected on the tangent plane again.
  Points smoothed_tangential_load(const Points& X, const Points& F) const;
  // c ⟨f_t⟩_Δ at X, the velocity the correction adds to the nodes; tangent to the node normals,
  // so its volume rate Σ_n W_n·∂V/∂X_n is zero (∂V/∂X_n is along node_normals).
  Points velocity(const Points& X, const Points& F) const;
  // U += c ⟨f_t⟩_Δ at X.
  void add(const Points& X, const Points& F, Points& U) const;

 private:
  SurfaceMesh mesh_;
  double sigma_, c_;
  std::vector<std::vector<int>> neighbours_;
};

}  // namespace caps::ft
