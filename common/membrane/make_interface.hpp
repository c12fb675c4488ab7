#pragma once
// The particle of a case: its initial (undeformed, spherical) mesh and its interface force.
// Units: G_s = μ_m γ̇ a/ε for a capsule, σ_s = μ_m γ̇ a/Ca for a drop (μ_m = 1).
#include <memory>

#include "io/case_file.hpp"
#include "membrane/interface_force.hpp"

namespace caps {

SurfaceMesh initial_mesh(const Case& c);  // sphere of the case's radius at (x0, h0, z0)
std::unique_ptr<InterfaceForce> make_interface_force(const Case& c, const SurfaceMesh& reference);
double interface_modulus(const Case& c);  // G_s (capsule) or σ_s (drop)

}  // namespace caps
