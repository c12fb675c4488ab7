#pragma once
// Blake (1971) Green's function for a plane no-slip wall at x₂ = 0 (index 1 in code, the
// y axis), in the form of the physics notes (cf. Pozrikidis 1992, p. 84, BEMLIB sgf_3d_w).
// Same normalisation as green_free.hpp: u_i(x) = G_ij(x, y) b_j/(8πμ) for a point force b at
// the pole y with y₂ = h > 0; i is the velocity component at x, j the force component.
//   Image point y^im = (y₁, −y₂, y₃), x̂ = x − y, X = x − y^im, R = |X|, ε = (+1, −1, +1),
//   D_ij = δ_ij/R³ − 3X_iX_j/R⁵,
//   G_ij = S_ij(x̂) − S_ij(X) + 2h ε_j [−x₂ D_ij + (δ_i2 X_j − δ_j2 X_i)/R³],
//   p_j  = 2x̂_j/r³ − 2X_j/R³ − 4h ε_j (δ_j2/R³ − 3X₂X_j/R⁵).
// The "image" functions drop the free-space Stokeslet S(x̂): they are smooth wherever
// x₂ ≥ 0 and y₂ > 0, so the BEM integrates them with ordinary quadrature and only S(x̂) with
// singular quadrature. G_ij(x, y) = G_ji(y, x) and G = 0 for x₂ = 0.
#include "green_free.hpp"

namespace caps::bem {

inline constexpr double kWallEps[3] = {1.0, -1.0, 1.0};  // ε_j

// G − S(x − y).
inline Mat3 blake_image_G(const Vec3& x, const Vec3& y) {
  const double h = y(1);
  const Vec3 X(x(0) - y(0), x(1) + h, x(2) - y(2));
  const double iR = 1.0 / X.norm();
  const double iR2 = iR * iR, iR3 = iR2 * iR, iR5 = iR3 * iR2;
  const Mat3 XX = X * X.transpose();
  // B = −x₂ D + (δ_i2 X_j − δ_j2 X_i)/R³, then column j scaled by 2h ε_j.
  Mat3 B = (-x(1)) * (Mat3::Identity() * iR3 - (3.0 * iR5) * XX);
  B.row(1) += iR3 * X.transpose();
  B.col(1) -= iR3 * X;
  Mat3 G = -(Mat3::Identity() * iR + XX * iR3);
  for (int j = 0; j < 3; ++j) G.col(j) += (2.0 * h * kWallEps[j]) * B.col(j);
  return G;
}

inline Mat3 blake_G(const Vec3& x, const Vec3& y) { return stokeslet(x - y) + blake_image_G(x, y); }

// p − 2x̂/r³.
inline Vec3 blake_image_p(const Vec3& x, const Vec3& y) {
  const double h = y(1);
  const Vec3 X(x(0) - y(0), x(1) + h, x(2) - y(2));
  const double iR = 1.0 / X.norm();
  const double iR3 = iR * iR * iR, iR5 = iR3 * iR * iR;
  Vec3 p = (-2.0 * iR3) * X + (12.0 * h * X(1) * iR5) * X.cwiseProduct(Vec3(1.0, -1.0, 1.0));
  p(1) += 4.0 * h * iR3;  // −4h ε₂ δ_22/R³ with ε₂ = −1
  return p;
}

inline Vec3 blake_p(const Vec3& x, const Vec3& y) {
  return stokeslet_pressure(x - y) + blake_image_p(x, y);
}

// Velocity at x induced by the wall image of a point stresslet S (symmetric; only its
// symmetric part acts) at y_c, taken from the kernel itself: expanding the single layer
// u_j = −(1/8π) ∫ G_ji(x, y) f_i dA about y_c gives
//   u_j(x) = −(1/(8π)) S_ik ∂G^image_ji(x, y)/∂y_k |_{y = y_c},
// the pole derivative computed by fourth-order central differences. At x = y_c this is the
// wall-induced drift of the particle: V_y = −9S₂₂/(64πH²), V_x = −3S₁₂/(32πH²).
Vec3 stresslet_image_velocity(const Mat3& S, const Vec3& x, const Vec3& yc);
inline Vec3 stresslet_image_velocity(const Mat3& S, const Vec3& yc) {
  return stresslet_image_velocity(S, yc, yc);
}

}  // namespace caps::bem
