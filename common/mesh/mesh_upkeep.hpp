#pragma once
// Mesh upkeep for drops. A drop's interface has no shear resistance, so its nodes, moved as
// material points, drift apart along the surface flow. The nodes move with
//   w = u + (I − n n) k (x̄ − x),
// the fluid velocity plus a tangential Laplacian relaxation toward the mean x̄ of the one-ring
// at rate k (units 1/time). The added part is tangential: it changes the parametrisation, not
// the surface (to second order in the mesh size). Moving with the normal velocity alone
// (w = (u·n) n + tangential relaxation) was tried and goes unstable within two shear times.
// k must outpace the surface flow's straining of the mesh, or triangles flatten into slivers
// whose surface-tension stiffness (∝ 1/altitude) makes the explicit step stiff
// (kDropMeshRelaxation in membrane/particle.hpp).
#include "mesh/surface_mesh.hpp"

namespace caps {

// Volume conservation of the node motion: the discrete volume changes at dV/dt = Σ_n w_n·N_n
// with N_n = ∂V/∂x_n, the nodal area vector (node_area_vectors). An incompressible interior
// needs dV/dt = 0, which the discrete velocities miss by the quadrature error of the single
// layer (BEM, −0.125% of V per γ̇⁻¹ at 642 nodes) or the divergence of the interpolated grid
// velocity (front tracking, +1.4% over 50 γ̇⁻¹). The least-squares correction along the area
// vectors, w_n −= (Σ w·N / Σ |N|²) N_n, makes dV/dt = 0 exactly; summed serially, so it does not
// depend on the thread count.
void conserve_volume(const SurfaceMesh& mesh, const Points& x, Points& w);

void drop_mesh_velocity(const SurfaceMesh& mesh, const Points& x, const Points& u, double rate,
                        Points& w);

}  // namespace caps
