#pragma once
// Stress tensor of the Blake (1971) wall Stokeslet (physics notes; Pozrikidis 1992, p. 84),
// σ_ik(x) = T_ijk(x, y) b_j/(8π), stored as T[j](i, k) (green_free.hpp). With the notation
// of green_blake.hpp and h = y₂:
//   P_ijk = ε_j [−6(δ_ij X_k + δ_jk X_i + δ_ik X_j)/R⁵ + 30 X_iX_jX_k/R⁷]
//   T_ijk = −6x̂_ix̂_jx̂_k/r⁵ + 6X_iX_jX_k/R⁵ − 2h x₂ P_ijk
//           − (12h/R⁵)(ε_j δ_ik X₂X_j + δ_j2 X_iX_k),
// derived from G and p of green_blake.hpp (P_ijk = 2ε_j ∂_k D_ij). The physics notes' version
// carries an extra +2h² P_ijk (a mix of the x₂ and X₂ = x₂ + h forms, −2h x₂ P =
// 2h² P − 2h X₂ P); that term is itself divergence-free, so only the test of
// T_ijk = −δ_ik p_j + ∂_k G_ij + ∂_i G_kj detects it.
// T_ijk = T_kji, T_ijk = −δ_ik p_j + ∂_k G_ij + ∂_i G_kj and ∂_k T_ijk = 0. The double layer
// ∫ u_i T_ijk(x, x₀) n_k dS(x) takes x on the surface and the pole at x₀; with n outward,
// ∫ T_ijk n_k dS = −8π δ_ij for a pole inside the surface and 0 outside (the image is
// regular inside, so this holds for the wall kernel too).
#include "green_blake.hpp"

namespace caps::bem {

// T − T^FS(x − y): the regular image part.
inline Tensor3 blake_image_T(const Vec3& x, const Vec3& y) {
  const double h = y(1);
  const Vec3 X(x(0) - y(0), x(1) + h, x(2) - y(2));
  const double iR2 = 1.0 / X.squaredNorm();
  const double iR5 = iR2 * iR2 * std::sqrt(iR2), iR7 = iR5 * iR2;
  const double c = -2.0 * h * x(1);
  const Mat3 XX = X * X.transpose();
  Tensor3 T;
  for (int j = 0; j < 3; ++j) {
    const double ej = kWallEps[j], Xj = X(j);
    const double a = 6.0 * Xj * iR5 + 30.0 * c * ej * Xj * iR7 - (j == 1 ? 12.0 * h * iR5 : 0.0);
    const double b = -6.0 * c * ej * Xj * iR5 - 12.0 * h * ej * X(1) * Xj * iR5;
    const double s = -6.0 * c * ej * iR5;
    T[j] = a * XX + b * Mat3::Identity();
    T[j].row(j) += s * X.transpose();
    T[j].col(j) += s * X;
  }
  return T;
}

inline Tensor3 blake_T(const Vec3& x, const Vec3& y) {
  Tensor3 T = blake_image_T(x, y);
  const Tensor3 F = stokeslet_stress(x - y);
  for (int j = 0; j < 3; ++j) T[j] += F[j];
  return T;
}

}  // namespace caps::bem
