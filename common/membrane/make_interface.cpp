#include "membrane/make_interface.hpp"

#include "laws/law.hpp"
#include "membrane/drop_tension.hpp"
#include "membrane/elastic_membrane.hpp"
#include "mesh/icosphere.hpp"

namespace caps {

SurfaceMesh initial_mesh(const Case& c) {
  const auto& p = c.particle;
  return icosphere(p.mesh_level, p.radius, Vec3(p.x0, p.h0, p.z0));
}

double interface_modulus(const Case& c) {
  return c.flow.shear_rate * c.particle.radius / c.particle.capillary;
}

std::unique_ptr<InterfaceForce> make_interface_force(const Case& c, const SurfaceMesh& reference) {
  if (c.is_drop()) return std::make_unique<DropTension>(reference, interface_modulus(c));
  LawParameters lp{c.particle.law, interface_modulus(c), c.particle.C, c.particle.A};
  return std::make_unique<ElasticMembrane>(reference, make_law(lp));
}

}  // namespace caps
