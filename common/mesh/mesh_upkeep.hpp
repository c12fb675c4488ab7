#pragma once
// Mesh upkeep for drops. A drop's interface has no shear resistance, so its nodes, moved as
// material points, drift apart along the surface flow. The nodes move with
//   w = u + (I − n n) k (x̄ − x),
// the fluid velocity plus a tangential Laplacian relaxation toward the mean x̄ of the one-ring
// at rate k (units 1/time). The added part is tangential: it changes the parametrisation, not
// the surface (to second order in the mesh size). Moving with the normal velocity alone
// (w = (u·n) n + tangential relaxation) was tried and goes unstable within two shear times.
#include "mesh/surface_mesh.hpp"

namespace caps {

void drop_mesh_velocity(const SurfaceMesh& mesh, const Points& x, const Points& u, double rate,
                        Points& w);

}  // namespace caps
