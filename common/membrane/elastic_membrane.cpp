#include "membrane/elastic_membrane.hpp"

#include <cmath>

#include "membrane/nodal_gather.hpp"

namespace caps {

namespace {

// Principal values and first principal direction of a symmetric 2×2 tensor, closed form.
struct Eig2 {
  double big, small;
  Eigen::Vector2d v1;
};
Eig2 eig_sym2(const Eigen::Matrix2d& C) {
  const double m = 0.5 * (C(0, 0) + C(1, 1));
  const double h = 0.5 * (C(0, 0) - C(1, 1));
  const double d = std::hypot(h, C(0, 1));
  const double theta = 0.5 * std::atan2(C(0, 1), h);
  return {m + d, m - d, Eigen::Vector2d(std::cos(theta), std::sin(theta))};
}

}  // namespace

ElasticMembrane::ElasticMembrane(const SurfaceMesh& reference, std::shared_ptr<const MembraneLaw> law)
    : tri_(reference.tri), law_(std::move(law)) {
  ref_.resize(tri_.size());
  incident_.resize(reference.num_nodes());
  for (int n = 0; n < reference.num_nodes(); ++n) incident_[n] = reference.incident(n);
  for (std::size_t e = 0; e < tri_.size(); ++e) {
    const Vec3& x0 = reference.x[tri_[e][0]];
    const Vec3 a = reference.x[tri_[e][1]] - x0, b = reference.x[tri_[e][2]] - x0;
    // Orthonormal in-plane frame: t1 along the first edge, t2 in the plane.
    const Vec3 t1 = a.normalized();
    const Vec3 t2 = (b - b.dot(t1) * t1).normalized();
    Eigen::Matrix2d E0;
    E0 << a.dot(t1), b.dot(t1), 0.0, b.dot(t2);
    ref_[e].A0 = 0.5 * a.cross(b).norm();
    if (!(ref_[e].A0 > 0)) throw std::invalid_argument("ElasticMembrane: degenerate reference triangle");
    ref_[e].E0inv = E0.inverse();
  }
  element_forces_.resize(tri_.size());
}

Eigen::Matrix<double, 3, 2> ElasticMembrane::deformation(const Points& x, int e) const {
  const auto& t = tri_[e];
  Eigen::Matrix<double, 3, 2> cur;
  cur.col(0) = x[t[1]] - x[t[0]];
  cur.col(1) = x[t[2]] - x[t[0]];
  return cur * ref_[e].E0inv;
}

ElementStrain ElasticMembrane::strain(const Points& x, int e) const {
  const auto F = deformation(x, e);
  const Eig2 c = eig_sym2(F.transpose() * F);
  return {std::sqrt(c.big), std::sqrt(std::max(c.small, 0.0)), c.v1};
}

double ElasticMembrane::energy(const Points& x) const {
  double E = 0.0;
#pragma omp parallel for reduction(+ : E) schedule(static)
  for (int e = 0; e < static_cast<int>(tri_.size()); ++e) {
    const ElementStrain s = strain(x, e);
    E += ref_[e].A0 * law_->energy(s.l1, s.l2);
  }
  return E;
}

double ElasticMembrane::reference_area() const {
  double A = 0.0;
  for (const auto& r : ref_) A += r.A0;
  return A;
}

void ElasticMembrane::forces(const Points& x, Points& F) const {
  const int ne = static_cast<int>(tri_.size());
#pragma omp parallel for schedule(static)
  for (int e = 0; e < ne; ++e) {
    const auto Fd = deformation(x, e);
    const Eig2 c = eig_sym2(Fd.transpose() * Fd);
    const double l1 = std::sqrt(c.big), l2 = std::sqrt(std::max(c.small, 0.0));
    const Tensions tau = law_->tensions(l1, l2);
    // Second Piola–Kirchhoff tension S = Σ (λ_b τ_a / λ_a) g_a g_aᵀ, written as
    // S₂ I + (S₁ − S₂) g₁g₁ᵀ so that equal stretches need no principal direction.
    const double S1 = tau.t1 * l2 / l1, S2 = tau.t2 * l1 / l2;
    const Eigen::Matrix2d S = S2 * Eigen::Matrix2d::Identity() + (S1 - S2) * c.v1 * c.v1.transpose();
    // ∂E/∂[e1 e2] = A₀ F S E0⁻ᵀ; node 0 takes minus the sum.
    const Eigen::Matrix<double, 3, 2> dE = ref_[e].A0 * Fd * S * ref_[e].E0inv.transpose();
    element_forces_[e][1] = -dE.col(0);
    element_forces_[e][2] = -dE.col(1);
    element_forces_[e][0] = dE.col(0) + dE.col(1);
  }
  gather_nodal(incident_, element_forces_, F);
}

}  // namespace caps
