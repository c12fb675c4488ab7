// Identities of the free-space and Blake (1971) Green's functions, checked by finite
// differences, and the image-stresslet drift coefficient 9/(64π) recovered from the kernel.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <type_traits>
#include <vector>

#include "diagnostics/stresslet.hpp"
#include "green_blake.hpp"
#include "green_free.hpp"
#include "stress_blake.hpp"
#include "theory/theory.hpp"

using namespace caps;
using namespace caps::bem;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStep = 1e-3;

// Field points x and poles y, all above the wall (x₂ ≥ 0, y₂ > 0), x ≠ y.
const std::vector<std::pair<Vec3, Vec3>> kPairs = {
    {Vec3(1.1, 0.7, 0.5), Vec3(0.3, 1.2, -0.4)},
    {Vec3(-0.4, 2.5, 0.2), Vec3(0.1, 1.5, 0.0)},
    {Vec3(0.2, 0.1, -0.9), Vec3(0.0, 0.8, 0.3)},
    {Vec3(2.0, 3.0, 1.0), Vec3(-1.0, 2.2, 0.5)},
};

// Fourth-order central first and second derivatives along e_k.
// Results are evaluated (not Eigen expressions, which would outlive their temporaries).
template <class F, class R = std::invoke_result_t<F, Vec3>>
R d1(const F& f, const Vec3& x, int k) {
  const Vec3 e = Vec3::Unit(k) * kStep;
  return ((f(x - 2 * e) - 8.0 * f(x - e)) + (8.0 * f(x + e) - f(x + 2 * e))) / (12.0 * kStep);
}
template <class F, class R = std::invoke_result_t<F, Vec3>>
R d2(const F& f, const Vec3& x, int k) {
  const Vec3 e = Vec3::Unit(k) * kStep;
  return (-(f(x - 2 * e) + f(x + 2 * e)) + 16.0 * (f(x - e) + f(x + e)) - 30.0 * f(x)) /
         (12.0 * kStep * kStep);
}

// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n).
void gauss_legendre(int n, std::vector<double>& t, std::vector<double>& w) {
  t.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int m = 2; m <= n; ++m) {
        const double p2 = ((2.0 * m - 1.0) * z * p1 - (m - 1.0) * p0) / m;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    t[i] = z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

// ∫ T_ijk(x, pole) n_k dS(x) over the sphere |x − c| = a, n outward, as M(i, j).
Mat3 sphere_double_layer(const std::function<Tensor3(const Vec3&, const Vec3&)>& T, const Vec3& c,
                         double a, const Vec3& pole) {
  const int nt = 80, np = 160;
  std::vector<double> t, w;
  gauss_legendre(nt, t, w);
  Mat3 M = Mat3::Zero();
  for (int i = 0; i < nt; ++i) {
    const double st = std::sqrt(1.0 - t[i] * t[i]);
    for (int p = 0; p < np; ++p) {
      const double ph = 2.0 * kPi * p / np;
      const Vec3 n(st * std::cos(ph), t[i], st * std::sin(ph));
      const Tensor3 Tx = T(c + a * n, pole);
      const double dA = a * a * w[i] * 2.0 * kPi / np;
      for (int j = 0; j < 3; ++j) M.col(j) += dA * (Tx[j] * n);
    }
  }
  return M;
}

}  // namespace

TEST(GreenFree, StokesletStressIdentity) {
  // Free-space T_ijk = −δ_ik p_j + ∂_k S_ij + ∂_i S_kj.
  const Vec3 y(0.2, -0.1, 0.4), x(1.0, 0.5, -0.3);
  const auto S = [&](const Vec3& z) { return stokeslet(z - y); };
  const Tensor3 T = stokeslet_stress(x - y);
  const Vec3 p = stokeslet_pressure(x - y);
  Mat3 dS[3];
  for (int k = 0; k < 3; ++k) dS[k] = d1(S, x, k);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const double ref = -(i == k ? p(j) : 0.0) + dS[k](i, j) + dS[i](k, j);
        EXPECT_NEAR(T[j](i, k), ref, 1e-8) << i << j << k;
      }
}

TEST(GreenFree, SphereDoubleLayerInsideOutside) {
  // n outward: ∫ T_ijk n_k dS = −8π δ_ij for a pole inside, 0 outside (T^FS = −6 r r r / r⁵).
  const Vec3 c(0.0, 3.0, 0.0);
  const auto T = [](const Vec3& x, const Vec3& y) { return stokeslet_stress(x - y); };
  const Mat3 in = sphere_double_layer(T, c, 1.0, Vec3(0.2, 3.1, -0.3));
  const Mat3 out = sphere_double_layer(T, c, 1.0, Vec3(1.5, 3.0, 0.4));
  EXPECT_LT((in + 8.0 * kPi * Mat3::Identity()).norm(), 1e-10);
  EXPECT_LT(out.norm(), 1e-10);
}

TEST(GreenBlake, VanishesOnWall) {
  const std::vector<Vec3> poles = {Vec3(0, 0.5, 0), Vec3(0.3, 1.2, -0.4), Vec3(-2, 4, 1)};
  for (const Vec3& y : poles)
    for (double x1 : {-3.0, -0.2, 0.0, 0.7})
      for (double x3 : {-1.0, 0.0, 2.5}) {
        const Mat3 G = blake_G(Vec3(x1, 0.0, x3), y);
        EXPECT_LT(G.cwiseAbs().maxCoeff(), 1e-14 * stokeslet(Vec3(x1, 0.0, x3) - y).norm());
      }
}

TEST(GreenBlake, DivergenceFree) {
  for (const auto& [x, y] : kPairs) {
    const auto G = [&](const Vec3& z) { return blake_G(z, y); };
    Mat3 dG[3];
    for (int k = 0; k < 3; ++k) dG[k] = d1(G, x, k);
    for (int j = 0; j < 3; ++j) {
      const double div = dG[0](0, j) + dG[1](1, j) + dG[2](2, j);
      const double scale = std::abs(dG[0](0, j)) + std::abs(dG[1](1, j)) + std::abs(dG[2](2, j));
      EXPECT_LT(std::abs(div), 1e-6 * scale) << "j = " << j;
    }
  }
}

TEST(GreenBlake, StokesEquation) {
  // ∇²G_ij = ∂_i p_j (μ∇²u = ∇p with the common 1/(8π)).
  for (const auto& [x, y] : kPairs) {
    const auto G = [&](const Vec3& z) { return blake_G(z, y); };
    const auto p = [&](const Vec3& z) { return blake_p(z, y); };
    const Mat3 lap = d2(G, x, 0) + d2(G, x, 1) + d2(G, x, 2);
    Mat3 gradp;  // gradp(i, j) = ∂_i p_j
    for (int i = 0; i < 3; ++i) gradp.row(i) = d1(p, x, i).transpose();
    EXPECT_LT((lap - gradp).norm(), 1e-6 * gradp.norm());
    EXPECT_GT(gradp.norm(), 1e-3);
  }
}

TEST(GreenBlake, ReciprocalSymmetry) {
  for (const auto& [x, y] : kPairs) {
    const Mat3 a = blake_G(x, y), b = blake_G(y, x);
    if (x(1) > 0) {
      EXPECT_LT((a - b.transpose()).norm(), 1e-13 * a.norm());
    }
    EXPECT_LT((blake_image_G(x, y) - blake_image_G(y, x).transpose()).norm(), 1e-13 * a.norm());
  }
}

TEST(GreenBlake, FreeSpaceLimitFarFromWall) {
  // Separation 0.37, height 1000: the image is O(1/h) relative to S, here below 2e-3.
  for (double H : {1e3, 1e5}) {
    const Vec3 y(0.0, H, 0.0), x = y + Vec3(0.3, 0.2, -0.1);
    const Mat3 S = stokeslet(x - y);
    EXPECT_LT((blake_G(x, y) - S).norm(), 2.0 / H * S.norm());
    EXPECT_LT((blake_p(x, y) - stokeslet_pressure(x - y)).norm(),
              2.0 / H * stokeslet_pressure(x - y).norm());
  }
}

TEST(GreenBlake, StressFromVelocityAndPressure) {
  // T_ijk = −δ_ik p_j + ∂_k G_ij + ∂_i G_kj, for the full kernel and for the image part.
  for (bool image : {false, true})
    for (const auto& [x, y] : kPairs) {
      const auto G = [&](const Vec3& z) { return image ? blake_image_G(z, y) : blake_G(z, y); };
      const Tensor3 T = image ? blake_image_T(x, y) : blake_T(x, y);
      const Vec3 p = image ? blake_image_p(x, y) : blake_p(x, y);
      Mat3 dG[3];
      for (int k = 0; k < 3; ++k) dG[k] = d1(G, x, k);
      double scale = 0.0, err = 0.0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k) {
            const double ref = -(i == k ? p(j) : 0.0) + dG[k](i, j) + dG[i](k, j);
            err = std::max(err, std::abs(T[j](i, k) - ref));
            scale = std::max(scale, std::abs(ref));
            EXPECT_EQ(T[j](i, k), T[j](k, i));  // T_ijk = T_kji
          }
      EXPECT_LT(err, 1e-7 * scale) << (image ? "image" : "full");
    }
}

TEST(GreenBlake, StressDivergenceFree) {
  for (const auto& [x, y] : kPairs) {
    const auto T = [&](const Vec3& z) { return blake_T(z, y); };
    for (int j = 0; j < 3; ++j) {
      const auto Tj = [&](const Vec3& z) { return T(z)[j]; };
      Vec3 div = Vec3::Zero();
      double scale = 0.0;
      for (int k = 0; k < 3; ++k) {
        const Vec3 dk = d1(Tj, x, k).col(k);  // ∂_k T_ijk, i = 0..2
        div += dk;
        scale += dk.cwiseAbs().maxCoeff();
      }
      EXPECT_LT(div.cwiseAbs().maxCoeff(), 1e-6 * scale) << "j = " << j;
    }
  }
}

TEST(GreenBlake, SphereDoubleLayerWithWall) {
  // The image is regular inside a sphere above the wall: −8π δ_ij inside, 0 outside.
  const Vec3 c(0.0, 1.5, 0.0);
  const auto T = [](const Vec3& x, const Vec3& y) { return blake_T(x, y); };
  const Mat3 in = sphere_double_layer(T, c, 1.0, Vec3(0.2, 1.3, -0.3));
  const Mat3 out = sphere_double_layer(T, c, 1.0, Vec3(1.8, 1.2, 0.4));
  EXPECT_LT((in + 8.0 * kPi * Mat3::Identity()).norm(), 1e-9);
  EXPECT_LT(out.norm(), 1e-9);
}

TEST(GreenBlake, ImageStressletDriftCoefficients) {
  // From the kernel: V_y = −9 S₂₂/(64πH²), V_x = −3 S₁₂/(32πH²), V_z = −3 S₂₃/(32πH²).
  // 9/(64π) = 0.0447623 (the seed's (4.17) prints 0.4476).
  for (double H : {1.2, 1.5, 3.0, 10.0}) {
    const Vec3 yc(0.4, H, -0.7);
    // Traceless unit S₂₂ (S is the symmetric traceless stresslet).
    const Mat3 S22 = Vec3(-0.5, 1.0, -0.5).asDiagonal();
    const Vec3 u22 = stresslet_image_velocity(S22, yc);
    EXPECT_NEAR(-u22(1) * H * H, 9.0 / (64.0 * kPi), 1e-6 * 9.0 / (64.0 * kPi));
    EXPECT_NEAR(-u22(1) * H * H, 0.04476, 5e-6);
    EXPECT_LT(std::abs(u22(0)) + std::abs(u22(2)), 1e-10 / (H * H));
    // The isotropic part drives nothing (∂G_ji/∂y_i = 0 by reciprocity and ∇·G = 0), so
    // e₂e₂ acts as its traceless part diag(−1/3, 2/3, −1/3).
    EXPECT_LT(stresslet_image_velocity(Mat3::Identity(), yc).norm(), 1e-10 / (H * H));
    EXPECT_NEAR(stresslet_image_velocity(Vec3(0, 1, 0).asDiagonal(), yc)(1), u22(1) * 2.0 / 3.0,
                1e-8 * std::abs(u22(1)));
    EXPECT_NEAR(stresslet_image_velocity(-S22, yc)(1), theory::stresslet_lateral_velocity(-1.0, H),
                1e-6 * std::abs(u22(1)));

    Mat3 S12 = Mat3::Zero();
    S12(0, 1) = S12(1, 0) = 1.0;
    const Vec3 u12 = stresslet_image_velocity(S12, yc);
    EXPECT_NEAR(-u12(0) * H * H, 3.0 / (32.0 * kPi), 1e-6 * 3.0 / (32.0 * kPi));
    EXPECT_LT(std::abs(u12(1)) + std::abs(u12(2)), 1e-10 / (H * H));

    Mat3 S23 = Mat3::Zero();
    S23(1, 2) = S23(2, 1) = 1.0;
    EXPECT_NEAR(-stresslet_image_velocity(S23, yc)(2) * H * H, 3.0 / (32.0 * kPi),
                1e-6 * 3.0 / (32.0 * kPi));

    // A general S agrees with the closed form used by the diagnostics.
    Mat3 S;
    S << 0.3, -0.2, 0.1, -0.2, -0.5, 0.4, 0.1, 0.4, 0.2;
    EXPECT_LT((stresslet_image_velocity(S, yc) - stresslet_drift(S, H)).norm(),
              1e-6 * stresslet_drift(S, H).norm());
  }
}
