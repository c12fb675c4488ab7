#pragma once
// One-dimensional regularised delta kernels (in grid units) and their weights on the grid points
// around a position. The 3-D kernel is the tensor product
// δ_h(x) = φ(x/dx) φ(y/dy) φ(z/dz) / (dx dy dz).
//
// Kernel::Peskin4 (the case file's default, fronttrack.kernel; Peskin 2002, eq. 6.27): the
//   4-point kernel defined by the zeroth and first moment conditions, Σ φ² = 3/8 and the
//   even–odd condition; linear fields and torques are reproduced exactly.
// Kernel::Cosine4 (the seed paper's choice): φ(r) = (1 + cos(πr/2))/4, |r| < 2.
//   Σ_j φ(r − j) = 1 and Σ_j φ(r − j)² = 3/8 for every r, but the first moment
//   Σ_j (r − j) φ(r − j) is not zero: it vanishes only at integer and half-integer r and
//   reaches ±0.0211 in between, so interpolation of a linear field is not exact with it.
// Kernel::Roma3 (Roma, Peskin & Berger 1999): the 3-point kernel with Σ φ = 1, first moment 0
//   and Σ φ² = 1/2 (no even–odd condition: 3 points cannot satisfy it).
//   φ(r) = (1 + √(1 − 3r²))/3 for |r| ≤ ½, (5 − 3|r| − √(1 − 3(1 − |r|)²))/6 for ½ ≤ |r| ≤ 3/2.
// Kernel::Bao6 (Bao, Kaye & Peskin 2016, the "new 6-point" kernel): even–odd, first and third
//   moments 0, second moment K = 59/60 − √29/20, Σ φ² constant; C³ and non-negative. The six
//   weights at a fractional position follow from one root of a quadratic (their eq. for φ(r−3)).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace caps::ft {

enum class Kernel { Cosine4, Peskin4, Roma3, Bao6 };

// Widest support of any kernel: the size of the stencil arrays.
inline constexpr int kMaxSupport = 6;

// Number of grid points a kernel touches in one direction (its support is ± support/2 cells).
constexpr int support(Kernel k) {
  return k == Kernel::Roma3 ? 3 : k == Kernel::Bao6 ? 6 : 4;
}

// Second moment Σ_j (r − j)² φ(r − j) of the 6-point kernel (constant in r).
inline const double kBao6K = 59.0 / 60.0 - std::sqrt(29.0) / 20.0;

// Weights of the 4-point kernels on the points i0 + m, m = 0..3, for a position ξ (grid units)
// with u = ξ − (i0 + 1) ∈ [0, 1): w[m] = φ(u + 1 − m). One sincos (Cosine4) or one square root
// (Peskin4) per call instead of four kernel evaluations; the four cosines are quarter-period
// shifts of one.
inline std::array<double, 4> weights4(double u, Kernel k = Kernel::Cosine4) {
  if (k == Kernel::Cosine4) {
    const double c = std::cos(0.5 * std::numbers::pi * u), s = std::sin(0.5 * std::numbers::pi * u);
    return {0.25 * (1.0 - s), 0.25 * (1.0 + c), 0.25 * (1.0 + s), 0.25 * (1.0 - c)};
  }
  // Inner points from the |r| ≤ 1 branch, φ(u) and φ(1 − u), which share the root
  // √(1 + 4u(1 − u)); the outer ones from φ(r) + φ(r ∓ 2) = 1/2.
  const double q = std::sqrt(1.0 + 4.0 * u * (1.0 - u));
  const double w1 = (3.0 - 2.0 * u + q) / 8.0;
  const double w2 = (1.0 + 2.0 * u + q) / 8.0;
  return {0.5 - w2, w1, w2, 0.5 - w1};
}

// 3-point kernel on the points c − 1, c, c + 1 around the nearest point c, u = ξ − c ∈ [−½, ½).
inline std::array<double, 3> weights3(double u) {
  const double q = std::sqrt(std::max(0.0, 1.0 - 3.0 * u * u));
  return {(2.0 - 3.0 * u - q) / 6.0, (1.0 + q) / 3.0, (2.0 + 3.0 * u - q) / 6.0};
}

// 6-point kernel on the points ⌊ξ⌋ − 2 + m, m = 0..5, u = ξ − ⌊ξ⌋ ∈ [0, 1): w[m] = φ(u + 2 − m).
// w[5] = φ(u − 3) is the root of 28 w² + β w + γ = 0 that the other conditions leave; the rest
// are linear in it (Bao, Kaye & Peskin 2016, with their K).
inline std::array<double, 6> weights6(double u) {
  const double K = kBao6K, r = u, r2 = r * r, r3 = r2 * r;
  const double alpha = 28.0;
  const double beta = 9.0 / 4.0 - 1.5 * (K + r2) + (22.0 / 3.0 - 7.0 * K) * r - (7.0 / 3.0) * r3;
  const double gamma = 0.25 * ((161.0 / 36.0 - (59.0 / 6.0) * K + 5.0 * K * K) * 0.5 * r2 +
                               (-109.0 / 24.0 + 5.0 * K) / 3.0 * r2 * r2 + (5.0 / 18.0) * r3 * r3);
  const double disc = std::max(0.0, beta * beta - 4.0 * alpha * gamma);
  const double pm3 = (-beta + std::sqrt(disc)) / (2.0 * alpha);  // sign(3/2 − K) = +1
  const double pm2 = -3.0 * pm3 - 1.0 / 16.0 + (K + r2) / 8.0 + (3.0 * K - 1.0) * r / 12.0 + r3 / 12.0;
  const double pm1 = 2.0 * pm3 + 0.25 + (4.0 - 3.0 * K) * r / 6.0 - r3 / 6.0;
  const double p0 = 2.0 * pm3 + 5.0 / 8.0 - 0.25 * (K + r2);
  const double pp1 = -3.0 * pm3 + 0.25 - (4.0 - 3.0 * K) * r / 6.0 + r3 / 6.0;
  const double pp2 = pm3 - 1.0 / 16.0 + (K + r2) / 8.0 - (3.0 * K - 1.0) * r / 12.0 - r3 / 12.0;
  return {pp2, pp1, p0, pm1, pm2, pm3};
}

// φ(r) itself, for tests and reference; production code uses the weights above.
inline double kernel_phi(double r, Kernel k = Kernel::Cosine4) {
  const double a = std::abs(r);
  if (2.0 * a >= support(k)) return 0.0;
  switch (k) {
    case Kernel::Cosine4: return 0.25 * (1.0 + std::cos(0.5 * std::numbers::pi * a));
    case Kernel::Peskin4:
      if (a <= 1.0) return (3.0 - 2.0 * a + std::sqrt(1.0 + 4.0 * a - 4.0 * a * a)) / 8.0;
      return (5.0 - 2.0 * a - std::sqrt(std::max(0.0, -7.0 + 12.0 * a - 4.0 * a * a))) / 8.0;
    case Kernel::Roma3:
      if (a <= 0.5) return (1.0 + std::sqrt(1.0 - 3.0 * a * a)) / 3.0;
      return (5.0 - 3.0 * a - std::sqrt(std::max(0.0, 1.0 - 3.0 * (1.0 - a) * (1.0 - a)))) / 6.0;
    case Kernel::Bao6: {
      const double f = std::floor(r);
      return weights6(r - f)[static_cast<std::size_t>(2 - static_cast<int>(f))];
    }
  }
  return 0.0;
}

// Stencil of a position ξ (grid units): the first index i0 and support(k) weights (the rest 0).
struct Stencil1D {
  int i0;
  std::array<double, kMaxSupport> w;
};

inline Stencil1D stencil1d(double xi, Kernel k = Kernel::Cosine4) {
  Stencil1D s{0, {}};
  if (k == Kernel::Roma3) {
    const double c = std::floor(xi + 0.5);
    const auto w = weights3(xi - c);
    s.i0 = static_cast<int>(c) - 1;
    std::copy(w.begin(), w.end(), s.w.begin());
    return s;
  }
  const double f = std::floor(xi);
  if (k == Kernel::Bao6) {
    const auto w = weights6(xi - f);
    s.i0 = static_cast<int>(f) - 2;
    std::copy(w.begin(), w.end(), s.w.begin());
    return s;
  }
  const auto w = weights4(xi - f, k);
  s.i0 = static_cast<int>(f) - 1;
  std::copy(w.begin(), w.end(), s.w.begin());
  return s;
}

// Stencils of ξ and of ξ − ½ together (face and cell-centre positions in one direction). For the
// cosine kernel both come from one sincos: the half-cell shift is a rotation by π/4.
inline std::array<Stencil1D, 2> stencil_pair(double xi, Kernel k = Kernel::Cosine4) {
  if (k != Kernel::Cosine4) return {stencil1d(xi, k), stencil1d(xi - 0.5, k)};
  const double f = std::floor(xi), u = xi - f;
  const double c = std::cos(0.5 * std::numbers::pi * u), s = std::sin(0.5 * std::numbers::pi * u);
  const double r = 0.5 * std::numbers::sqrt2;
  const bool upper = u >= 0.5;  // then ξ − ½ lies in the same unit interval
  const double c2 = upper ? r * (c + s) : r * (c - s), s2 = upper ? r * (s - c) : r * (s + c);
  const int i0 = static_cast<int>(f) - 1;
  return {Stencil1D{i0, {0.25 * (1.0 - s), 0.25 * (1.0 + c), 0.25 * (1.0 + s), 0.25 * (1.0 - c)}},
          Stencil1D{upper ? i0 : i0 - 1,
                    {0.25 * (1.0 - s2), 0.25 * (1.0 + c2), 0.25 * (1.0 + s2), 0.25 * (1.0 - c2)}}};
}

}  // namespace caps::ft
