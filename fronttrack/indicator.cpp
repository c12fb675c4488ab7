#include "indicator.hpp"

#include <algorithm>

#include "mesh/geometry.hpp"
#include "operators.hpp"

namespace caps::ft {

IndicatorFunction::IndicatorFunction(const Grid& g)
    : g_(g),
      poisson_(g, Loc::Centre, Bc::Neumann, Planning::Estimate),
      G_(g),
      div_(g, g.ny) {}

void IndicatorFunction::compute(const SurfaceMesh& mesh, const Points& X, Field& I) {
  stencils_.assign(g_, X, Kernel::Cosine4, WallMode::NeumannGradient);
  Points nA = node_area_vectors(mesh, X);  // serial, fixed order: deterministic
  for (Vec3& v : nA) v = -v;
  clear_planes(G_, G_planes_);  // the rest of G is zero from the start
  spread(stencils_, nA, G_);
  G_planes_ = touched_planes(stencils_);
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
