#pragma once
// Particle stresslets of the paper's §4.4 and the far-field drift they drive.
//   S^mem'_ik  = ∫ f_i (y_k − y_ck) dA                    (4.12a), f dA = −F_node
//   S^vrat'_ik = −μ_m (1 − λ) ∫ (u_i n_k + u_k n_i) dA    (4.12b)
// Both are returned as their symmetric traceless parts (units μ_m γ̇ a³).
#include "mesh/surface_mesh.hpp"

namespace caps {

Mat3 symmetric_traceless(const Mat3& S);

// F: nodal forces exerted on the fluid (InterfaceForce::forces); xc: centroid.
Mat3 stresslet_membrane(const Points& x, const Points& F, const Vec3& xc);

// u: nodal velocities; λ: viscosity ratio; integrated with linear u on each flat triangle.
Mat3 stresslet_viscosity_ratio(const Points& x, const std::vector<Triangle>& tri, const Points& u,
                               double lambda);

// Velocity of a point stresslet's image in the wall y = 0, at height H (physics notes,
// checked symbolically; (4.17) with the coefficient 9/(64π) = 0.04476, not the printed 0.4476):
//   V_x = −3 S₁₂/(32π H²), V_y = −9 S₂₂/(64π H²), V_z = −3 S₂₃/(32π H²).
Vec3 stresslet_drift(const Mat3& S, double H);

inline constexpr double kStressletDriftCoefficient = 9.0 / (64.0 * 3.14159265358979323846);

}  // namespace caps
