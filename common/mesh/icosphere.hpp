#pragma once
// Icosahedral subdivision of the unit sphere: level n has 10·4ⁿ + 2 nodes and 20·4ⁿ triangles
// (level 5 = 10242 nodes, the paper's mesh). Each subdivision splits a triangle into four and
// projects the new midpoints onto the sphere.
#include "mesh/surface_mesh.hpp"

namespace caps {

inline constexpr int kMaxMeshLevel = 7;

SurfaceMesh icosphere(int level, double radius = 1.0, const Vec3& centre = Vec3::Zero());

inline int icosphere_nodes(int level) { return 10 * (1 << (2 * level)) + 2; }
inline int icosphere_triangles(int level) { return 20 * (1 << (2 * level)); }

}  // namespace caps
