#pragma once
// Second-order finite-difference operators on the MAC grid (grid.hpp), walls at y = 0, L_y.
//   divergence: cell centres;  gradient: faces;  advection: the conservative ∇·(uu) on faces.
// The wall faces of v carry v = 0, so no advective flux crosses a wall.
#include "grid.hpp"

namespace caps::ft {

void divergence(const Velocity& u, Field& div);
// Adds s ∇φ to the velocity faces (v on wall faces untouched).
void add_gradient(const Field& phi, double s, Velocity& u);
// N = ∇·(uu) for each component, second-order central (energy-conserving) form.
struct AdvectionWork {  // edge products uv, uw, vw, kept between steps
  explicit AdvectionWork(const Grid& g);
  Field uv, uw, vw;
};
void advection(const Velocity& u, Velocity& N, AdvectionWork& work);
void advection(const Velocity& u, Velocity& N);  // allocates its own work space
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
