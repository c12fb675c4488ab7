#include "indicator.hpp"

#include <algorithm>

#include "diagnostics/shape.hpp"
#include "operators.hpp"

namespace caps::ft {

Points area_weighted_normals(const SurfaceMesh& mesh, const Points& X) {
  Points nA(X.size(), Vec3::Zero());
  // Serial gather in triangle order: deterministic, and cheap next to the Poisson solve.
  for (const Triangle& t : mesh.tri) {
    const Vec3 a = (X[t[1]] - X[t[0]]).cross(X[t[2]] - X[t[0]]) / 6.0;  // (area vector) / 3
    for (int v = 0; v < 3; ++v) nA[t[v]] += a;
  }
  return nA;
}

IndicatorFunction::IndicatorFunction(const Grid& g)
    : g_(g),
      poisson_(g, Location::CellY, Bc::Neumann, Planning::Estimate),
      G_(g),
      div_(g, g.ny) {}

void IndicatorFunction::compute(const SurfaceMesh& mesh, const Points& X, Field& I) {
  stencils_.assign(g_, X, Kernel::Cosine4, WallMode::NeumannGradient);
  Points nA = area_weighted_normals(mesh, X);
  for (Vec3& v : nA) v = -v;
  for (Field* c : {&G_.u, &G_.v, &G_.w}) std::fill(c->data.begin(), c->data.end(), 0.0);
  spread(stencils_, nA, G_);
  divergence(G_, div_);
  poisson_.solve(0.0, -1.0, div_, I);  // ∇²I = ∇·G, zero mean
  const double shift = volume(X, mesh.tri) / (g_.Lx * g_.Ly * g_.Lz);
  raw_min = 1e300;
  raw_max = -1e300;
  for (double& v : I.data) {
    v += shift;
    raw_min = std::min(raw_min, v);
    raw_max = std::max(raw_max, v);
    v = std::clamp(v, 0.0, 1.0);
  }
}

}  // namespace caps::ft
