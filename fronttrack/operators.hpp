#pragma once
// Second-order finite-difference operators on the MAC grid (grid.hpp), walls at y = 0, L_y.
//   divergence: cell centres;  gradient: faces;  advection: the conservative ∇·(uu) on faces.
// The wall faces of v carry v = 0, so no advective flux crosses a wall.
#include <vector>

#include "grid.hpp"

namespace caps::ft {

void divergence(const Velocity& u, Field& div);
// Adds s ∇φ to the velocity faces (v on wall faces untouched).
void add_gradient(const Field& phi, double s, Velocity& u);
// N = ∇·(uu) for each component, second-order central (energy-conserving) form.
// The edge products uv, uw, vw it is built from live in a few per-thread planes (advection_rows.hpp),
// kept between calls so that a step allocates nothing.
struct AdvectionWork {
  explicit AdvectionWork(const Grid& g);
  Grid g;
  // Per thread: uv and vw of two consecutive edge planes (slot j % 2), and uw of one plane.
  struct Planes {
    std::vector<double> uv, vw, uw;
  };
  std::vector<Planes> threads;
  void reserve_threads(int n);  // called outside the parallel region
};
void advection(const Velocity& u, Velocity& N, AdvectionWork& work);
void advection(const Velocity& u, Velocity& N);  // allocates its own work space
// One plane of edge products: uv and vw at the x–y and y–z edges of plane j (0..ny; zero on the
// walls), uw at the x–z edges of plane j (0..ny − 1); each out is one nz × nx plane.
void edge_plane_uv_vw(const Velocity& u, int j, double* uv, double* vw);
void edge_plane_uw(const Velocity& u, int j, double* uw);
// N += s U(y) δ₂ₓ q for each component q at its own y, U(y) = U_top y/L_y: the part of the
// discrete advection linear in the Couette profile (shear_helmholtz.hpp derives it).
void add_base_advection(const Velocity& q, double U_top, double s, Velocity& N);
// The same for one field, cell-centred in y or on the y-faces (interior faces only).
void add_shear_advection(const Field& q, bool yface, double U_top, double s, Field& out);
double max_abs_divergence(const Velocity& u);
double max_speed(const Velocity& u);
// max |u − U(y)|, |v|, |w|: the disturbance of the Couette flow U(y) = U_top y/L_y.
double max_disturbance_speed(const Velocity& u, double U_top);

}  // namespace caps::ft
