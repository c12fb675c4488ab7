#pragma once
// One-dimensional 4-point regularised delta kernels (in grid units) and their weights on the
// four grid points around a position. The 3-D kernel is the tensor product
// δ_h(x) = φ(x/dx) φ(y/dy) φ(z/dz) / (dx dy dz).
//
// Kernel::Cosine4 (the default, the seed paper's choice): φ(r) = (1 + cos(πr/2))/4, |r| < 2.
//   Σ_j φ(r − j) = 1 and Σ_j φ(r − j)² = 3/8 for every r, but the first moment
//   Σ_j (r − j) φ(r − j) is not zero: it vanishes only at integer and half-integer r and
//   reaches ±0.0211 in between, so interpolation of a linear field is not exact with it.
// Kernel::Peskin4 (Peskin 2002, eq. 6.27): the 4-point kernel defined by the zeroth and first
//   moment conditions, Σ φ² = 3/8 and the even–odd condition; linear fields and torques are
//   reproduced exactly.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace caps::ft {

enum class Kernel { Cosine4, Peskin4 };

// φ(r) itself, for tests and reference; production code uses weights4().
inline double kernel_phi(double r, Kernel k = Kernel::Cosine4) {
  const double a = std::abs(r);
  if (a >= 2.0) return 0.0;
  if (k == Kernel::Cosine4) return 0.25 * (1.0 + std::cos(0.5 * std::numbers::pi * a));
  if (a <= 1.0) return (3.0 - 2.0 * a + std::sqrt(1.0 + 4.0 * a - 4.0 * a * a)) / 8.0;
  return (5.0 - 2.0 * a - std::sqrt(std::max(0.0, -7.0 + 12.0 * a - 4.0 * a * a))) / 8.0;
}

// Weights on the points i0 + m, m = 0..3, for a position ξ (in grid units) with
// u = ξ − (i0 + 1) ∈ [0, 1): w[m] = φ(u + 1 − m). One sincos (or two square roots) per call
// instead of four kernel evaluations; the four cosines are quarter-period shifts of one.
inline std::array<double, 4> weights4(double u, Kernel k = Kernel::Cosine4) {
  if (k == Kernel::Cosine4) {
    const double c = std::cos(0.5 * std::numbers::pi * u), s = std::sin(0.5 * std::numbers::pi * u);
    return {0.25 * (1.0 - s), 0.25 * (1.0 + c), 0.25 * (1.0 + s), 0.25 * (1.0 - c)};
  }
  // Inner points from the |r| ≤ 1 branch; the outer ones from φ(r) + φ(r ∓ 2) = 1/2.
  const double w1 = (3.0 - 2.0 * u + std::sqrt(1.0 + 4.0 * u - 4.0 * u * u)) / 8.0;
  const double v = 1.0 - u;
  const double w2 = (3.0 - 2.0 * v + std::sqrt(1.0 + 4.0 * v - 4.0 * v * v)) / 8.0;
  return {0.5 - w2, w1, w2, 0.5 - w1};
}

// Stencil of a position ξ (grid units): first index i0 = ⌊ξ⌋ − 1 and the four weights.
struct Stencil1D {
  int i0;
  std::array<double, 4> w;
};

inline Stencil1D stencil1d(double xi, Kernel k = Kernel::Cosine4) {
  const double f = std::floor(xi);
  return {static_cast<int>(f) - 1, weights4(xi - f, k)};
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
