#pragma once
// Membrane forces on flat linear triangles (the paper's §3 element approach): each element
// keeps its undeformed edge frame, the strain is homogeneous inside it, the principal stretches
// come from the in-plane right Cauchy–Green tensor, the law gives the principal tensions
// (2.4)/(2.6)/(2.8), and the nodal forces are the exact derivative of E = Σ A₀ W(λ₁, λ₂).
#include <Eigen/Dense>
#include <memory>

#include "laws/law.hpp"
#include "membrane/interface_force.hpp"

namespace caps {

struct ElementStrain {
  double l1, l2;        // principal stretches, λ₁ ≥ λ₂
  Eigen::Vector2d g1;   // principal direction of λ₁ in the element's reference frame
};

class ElasticMembrane final : public InterfaceForce {
 public:
  // The reference (undeformed) configuration is the mesh's current node positions.
  ElasticMembrane(const SurfaceMesh& reference, std::shared_ptr<const MembraneLaw> law);

  double energy(const Points& x) const override;
  void forces(const Points& x, Points& F) const override;
  ElementStrain strain(const Points& x, int element) const;

  const MembraneLaw& law() const { return *law_; }
  double reference_area() const;

 private:
  struct Reference {
    double A0;
    Eigen::Matrix2d E0inv;  // inverse of the reference edge matrix in the element frame
  };
  Eigen::Matrix<double, 3, 2> deformation(const Points& x, int e) const;  // F = [e1 e2] E0⁻¹

  std::vector<Triangle> tri_;
  std::vector<Reference> ref_;
  std::vector<std::vector<Incidence>> incident_;
  std::shared_ptr<const MembraneLaw> law_;
  mutable std::vector<std::array<Vec3, 3>> element_forces_;
};

}  // namespace caps
