#pragma once
// Mesh upkeep for drops. A drop's shape evolves with the normal fluid velocity alone; moving
// its nodes with the full (tank-treading) fluid velocity crowds them at the tips and ruins the
// mesh within a few shear times. The nodes therefore move with
//   w = (u·n) n + (I − n n) k (x̄ − x),
// the normal fluid velocity plus a tangential Laplacian relaxation toward the mean x̄ of the
// one-ring at rate k (units 1/time). The tangential part changes only the parametrisation,
// not the surface, to second order; tests compare shapes with and without it.
#include "mesh/surface_mesh.hpp"

namespace caps {

void drop_mesh_velocity(const SurfaceMesh& mesh, const Points& x, const Points& u, double rate,
                        Points& w);

}  // namespace caps
