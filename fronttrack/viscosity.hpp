#pragma once
// Variable viscosity on the MAC grid and the stress divergence ∇·[μ(∇u + ∇uᵀ)] of (2.1).
//
// μ from the indicator I (indicator.hpp): μ = μ_m [1 + (λ − 1) I] at the cell centres, where the
// normal stresses τ_xx, τ_yy, τ_zz live. The shear stresses live on the cell edges:
//   xy edges (i dx, j dy, (k+½) dz), j = 0..ny;   yz edges ((i+½) dx, j dy, k dz), j = 0..ny;
//   xz edges (i dx, (j+½) dy, k dz), j = 0..ny−1,
// and take the harmonic mean of the four cell-centre values around the edge (at a wall edge the
// two cells above or below it count twice, the even ghost of I). The harmonic mean is what
// makes a layered shear flow exact: the shear stress is continuous across a flat interface and
// the velocity jump across the edge is τ Δy/2 (1/μ₁ + 1/μ₂) (tests/fronttrack/test_viscosity.cpp).
//
// Discretisation (second order, the MAC stencils of the constant-μ Laplacian):
//   τ_xx = 2μ ∂u/∂x at centres;  τ_xy = μ (∂u/∂y + ∂v/∂x) on xy edges, etc.;
//   (∇·τ)_x = ∂τ_xx/∂x + ∂τ_xy/∂y + ∂τ_xz/∂z on the x-faces, and likewise for y and z.
// Wall values enter through the no-slip ghosts of walls.hpp (u_{−1} = −u_0,
// u_{ny} = 2U − u_{ny−1}, w odd, v = 0 on the wall faces). The operator with U = 0 is −(∂E/∂u)/ΔV
// of the discrete dissipation E = ½ Σ μ (∇u + ∇uᵀ):(∇u + ∇uᵀ)/2 ΔV (wall edges weighted ½),
// hence symmetric and negative semi-definite: (a − c ∇·τ) is SPD for a, c > 0 and conjugate
// gradients apply (viscous_solve.hpp). For constant μ and ∇_h·u = 0 it equals μ∇²_h u of
// fft_solver.hpp.
#include <vector>

#include "grid.hpp"

namespace caps::ft {

struct Viscosity {
  explicit Viscosity(const Grid& g);
  Field centre, xy, yz, xz;
  double min = 1.0, max = 1.0;  // over the cell centres
  // A bound ≥ max fixed for a run, μ_m max(1, λ) (set_from_indicator) or μ (set_uniform): the
  // constant implicit viscosity μ₀ of the semi-implicit step (flow_solver.hpp) then does not
  // change from step to step, so its FFT factorisation is reused.
  double bound = 0.0;
  // μ = mu_m (1 + (lambda − 1) I), I at the cell centres.
  void set_from_indicator(const Field& I, double mu_m, double lambda);
  // Uniform μ (tests, and λ = 1).
  void set_uniform(double mu);
  // The edge values from the centre values (harmonic means) and min, max.
  void update_edges();

 private:
  std::vector<double> inverse_;  // 1/μ at the centres (update_edges' work space)
};

// The stress divergence and its work space: the six stress components of two consecutive y
// planes per thread, made plane by plane as the divergence needs them (each stress is computed
// once, and read while it is in cache).
class StressDivergence {
 public:
  explicit StressDivergence(const Grid& g);
  // out = ∇·[μ(∇u + ∇uᵀ)] on the faces (v on the wall faces set to 0); u_top is the top wall's
  // x velocity U (0 for the homogeneous operator).
  void apply(const Viscosity& mu, const Velocity& u, Velocity& out, double u_top);

  // Per thread: slot j % 2 holds plane j of each stress; gu, gw the ghost rows at the walls.
  struct Planes {
    std::vector<double> txx, tyy, tzz, txy, tyz, txz, gu, gw;
  };

 private:
  Grid g_;
  std::vector<Planes> threads_;
};

// out_u += s × (top-wall part of ∇·τ for u): the only entry of the operator applied to the zero
// field with the top wall at U, 2 U μ_xy/Δy² on the plane next to the wall.
void add_top_wall_term(const Viscosity& mu, double u_top, double s, Field& out_u);

}  // namespace caps::ft
