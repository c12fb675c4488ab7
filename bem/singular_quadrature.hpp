#pragma once
// Quadrature of a 1/r-singular integrand over a flat triangle whose vertex x₀ is the
// singular point (the elements adjacent to a target node). The Duffy map
//   y(u, v) = x₀ + u (x₁ − x₀) + u v (x₂ − x₁),  (u, v) ∈ [0, 1]²,  dA = 2A u du dv
// cancels the 1/r (r ∝ u), leaving a smooth integrand for tensor Gauss–Legendre rules
// (the polar-coordinate idea in a square). The measured error is in tests/bem.
#include <vector>

#include "types.hpp"

namespace caps::bem {

struct DuffyPoint {
  double b1, b2;  // barycentric weights of x₁ and x₂ (x₀ has 1 − b1 − b2)
  double w;       // weight; multiply by 2A (twice the triangle area)
};

// n × n Gauss–Legendre points of the Duffy-mapped unit triangle.
const std::vector<DuffyPoint>& duffy_rule(int n);

}  // namespace caps::bem
