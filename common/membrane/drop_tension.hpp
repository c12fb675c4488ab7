#pragma once
// Interfacial tension of a viscous drop: E = σ_s × area, F_node = −σ_s ∂(area)/∂x_node.
// For a sphere this is the discrete form of f = σ_s (∇·n) n (4.13), pointing inward on the node.
#include "membrane/interface_force.hpp"

namespace caps {

class DropTension final : public InterfaceForce {
 public:
  DropTension(const SurfaceMesh& mesh, double sigma);
  double energy(const Points& x) const override;
  void forces(const Points& x, Points& F) const override;
  double sigma() const { return sigma_; }

 private:
  std::vector<Triangle> tri_;
  std::vector<std::vector<Incidence>> incident_;
  double sigma_;
  mutable std::vector<std::array<Vec3, 3>> element_forces_;
};

}  // namespace caps
