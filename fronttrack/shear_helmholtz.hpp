#pragma once
// Direct solver of the Crank–Nicolson predictor with the base-flow advection implicit:
//   (a − b ∇²_h + c U(y) δ₂ₓ) φ = f,   δ₂ₓ φ_i = (φ_{i+1} − φ_{i−1}) / (2Δx),  U(y) = U_top y / L_y,
// for a velocity component at loc (u, w cell-centred in y; v on the y-faces) with Dirichlet walls,
// exact to round-off. U δ₂ₓ is the part of the discrete advection ∇·(uu) (operators.hpp) that is
// linear in the Couette profile and acts on the disturbance: for a divergence-free u = U e_x + u′,
//   N_u = U δ₂ₓ u + U′ v̄ˣʸ + N(u′),   N_v = U δ₂ₓ v + N_v(u′),   N_w = U δ₂ₓ w + N_w(u′)
// exactly, on the MAC grid (U linear in y: its edge averages are point values). Treated
// implicitly, that term no longer sets the CFL limit (u_max = U_top at the top wall, 10 γ̇a in the
// paper's box); what stays explicit moves with the disturbance |u − U| (flow_solver.hpp).
//
// Method: real 2-D FFT of every y plane as in fft_solver.hpp; δ₂ₓ has the eigenvalue
// i sin(2π kx/nx)/Δx, so mode m of plane j has the complex diagonal
//   a − b λ_m + 2b/Δy² (+ the ghost rule on the end rows) + i c U_j sin(2π kx/nx)/Δx,
// and each mode a complex tridiagonal system in y with real off-diagonal −b/Δy². Its real part is
// strictly diagonally dominant for a > 0, so the modulus of every diagonal is too and the Thomas
// elimination needs no pivoting. The kx = 0 and Nyquist columns stay real, so the solution keeps
// the Hermitian symmetry of a real field. Uniform wall values enter only the (0,0) mode; they are
// added to the rhs of the end planes in physical space.
//
// Threads and cache: as in fft_solver.hpp, a two-ended Thomas elimination (here with complex
// pivots); with one or two threads each half of the planes goes through FFT, elimination, back
// substitution and inverse FFT plane by plane while it is in cache, with more threads the FFTs are
// split by plane and the sweeps by blocks of modes. Every schedule does the same arithmetic per
// mode, so the result is bitwise independent of the number of threads.
#include <memory>

#include "grid.hpp"

namespace caps::ft {

// out = (a − b ∇²_h + c U(y) δ₂ₓ) phi with Dirichlet walls (wall values on cell-centred fields),
// U(y) = U_top y/L_y at the y position of loc. For YFace, out is zero on planes 0 and ny.
void apply_shear_operator(Loc loc, double a, double b, double c, double U_top, const Field& phi,
                          Field& out, double g_bottom = 0.0, double g_top = 0.0);

class ShearHelmholtz {
 public:
  // loc: Centre (u, w) or YFace (v); Dirichlet walls. Estimate plans (deterministic).
  ShearHelmholtz(const Grid& g, Loc loc, double U_top);
  ~ShearHelmholtz();
  ShearHelmholtz(ShearHelmholtz&&) noexcept;
  ShearHelmholtz& operator=(ShearHelmholtz&&) noexcept;
  ShearHelmholtz(const ShearHelmholtz&) = delete;
  ShearHelmholtz& operator=(const ShearHelmholtz&) = delete;

  // Solves (a − b∇² + c U δ₂ₓ) phi = f; a > 0, b ≥ 0. phi may be f. Throws std::invalid_argument
  // on a field of the wrong shape or a ≤ 0.
  void solve(double a, double b, double c, const Field& f, Field& phi, double g_bottom = 0.0,
             double g_top = 0.0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace caps::ft
