#include "green_blake.hpp"

#include <numbers>
#include <stdexcept>

namespace caps::bem {

Vec3 stresslet_image_velocity(const Mat3& S, const Vec3& x, const Vec3& yc) {
  if (!(yc(1) > 0)) throw std::invalid_argument("stresslet_image_velocity: pole must be above the wall");
  // The image varies on the length scale y₂, so δ = 1e-3 y₂ leaves a truncation error
  // ~δ⁴/(30 y₂⁴) ≈ 1e-14 and a round-off error ~1e-13, relative.
  const double d = 1e-3 * yc(1);
  Vec3 u = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = Vec3::Unit(k) * d;
    const Mat3 dG = (blake_image_G(x, yc - 2 * e) - 8.0 * blake_image_G(x, yc - e) +
                     8.0 * blake_image_G(x, yc + e) - blake_image_G(x, yc + 2 * e)) /
                    (12.0 * d);
    u += dG * S.col(k);  // dG(j, i) S(i, k)
  }
  return -u / (8.0 * std::numbers::pi);
}

}  // namespace caps::bem
