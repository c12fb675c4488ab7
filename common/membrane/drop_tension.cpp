#include "membrane/drop_tension.hpp"

#include <stdexcept>

#include "membrane/nodal_gather.hpp"

namespace caps {

DropTension::DropTension(const SurfaceMesh& mesh, double sigma) : tri_(mesh.tri), sigma_(sigma) {
  if (!(sigma > 0)) throw std::invalid_argument("DropTension: surface tension must be positive");
  incident_.resize(mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) incident_[n] = mesh.incident(n);
  element_forces_.resize(tri_.size());
}

double DropTension::energy(const Points& x) const {
  double A = 0.0;
#pragma omp parallel for reduction(+ : A) schedule(static)
  for (int e = 0; e < static_cast<int>(tri_.size()); ++e) {
    const auto& t = tri_[e];
    A += 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
  }
  return sigma_ * A;
}

void DropTension::forces(const Points& x, Points& F) const {
#pragma omp parallel for schedule(static)
  for (int e = 0; e < static_cast<int>(tri_.size()); ++e) {
    const auto& t = tri_[e];
    const Vec3 n = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).normalized();
    // ∂A/∂x_k = ½ n × (x_{k+2} − x_{k+1}) (opposite edge, counter-clockwise).
    for (int k = 0; k < 3; ++k)
      element_forces_[e][k] = -0.5 * sigma_ * n.cross(x[t[(k + 2) % 3]] - x[t[(k + 1) % 3]]);
  }
  gather_nodal(incident_, element_forces_, F);
}

}  // namespace caps
