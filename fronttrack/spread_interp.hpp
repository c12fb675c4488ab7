#pragma once
// Transfer between the front (membrane nodes X_n) and the MAC grid with the 4-point delta kernel
// δ_h (delta_kernel.hpp):
//   spread:       f(face) += Σ_n F_n δ_h(x_face − X_n)                (force → force per volume)
//   interpolate:  U_n = Σ_faces u(face) δ_h(x_face − X_n) dx dy dz
// The two are adjoint: Σ_faces spread(F)·u dV = Σ_n F_n·interpolate(u)(X_n).
// Each quantity uses the stencil of its own location (grid.hpp). x and z are periodic. The
// kernel is not mirrored at the walls: every node must be at least 2 dy from both walls, so the
// support never reaches them (and the v wall faces j = 0, ny are never touched); a node closer
// than that is an error (std::runtime_error).
//
// Spreading is deterministic and independent of the number of OpenMP threads (bit for bit): the
// work is split by output y plane, and every plane sums its nodes in one fixed order.
#include <array>
#include <vector>

#include "delta_kernel.hpp"
#include "grid.hpp"
#include "types.hpp"

namespace caps::ft {

// Where a scalar lives on the MAC cell; a YFace field has ny + 1 planes, the others ny.
enum class Loc { Centre, XFace, YFace, ZFace };

// Kernel weights of a set of nodes, computed once and reusable for several transfers at the same
// positions (e.g. the indicator and the force at one time level). Keep one object and assign()
// new positions each step: its storage (≈ 270 bytes a node) is then reused, not re-allocated.
struct DeltaStencils {
  // Periodic direction: wrapped indices of the four points and their weights.
  struct Periodic {
    std::array<int, 4> idx;
    std::array<double, 4> w;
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

  DeltaStencils() = default;
  // Both throw std::runtime_error if a node is non-finite or within 2 dy of a wall (and then
  // leave the object unchanged).
  DeltaStencils(const Grid& grid, const Points& X, Kernel k = Kernel::Cosine4);
  void assign(const Grid& grid, const Points& X, Kernel k = Kernel::Cosine4);
};

// Velocity (vector on the faces: u on x-faces, v on y-faces, w on z-faces).
void spread(const Grid& g, const Points& X, const Points& F, Velocity& f,
            Kernel k = Kernel::Cosine4);
void interpolate(const Grid& g, const Velocity& u, const Points& X, Points& U,
                 Kernel k = Kernel::Cosine4);
void spread(const DeltaStencils& s, const Points& F, Velocity& f);
void interpolate(const DeltaStencils& s, const Velocity& u, Points& U);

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
