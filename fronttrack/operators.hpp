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
double max_abs_divergence(const Velocity& u);
double max_speed(const Velocity& u);

}  // namespace caps::ft
