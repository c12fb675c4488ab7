#pragma once
// Free-space Stokes Green's functions (Pozrikidis 1992, §2.2–2.3), normalised as
//   u_i(x) = G_ij(x, y) b_j / (8πμ),  p(x) = p_j b_j / (8π),  σ_ik(x) = T_ijk b_j / (8π)
// for a point force b at the pole y, with r = x − y.
// Third-order tensors are stored as Tensor3 T with T[j](i, k) = T_ijk: j is the point-force
// index, so T[j] is 8π × the (symmetric) stress field of a unit force along e_j.
#include <array>
#include <cmath>

#include "types.hpp"

namespace caps::bem {

using Tensor3 = std::array<Mat3, 3>;  // T[j](i, k) = T_ijk

// Stokeslet S_ij(r) = δ_ij/r + r_i r_j/r³.
inline Mat3 stokeslet(const Vec3& r) {
  const double ir = 1.0 / r.norm();
  const double ir3 = ir * ir * ir;
  return Mat3::Identity() * ir + (r * r.transpose()) * ir3;
}

// Stokeslet pressure p_j = 2 r_j / r³.
inline Vec3 stokeslet_pressure(const Vec3& r) {
  const double ir = 1.0 / r.norm();
  return (2.0 * ir * ir * ir) * r;
}

// Stokeslet stress T_ijk = −6 r_i r_j r_k / r⁵.
inline Tensor3 stokeslet_stress(const Vec3& r) {
  const double ir2 = 1.0 / r.squaredNorm();
  const double c = -6.0 * ir2 * ir2 * std::sqrt(ir2);
  const Mat3 rr = r * r.transpose();
  return {(c * r(0)) * rr, (c * r(1)) * rr, (c * r(2)) * rr};
}

// K with (K u)_j = u_i T_ijk n_k: the double-layer density matrix at one surface point.
// Row j of K is (T[j] n)ᵀ (T[j] is symmetric).
inline Mat3 double_layer_matrix(const Tensor3& T, const Vec3& n) {
  Mat3 K;
  for (int j = 0; j < 3; ++j) K.row(j) = (T[j] * n).transpose();
  return K;
}

// Stress of the force b (σ_ik × 8π): Σ_j T[j] b_j.
inline Mat3 contract_force(const Tensor3& T, const Vec3& b) {
  return T[0] * b(0) + T[1] * b(1) + T[2] * b(2);
}

}  // namespace caps::bem
