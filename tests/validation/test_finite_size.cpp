// (4.17) at finite size (validation/analysis/finite_size.hpp): the mean of the wall's image flow
// over the capsule's volume.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "finite_size.hpp"

using namespace caps;
using namespace caps::analysis;

namespace {

Mat3 stresslet(double s12, double s22) {  // symmetric, traceless in the shear plane
  Mat3 S = Mat3::Zero();
  S(0, 1) = S(1, 0) = s12;
  S(1, 1) = s22;
  S(0, 0) = -s22;
  return S;
}

}  // namespace

TEST(FiniteSizeDrift, CentreIsTheStressletDrift) {
  // The image flow at the pole is (4.17): −(9/(64π)) S₂₂/h².
  for (double h : {1.5, 2.5, 4.0}) {
    const FiniteSizeDrift d = image_drift_over_volume(stresslet(2.0, -3.0), h, 1, 1, 1, 0.3);
    EXPECT_NEAR(d.centre, 9.0 / (64 * std::numbers::pi) * 3.0 / (h * h), 1e-12);
  }
}

TEST(FiniteSizeDrift, SmallBodyTendsToTheCentre) {
  // The volume mean differs from the centre value by O((size/h)²).
  const Mat3 S = stresslet(2.0, -3.0);
  const double h = 2.0;
  const FiniteSizeDrift a = image_drift_over_volume(S, h, 0.2, 0.1, 0.1, 0.4);
  const FiniteSizeDrift b = image_drift_over_volume(S, h, 0.1, 0.05, 0.05, 0.4);
  const double ea = std::abs(a.volume / a.centre - 1), eb = std::abs(b.volume / b.centre - 1);
  EXPECT_LT(ea, 0.02);
  EXPECT_NEAR(ea / eb, 4.0, 0.4);  // second order in the size
}

TEST(FiniteSizeDrift, QuadratureConverges) {
  // An elongated capsule close to the wall: 12 points per direction against 24.
  const Mat3 S = stresslet(3.0, -6.0);
  const FiniteSizeDrift a = image_drift_over_volume(S, 1.5, 1.35, 0.75, 0.95, 0.33, 12);
  const FiniteSizeDrift b = image_drift_over_volume(S, 1.5, 1.35, 0.75, 0.95, 0.33, 24);
  EXPECT_NEAR(a.volume / b.volume, 1.0, 1e-5);
}
