// The 3- and 6-point delta kernels (delta_kernel.hpp) against the conditions that define them:
// Roma, Peskin & Berger (1999) for the 3-point kernel, Bao, Kaye & Peskin (2016) for the
// 6-point one. The conditions determine each kernel uniquely, so a wrong coefficient breaks at
// least one of them; closed-form values at r = 0 pin the normalisation independently.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "delta_kernel.hpp"

using namespace caps::ft;

namespace {

constexpr Kernel kAll[] = {Kernel::Cosine4, Kernel::Peskin4, Kernel::Roma3, Kernel::Bao6};

// Σ_j (ξ − j)^p φ(ξ − j) and Σ_j φ(ξ − j)² over the stencil of ξ, and the even-j part of Σ φ.
struct Moments {
  double m[4] = {0, 0, 0, 0}, squares = 0, even = 0;
};

Moments moments(double xi, Kernel k) {
  const Stencil1D s = stencil1d(xi, k);
  Moments out;
  for (int l = 0; l < support(k); ++l) {
    const int j = s.i0 + l;
    const double r = xi - j, w = s.w[l];
    for (int p = 0; p < 4; ++p) out.m[p] += std::pow(r, p) * w;
    out.squares += w * w;
    if (j % 2 == 0) out.even += w;
  }
  return out;
}

}  // namespace

TEST(DeltaKernels, SupportAndStencilAgreeWithPhi) {
  // Every j with φ(ξ − j) ≠ 0 lies in the stencil, the stencil weights are φ(ξ − j), and
  // φ vanishes from |r| = support/2 on.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uxi(-6.0, 6.0);
  for (Kernel k : kAll) {
    const int W = support(k);
    EXPECT_EQ(kernel_phi(0.5 * W, k), 0.0);
    EXPECT_EQ(kernel_phi(-0.5 * W - 1e-9, k), 0.0);
    EXPECT_GT(kernel_phi(0.5 * W - 0.01, k), 0.0);
    for (int t = 0; t < 500; ++t) {
      const double xi = t < 8 ? 0.25 * t : uxi(rng);
      const Stencil1D s = stencil1d(xi, k);
      for (int l = W; l < kMaxSupport; ++l) EXPECT_EQ(s.w[l], 0.0);
      for (int j = -12; j <= 12; ++j) {
        const double phi = kernel_phi(xi - j, k);
        if (j < s.i0 || j >= s.i0 + W)
          EXPECT_EQ(phi, 0.0) << "xi = " << xi << ", j = " << j;
        else
          EXPECT_NEAR(s.w[j - s.i0], phi, 1e-14) << "xi = " << xi << ", j = " << j;
      }
    }
  }
}

TEST(DeltaKernels, EvenAndContinuous) {
  for (Kernel k : kAll)
    for (int t = 0; t <= 600; ++t) {
      const double r = t / 100.0 - 3.0;
      EXPECT_NEAR(kernel_phi(r, k), kernel_phi(-r, k), 1e-14) << "r = " << r;
      // No jump at the branch points (integers and half-integers).
      EXPECT_NEAR(kernel_phi(r - 1e-9, k), kernel_phi(r + 1e-9, k), 1e-7) << "r = " << r;
    }
}

TEST(DeltaKernels, Roma3Conditions) {
  // Σ φ = 1, Σ (r − j) φ = 0, Σ φ² = 1/2 at every r; φ(0) = 2/3, φ(±1) = 1/6, φ(±½) = ½.
  for (int t = 0; t <= 2000; ++t) {
    const double xi = -3.0 + t / 400.0;
    const Moments m = moments(xi, Kernel::Roma3);
    EXPECT_NEAR(m.m[0], 1.0, 1e-15) << xi;
    EXPECT_NEAR(m.m[1], 0.0, 1e-15) << xi;
    EXPECT_NEAR(m.squares, 0.5, 1e-15) << xi;
  }
  EXPECT_NEAR(kernel_phi(0.0, Kernel::Roma3), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(kernel_phi(1.0, Kernel::Roma3), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(kernel_phi(0.5, Kernel::Roma3), 0.5, 1e-15);
  EXPECT_NEAR(kernel_phi(-0.5, Kernel::Roma3), 0.5, 1e-15);
}

TEST(DeltaKernels, Bao6Conditions) {
  // Even–odd (Σ_even φ = Σ_odd φ = ½), first and third moments 0, second moment K, Σ φ² the
  // same constant at every r, and φ ≥ 0. At r = 0 the weights are closed form: φ(0) = 5/8 − K/4,
  // φ(±1) = 1/4, φ(±2) = K/8 − 1/16, φ(±3) = 0, so Σ φ² = 2(K/8 − 1/16)² + 1/8 + (5/8 − K/4)².
  const double K = 59.0 / 60.0 - std::sqrt(29.0) / 20.0;
  EXPECT_NEAR(kBao6K, K, 1e-16);
  const double c2 = K / 8 - 1.0 / 16, c0 = 5.0 / 8 - K / 4;
  const double squares = 2 * c2 * c2 + 0.125 + c0 * c0;
  EXPECT_NEAR(kernel_phi(0.0, Kernel::Bao6), c0, 1e-15);
  EXPECT_NEAR(kernel_phi(1.0, Kernel::Bao6), 0.25, 1e-15);
  EXPECT_NEAR(kernel_phi(2.0, Kernel::Bao6), c2, 1e-15);
  for (int t = 0; t <= 2000; ++t) {
    const double xi = -3.0 + t / 400.0;
    const Moments m = moments(xi, Kernel::Bao6);
    EXPECT_NEAR(m.m[0], 1.0, 1e-14) << xi;
    EXPECT_NEAR(m.even, 0.5, 1e-14) << xi;
    EXPECT_NEAR(m.m[1], 0.0, 1e-14) << xi;
    EXPECT_NEAR(m.m[2], K, 1e-13) << xi;
    EXPECT_NEAR(m.m[3], 0.0, 1e-13) << xi;
    EXPECT_NEAR(m.squares, squares, 1e-14) << xi;
    const Stencil1D s = stencil1d(xi, Kernel::Bao6);
    for (int l = 0; l < 6; ++l) EXPECT_GE(s.w[l], -1e-15) << xi;
  }
}

TEST(DeltaKernels, FourPointKernelsStillSatisfyTheirConditions) {
  // Peskin4: Σ φ = 1, even–odd, first moment 0, Σ φ² = 3/8; Cosine4: Σ φ = 1, Σ φ² = 3/8.
  for (int t = 0; t <= 1000; ++t) {
    const double xi = -2.0 + t / 250.0;
    const Moments p = moments(xi, Kernel::Peskin4), c = moments(xi, Kernel::Cosine4);
    EXPECT_NEAR(p.m[0], 1.0, 1e-15);
    EXPECT_NEAR(p.even, 0.5, 1e-15);
    EXPECT_NEAR(p.m[1], 0.0, 1e-15);
    EXPECT_NEAR(p.squares, 0.375, 1e-15);
    EXPECT_NEAR(c.m[0], 1.0, 1e-15);
    EXPECT_NEAR(c.squares, 0.375, 1e-15);
  }
}
