#pragma once
// Shape diagnostics of a closed triangulated surface (the paper's §4.1): volume, area,
// centroid, the inertia tensor (4.1), the axes L, B, W (4.2)–(4.4), D = (L − B)/(L + B) and the
// inclination φ of the longest axis to the flow direction x in the x–y plane.
// Volume integrals are exact for the polyhedron (sum over tetrahedra with the centroid).
#include "mesh/surface_mesh.hpp"

namespace caps {

double volume(const Points& x, const std::vector<Triangle>& tri);
double area(const Points& x, const std::vector<Triangle>& tri);
Vec3 centroid(const Points& x, const std::vector<Triangle>& tri);  // of the enclosed volume

// Iᵈ = ∫_V (r² I − r r) dV about the centroid, unit density (4.1).
Mat3 inertia_tensor(const Points& x, const std::vector<Triangle>& tri);

// Axes convention (Taylor's D and the paper's Fig. 3): W is the axis nearest the vorticity
// direction z; L ≥ B are the two axes in (or nearest) the shear plane x–y. Sorting all three by
// size instead would halve D at small deformation, where the z axis is the middle one.
struct ShapeAxes {
  double L, B, W;   // semi-axes of the equivalent ellipsoid (4.2)–(4.4)
  double D;         // (L − B)/(L + B)
  double phi;       // radians, angle of the L axis to x in the x–y plane, in (−π/2, π/2]
  Vec3 axis_L;      // unit vector along L
};
ShapeAxes shape_axes(const Points& x, const std::vector<Triangle>& tri);

// Area-weighted nodal normals (unit, outward) and nodal areas (one third of incident triangles).
// Area-weighted outward normals (n ΔA)_n: a third of each incident triangle's area vector, so
// that Σ_n (n ΔA)_n = ∮ n dA = 0 exactly on a closed mesh (the indicator function's source).
Points node_area_vectors(const SurfaceMesh& m, const Points& x);
Points node_normals(const SurfaceMesh& m, const Points& x);
std::vector<double> node_areas(const SurfaceMesh& m, const Points& x);
// Mixed Voronoi areas (Meyer et al. 2003): with them −F_drop/A is the mean-curvature normal
// pointwise, also at the twelve valence-5 nodes where one-third areas are off by ~15%.
std::vector<double> node_areas_voronoi(const SurfaceMesh& m, const Points& x);
std::vector<double> node_areas_voronoi(const Points& x, const std::vector<Triangle>& tri);

}  // namespace caps
