#include "diagnostics/stresslet.hpp"

#include <numbers>

namespace caps {

Mat3 symmetric_traceless(const Mat3& S) {
  const Mat3 s = 0.5 * (S + S.transpose());
  return s - (s.trace() / 3.0) * Mat3::Identity();
}

Mat3 stresslet_membrane(const Points& x, const Points& F, const Vec3& xc) {
  Mat3 S = Mat3::Zero();
  for (std::size_t n = 0; n < x.size(); ++n) S += (-F[n]) * (x[n] - xc).transpose();
  return symmetric_traceless(S);
}

Mat3 stresslet_viscosity_ratio(const Points& x, const std::vector<Triangle>& tri, const Points& u,
                               double lambda) {
  Mat3 S = Mat3::Zero();
  for (const auto& t : tri) {
    const Vec3 nA = 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);  // area × outward normal
    const Vec3 um = (u[t[0]] + u[t[1]] + u[t[2]]) / 3.0;                    // exact for linear u
    S += um * nA.transpose() + nA * um.transpose();
  }
  return symmetric_traceless(-(1.0 - lambda) * S);
}

Vec3 stresslet_drift(const Mat3& S, double H) {
  const double pi = std::numbers::pi, h2 = H * H;
  return {-3.0 * S(0, 1) / (32.0 * pi * h2), -9.0 * S(1, 1) / (64.0 * pi * h2),
          -3.0 * S(1, 2) / (32.0 * pi * h2)};
}

}  // namespace caps
