#pragma once
// Transfer between the front (membrane nodes X_n) and the MAC grid with a delta kernel δ_h of
// support W = 3, 4 or 6 points per direction (delta_kernel.hpp):
//   spread:       f(face) += Σ_n F_n δ_h(x_face − X_n)                (force → force per volume)
//   interpolate:  U_n = Σ_faces u(face) δ_h(x_face − X_n) dx dy dz
// The two are adjoint: Σ_faces spread(F)·u dV = Σ_n F_n·interpolate(u)(X_n).
// Each quantity uses the stencil of its own location (grid.hpp). x and z are periodic.
// Walls (WallMode::Mirror, the default): within W/2 cells of a wall the kernel's support is
// folded back by the reflection that the no-slip ghost cells use, the ghost rule of walls.hpp
// (u_{−1−m} = 2u_wall − u_m for cell-centred u, w; v_{−m} = −v_m about the wall face, whose own
// v = 0 is never touched).
// Interpolation then sees the velocity field the Navier–Stokes solver itself extends into the
// wall (with u_wall = U at the top), and spreading, the adjoint, returns the folded part of a
// force with the opposite sign. Nodes must stay above 0.25 dy from a wall. WallMode::Keep2Cells
// refuses nodes closer than W/2 dy instead (the kernel's reach: nothing to fold). WallMode::NeumannGradient folds the vector of a
// gradient ∇I of a scalar with ∂I/∂y = 0 at the walls (the indicator function, indicator.hpp):
// even reflection for the cell-centred x and z components (the Neumann rule), odd for the y-face
// component.
//
// Spreading is deterministic and independent of the number of OpenMP threads (bit for bit): the
// work is split by output y plane, and every plane sums its nodes in one fixed order.
#include <array>
#include <vector>

#include "delta_kernel.hpp"
#include "grid.hpp"
#include "types.hpp"

namespace caps::ft {

enum class WallMode { Mirror, Keep2Cells, NeumannGradient };

// Kernel weights of a set of nodes, computed once and reusable for several transfers at the same
// positions (e.g. the indicator and the force at one time level). Keep one object and assign()
// new positions each step: its storage (≈ 420 bytes a node) is then reused, not re-allocated.
struct DeltaStencils {
  // Periodic direction: wrapped indices of the support(kernel) points and their weights
  // (slots beyond the support: weight 0).
  struct Periodic {
    std::array<int, kMaxSupport> idx;
    std::array<double, kMaxSupport> w;
  };
  Grid g{};
  Kernel kernel = Kernel::Cosine4;
  int n = 0;  // number of nodes
  // Index [0]: stencil of face positions (i dx), [1]: of cell-centre positions ((i+½) dx).
  std::vector<Periodic> x[2], z[2];
  std::vector<Stencil1D> y[2];
  // Nodes ordered by y[o].i0 (stable): those with i0 = b are order[o][start[o][b] .. start[o][b+1]).
  std::vector<int> order[2], start[2];
  int jlo[2] = {0, 0}, jhi[2] = {-1, -1};  // planes touched (inclusive), per y offset
  // Mirror mode: Σ (ghost-rule weight of g) × (kernel weight) over the cell-centred stencil
  // points beyond the top wall; the interpolated u gains U × this (the inhomogeneous part of
  // the ghost value 2U − u_mirror).
  std::vector<double> top_ghost;
  WallMode mode = WallMode::Mirror;

  DeltaStencils() = default;
  // Both throw std::runtime_error if a node is non-finite or too close to a wall (and then
  // leave the object unchanged).
  DeltaStencils(const Grid& grid, const Points& X, Kernel k = Kernel::Cosine4,
                WallMode m = WallMode::Mirror);
  void assign(const Grid& grid, const Points& X, Kernel k = Kernel::Cosine4,
              WallMode m = WallMode::Mirror);
};

// The y planes [lo, hi] that spreading with s can write (in any component; PlaneRange: grid.hpp).
PlaneRange touched_planes(const DeltaStencils& s);
// Sets planes r.lo..r.hi of u, v and w to zero (those that exist in each component).
void clear_planes(Velocity& f, PlaneRange r);

// Velocity (vector on the faces: u on x-faces, v on y-faces, w on z-faces).
void spread(const Grid& g, const Points& X, const Points& F, Velocity& f,
            Kernel k = Kernel::Cosine4);
void interpolate(const Grid& g, const Velocity& u, const Points& X, Points& U,
                 Kernel k = Kernel::Cosine4);
void spread(const DeltaStencils& s, const Points& F, Velocity& f);
// u_top: the top wall's x velocity U, entering through the mirrored ghost values.
void interpolate(const DeltaStencils& s, const Velocity& u, Points& U, double u_top = 0.0);

// One scalar field at location loc (cell centres by default), e.g. one component of the
// area-weighted normals for the indicator function.
void spread_scalar(const Grid& g, const Points& X, const std::vector<double>& q, Field& f,
                   Loc loc = Loc::Centre, Kernel k = Kernel::Cosine4);
void interpolate_scalar(const Grid& g, const Field& f, const Points& X, std::vector<double>& q,
                        Loc loc = Loc::Centre, Kernel k = Kernel::Cosine4);
void spread_scalar(const DeltaStencils& s, const std::vector<double>& q, Field& f,
                   Loc loc = Loc::Centre);
void interpolate_scalar(const DeltaStencils& s, const Field& f, std::vector<double>& q,
                        Loc loc = Loc::Centre);

// Component c (0, 1, 2) of node vectors F onto one field at loc, e.g. area-weighted normals to
// cell centres, component by component.
void spread_component(const DeltaStencils& s, const Points& F, int c, Field& f, Loc loc);

}  // namespace caps::ft
