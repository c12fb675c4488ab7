#pragma once
// Indicator function I of the front (1 inside the capsule or drop, 0 outside), the usual
// front-tracking construction (Tryggvason et al. 2001, J. Comput. Phys. 169):
//   ∇I = −n δ_S  ⇒  ∇²_h I = ∇_h·G,  G = −Σ_n (n ΔA)_n δ_h(x − X_n),
// with (n ΔA)_n the area-weighted outward normal of node n (a third of each incident
// triangle's area vector, so Σ_n (n ΔA)_n = ∮ n dA = 0 exactly). G lives on the faces like a
// velocity (spread_interp); near a wall the kernel is folded as the gradient of a scalar with
// ∂I/∂y = 0 (WallMode::NeumannGradient), and the Poisson problem has Neumann walls. Its solution
// is fixed up to a constant: the constant makes Σ I dV equal the front's enclosed volume. I is
// then clipped to [0, 1] (the smoothed jump over- and undershoots by a few per cent next to
// the front); clipping changes Σ I dV by less than 1e-3 V at the paper's resolution
// (tests/fronttrack/test_indicator.cpp).
#include "fft_solver.hpp"
#include "grid.hpp"
#include "mesh/surface_mesh.hpp"
#include "spread_interp.hpp"

namespace caps::ft {

class IndicatorFunction {
 public:
  explicit IndicatorFunction(const Grid& g);
  // I at the cell centres for the front at X (mesh gives the connectivity). Throws
  // std::runtime_error if a node is within 0.25 dy of a wall.
  void compute(const SurfaceMesh& mesh, const Points& X, Field& I);
  // Before clipping, of the last compute(): min and max of I.
  double raw_min = 0.0, raw_max = 0.0;

 private:
  Grid g_;
  FftSolver poisson_;
  DeltaStencils stencils_;
  Velocity G_;
  PlaneRange G_planes_;  // the planes of G_ the last spread wrote
  Field div_;
};

}  // namespace caps::ft
