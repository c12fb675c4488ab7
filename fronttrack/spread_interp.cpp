#include "spread_interp.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "walls.hpp"

namespace caps::ft {

namespace {

// WallMode::Mirror: nodes must stay this many Δy from a wall (guards.hpp, kWallGapCells).
constexpr double kMirrorGapCells = 0.25;

// Stencil index per direction: 0 for face positions, 1 for cell centres.
struct Offsets {
  int x, y, z;
};

Offsets offsets(Loc loc) {
  switch (loc) {
    case Loc::XFace: return {0, 1, 1};
    case Loc::YFace: return {1, 0, 1};
    case Loc::ZFace: return {1, 1, 0};
    case Loc::Centre: break;
  }
  return {1, 1, 1};
}

void check_field(const DeltaStencils& s, const Field& f, Loc loc, const char* what) {
  if (!f.fits(s.g, loc))
    throw std::invalid_argument(std::string(what) + ": field does not match the grid or location");
}

void check_count(const DeltaStencils& s, std::size_t count, const char* what) {
  if (count != static_cast<std::size_t>(s.n))
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(count) +
                                " values for " + std::to_string(s.n) + " nodes");
}

// Face and centre stencils of a periodic direction, indices wrapped into [0, nper).
void periodic_pair(double xi, int nper, Kernel k, DeltaStencils::Periodic& face,
                   DeltaStencils::Periodic& centre) {
  const int W = support(k);
  // Reduce to one period first so that the integer index cannot overflow after long drifts;
  // every index is then within one period of the range and a compare wraps it.
  xi -= nper * std::floor(xi / nper);
  const auto st = stencil_pair(xi, k);
  DeltaStencils::Periodic* out[2] = {&face, &centre};
  for (int o = 0; o < 2; ++o) {
    out[o]->w = st[o].w;
    for (int m = 0; m < kMaxSupport; ++m) {
      int i = st[o].i0 + std::min(m, W - 1);  // unused slots (weight 0) repeat the last index
      i += i < 0 ? nper : 0;
      i -= i >= nper ? nper : 0;
      out[o]->idx[m] = i;
    }
  }
}

// Adds every node's contribution q(n) δ_h to plane j of a field at offsets o. Only this call
// writes plane j, and it visits the nodes in a fixed order: the result is independent of how
// planes are shared among threads. W: the kernel's support (points per direction).
template <int W, class Q>
void spread_plane(const DeltaStencils& s, Offsets o, Q q, std::vector<double>& field, int j) {
  const auto& ys = s.y[o.y];
  const auto& xs = s.x[o.x];
  const auto& zs = s.z[o.z];
  const auto& order = s.order[o.y];
  const auto& start = s.start[o.y];
  const std::size_t nx = s.g.nx;
  double* plane = field.data() + s.g.plane() * j;
  const double inv_dv = 1.0 / (s.g.dx() * s.g.dy() * s.g.dz());
  const int b_end = std::min(j, s.jhi[o.y] - (W - 1));
  for (int b = std::max(j - (W - 1), s.jlo[o.y]); b <= b_end; ++b) {
    for (int p = start[b]; p < start[b + 1]; ++p) {
      const int n = order[p];
      const double a = q(n) * ys[n].w[j - b] * inv_dv;
      const auto& X = xs[n];
      const auto& Z = zs[n];
      if (X.idx[W - 1] == X.idx[0] + W - 1) {  // x stencil not split by the seam: one W-wide update
        std::array<double, W> wx;  // local copy: the stores cannot alias it
        std::copy_n(X.w.begin(), W, wx.begin());
        for (int c = 0; c < W; ++c) {
          double* row = plane + Z.idx[c] * nx + X.idx[0];
          const double az = a * Z.w[c];
#pragma omp simd
          for (int l = 0; l < W; ++l) row[l] += az * wx[l];
        }
      } else {
        for (int c = 0; c < W; ++c) {
          double* row = plane + Z.idx[c] * nx;
          const double az = a * Z.w[c];
          for (int l = 0; l < W; ++l) row[X.idx[l]] += az * X.w[l];
        }
      }
    }
  }
}

// Σ over the W³ points of f × weights (no 1/dV: interpolation carries the factor dx dy dz).
template <int W>
double interp_node(const DeltaStencils& s, Offsets o, const std::vector<double>& field, int n) {
  const Stencil1D& Y = s.y[o.y][n];
  const auto& X = s.x[o.x][n];
  const auto& Z = s.z[o.z][n];
  const std::size_t nx = s.g.nx;
  // Accumulate the W² rows of W x values first (one W-wide update per row when the x stencil
  // is not split by the seam), then weight by the x kernel.
  // One accumulator per y plane: W short chains of dependent multiply–adds instead of one of
  // W², which would leave the loop waiting on the adder's latency.
  std::array<std::array<double, W>, W> acc{};
  const bool contiguous = X.idx[W - 1] == X.idx[0] + W - 1;
  for (int m = 0; m < W; ++m) {
    const double* plane = field.data() + s.g.plane() * (Y.i0 + m);
    for (int c = 0; c < W; ++c) {
      const double* row = plane + Z.idx[c] * nx;
      const double wyz = Y.w[m] * Z.w[c];
      if (contiguous) {
        row += X.idx[0];
#pragma omp simd
        for (int l = 0; l < W; ++l) acc[m][l] += wyz * row[l];
      } else {
        for (int l = 0; l < W; ++l) acc[m][l] += wyz * row[X.idx[l]];
      }
    }
  }
  for (int m = 1; m < W; ++m)
    for (int l = 0; l < W; ++l) acc[0][l] += acc[m][l];
  double sum = acc[0][0] * X.w[0];
  for (int l = 1; l < W; ++l) sum += acc[0][l] * X.w[l];
  return sum;
}

// Calls f(std::integral_constant<int, W>{}) with W = the stencils' kernel support, so that the
// loops of spread_plane and interp_node have compile-time bounds.
template <class F>
decltype(auto) with_support(const DeltaStencils& s, F&& f) {
  switch (support(s.kernel)) {
    case 3: return f(std::integral_constant<int, 3>{});
    case 6: return f(std::integral_constant<int, 6>{});
    default: return f(std::integral_constant<int, 4>{});
  }
}

// The stencil of the weights w[lo − base .. hi − base] (planes lo..hi, the first and last nonzero
// ones) with the first index i0 = min(lo, max(first, hi − W + 1)): a W-point window that ends at
// hi unless that would reach below the lowest plane `first`. The first index fixes the node's
// y bucket, and so the spreading order.
Stencil1D placed(const double* w, int base, int lo, int hi, int first, int W) {
  const int i0 = std::min(lo, std::max(first, hi - (W - 1)));
  Stencil1D out{i0, {}};
  for (int j = lo; j <= hi; ++j) out.w[j - i0] = w[j - base];
  return out;
}

// Folds a y stencil at the walls by the ghost rule of walls.hpp, seen from the other side: a
// weight w on a ghost point φ_ghost = sign · φ_mirror + weight · g becomes sign · w on the mirror
// point, and weight · w · g is a constant (nonzero only for a cell-centred Dirichlet field:
// the odd reflection of the no-slip ghosts; Neumann is the even one). Cell-centred points mirror
// j ↔ −1 − j and j ↔ 2ny − 1 − j; face points mirror j ↔ −j and j ↔ 2ny − j, and the wall faces
// themselves (sign 0: v = 0) are dropped. The folded stencil still spans at most W = support
// consecutive points. Returns Σ weight · w from beyond the top wall (the coefficient of g_top).
double fold_at_walls(Stencil1D& st, int W, int ny, Loc loc, Bc bc) {
  const int first = loc == Loc::YFace ? 1 : 0;  // the lowest plane that is not a ghost or a wall
  if (st.i0 >= first && st.i0 + W - 1 <= ny - 1) {
    // Nothing folds. The same stencil as the general path below: its weights from the first
    // nonzero one to the last, placed with the same first index, so that the node falls in the
    // same y bucket of the spreading order. With both end weights nonzero (the common case)
    // that is st itself.
    if (st.w[0] != 0.0 && st.w[W - 1] != 0.0) return 0.0;
    int lo = W, hi = -1;
    for (int m = 0; m < W; ++m)
      if (st.w[m] != 0.0) {
        lo = std::min(lo, m);
        hi = m;
      }
    if (hi < 0) return 0.0;
    st = placed(st.w.data(), st.i0, st.i0 + lo, st.i0 + hi, first, W);
    return 0.0;
  }
  std::array<double, kMaxSupport + 4> w{};  // points st.i0 − 2 .. st.i0 + W + 1 after folding
  const int base = st.i0 - 2;
  double top = 0.0;
  int lo = 1 << 30, hi = -(1 << 30);
  for (int m = 0; m < W; ++m) {
    if (st.w[m] == 0.0) continue;
    const Ghost r = reflect(st.i0 + m, ny, loc, bc);
    if (r.sign == 0.0) continue;
    if (r.top) top += r.weight * st.w[m];
    const int j = r.from;
    w[j - base] += r.sign * st.w[m];
    lo = std::min(lo, j);
    hi = std::max(hi, j);
  }
  if (lo > hi) return top;  // every weight fell on a wall face
  st = placed(w.data(), base, lo, hi, first, W);
  return top;
}

}  // namespace

DeltaStencils::DeltaStencils(const Grid& grid, const Points& X, Kernel k, WallMode m) {
  assign(grid, X, k, m);
}

void DeltaStencils::assign(const Grid& grid, const Points& X, Kernel k, WallMode m) {
  const int count = static_cast<int>(X.size());
  const int W = support(k);
  const double dx = grid.dx(), dy = grid.dy(), dz = grid.dz();
  // Checked serially, before anything changes, so that the message names the first offending node.
  for (int i = 0; i < count; ++i) {
    if (!X[i].allFinite())
      throw std::runtime_error("front node " + std::to_string(i) + " has a non-finite position");
    const double eta = X[i].y() / dy;
    const double gap = m == WallMode::Keep2Cells ? 0.5 * support(k) : kMirrorGapCells;
    if (!(eta >= gap && eta <= grid.ny - gap)) {
      std::ostringstream msg;
      msg << "front node at y = " << X[i].y() << " is within " << gap
          << " cells of the wall (dy = " << dy << ", node " << i << ")";
      throw std::runtime_error(msg.str());
    }
  }
  g = grid;
  kernel = k;
  mode = m;
  n = count;
  top_ghost.assign(n, 0.0);
  for (int o = 0; o < 2; ++o) {
    x[o].resize(n);
    y[o].resize(n);
    z[o].resize(n);
  }
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    periodic_pair(X[i].x() / dx, g.nx, k, x[0][i], x[1][i]);
    periodic_pair(X[i].z() / dz, g.nz, k, z[0][i], z[1][i]);
    auto sy = stencil_pair(X[i].y() / dy, k);
    if (m == WallMode::Mirror) {  // the no-slip velocity
      fold_at_walls(sy[0], W, g.ny, Loc::YFace, Bc::Dirichlet);
      top_ghost[i] = fold_at_walls(sy[1], W, g.ny, Loc::Centre, Bc::Dirichlet);
    } else if (m == WallMode::NeumannGradient) {  // ∇ of a scalar with Neumann walls
      fold_at_walls(sy[0], W, g.ny, Loc::YFace, Bc::Dirichlet);
      fold_at_walls(sy[1], W, g.ny, Loc::Centre, Bc::Neumann);
    }
    // A node exactly W/2 dy below the top wall would reach plane j = ny (the wall face, or
    // beyond the cell-centred field) with weight φ(W/2) = 0: shift the stencil down one point
    // so that it is never touched.
    for (auto& st : sy)
      if (st.i0 + W - 1 > g.ny - 1) {
        std::copy_backward(st.w.begin(), st.w.begin() + W - 1, st.w.begin() + W);
        st.w[0] = 0.0;
        --st.i0;
      }
    y[0][i] = sy[0];
    y[1][i] = sy[1];
  }
  // Bucket the nodes by their first y plane: counting sort, stable in node order.
  for (int o = 0; o < 2; ++o) {
    auto& st = start[o];
    st.assign(g.ny + 2, 0);
    jlo[o] = g.ny;
    jhi[o] = -1;
    for (int i = 0; i < n; ++i) {
      const int b = y[o][i].i0;
      ++st[b + 1];
      jlo[o] = std::min(jlo[o], b);
      jhi[o] = std::max(jhi[o], b + W - 1);
    }
    for (int b = 0; b <= g.ny; ++b) st[b + 1] += st[b];
    order[o].resize(n);
    for (int i = 0; i < n; ++i) order[o][st[y[o][i].i0]++] = i;  // st[b] ends at bucket b's end
    for (int b = g.ny; b > 0; --b) st[b] = st[b - 1];
    st[0] = 0;
  }
}

PlaneRange touched_planes(const DeltaStencils& s) {
  if (s.n == 0) return {};
  return {std::min(s.jlo[0], s.jlo[1]), std::max(s.jhi[0], s.jhi[1])};
}

void clear_planes(Velocity& f, PlaneRange r) {
  for (Field* c : {&f.u, &f.v, &f.w}) {
    const int lo = std::max(r.lo, 0), hi = std::min(r.hi, c->planes - 1);
    if (lo > hi) continue;
    const std::size_t pl = c->g.plane();
    std::fill(c->data.begin() + pl * lo, c->data.begin() + pl * (hi + 1), 0.0);
  }
}

void spread(const DeltaStencils& s, const Points& F, Velocity& f) {
  check_count(s, F.size(), "spread");
  check_field(s, f.u, Loc::XFace, "spread (u)");
  check_field(s, f.v, Loc::YFace, "spread (v)");
  check_field(s, f.w, Loc::ZFace, "spread (w)");
  const Offsets ou = offsets(Loc::XFace), ov = offsets(Loc::YFace), ow = offsets(Loc::ZFace);
  const int lo = std::min(s.jlo[0], s.jlo[1]), hi = std::max(s.jhi[0], s.jhi[1]);
  // One iteration owns plane j of all three components (u, w: cell-centred y stencil [1];
  // v: y-face stencil [0]).
  with_support(s, [&](auto W) {
#pragma omp parallel for schedule(dynamic, 1)
    for (int j = lo; j <= hi; ++j) {
      if (j >= s.jlo[1] && j <= s.jhi[1]) {
        spread_plane<W>(s, ou, [&F](int i) { return F[i].x(); }, f.u.data, j);
        spread_plane<W>(s, ow, [&F](int i) { return F[i].z(); }, f.w.data, j);
      }
      if (j >= s.jlo[0] && j <= s.jhi[0])
        spread_plane<W>(s, ov, [&F](int i) { return F[i].y(); }, f.v.data, j);
    }
  });
}

namespace {

template <class Q>
void spread_one(const DeltaStencils& s, Q q, Field& f, Loc loc) {
  const Offsets o = offsets(loc);
  with_support(s, [&](auto W) {
#pragma omp parallel for schedule(dynamic, 1)
    for (int j = s.jlo[o.y]; j <= s.jhi[o.y]; ++j) spread_plane<W>(s, o, q, f.data, j);
  });
}

}  // namespace

void spread_scalar(const DeltaStencils& s, const std::vector<double>& q, Field& f, Loc loc) {
  check_count(s, q.size(), "spread_scalar");
  check_field(s, f, loc, "spread_scalar");
  spread_one(s, [&q](int i) { return q[i]; }, f, loc);
}

void spread_component(const DeltaStencils& s, const Points& F, int c, Field& f, Loc loc) {
  check_count(s, F.size(), "spread_component");
  check_field(s, f, loc, "spread_component");
  if (c < 0 || c > 2) throw std::invalid_argument("spread_component: component must be 0, 1 or 2");
  spread_one(s, [&F, c](int i) { return F[i][c]; }, f, loc);
}

void interpolate(const DeltaStencils& s, const Velocity& u, Points& U, double u_top) {
  check_field(s, u.u, Loc::XFace, "interpolate (u)");
  check_field(s, u.v, Loc::YFace, "interpolate (v)");
  check_field(s, u.w, Loc::ZFace, "interpolate (w)");
  const Offsets ou = offsets(Loc::XFace), ov = offsets(Loc::YFace), ow = offsets(Loc::ZFace);
  U.resize(s.n);
  with_support(s, [&](auto W) {
#pragma omp parallel for schedule(static)
    for (int i = 0; i < s.n; ++i)
      U[i] = Vec3(interp_node<W>(s, ou, u.u.data, i) + u_top * s.top_ghost[i],
                  interp_node<W>(s, ov, u.v.data, i), interp_node<W>(s, ow, u.w.data, i));
  });
}

void interpolate_scalar(const DeltaStencils& s, const Field& f, std::vector<double>& q, Loc loc) {
  check_field(s, f, loc, "interpolate_scalar");
  const Offsets o = offsets(loc);
  q.resize(s.n);
  with_support(s, [&](auto W) {
#pragma omp parallel for schedule(static)
    for (int i = 0; i < s.n; ++i) q[i] = interp_node<W>(s, o, f.data, i);
  });
}

void spread(const Grid& g, const Points& X, const Points& F, Velocity& f, Kernel k) {
  spread(DeltaStencils(g, X, k), F, f);
}

void interpolate(const Grid& g, const Velocity& u, const Points& X, Points& U, Kernel k) {
  interpolate(DeltaStencils(g, X, k), u, U);
}

void spread_scalar(const Grid& g, const Points& X, const std::vector<double>& q, Field& f, Loc loc,
                   Kernel k) {
  spread_scalar(DeltaStencils(g, X, k), q, f, loc);
}

void interpolate_scalar(const Grid& g, const Field& f, const Points& X, std::vector<double>& q,
                        Loc loc, Kernel k) {
  interpolate_scalar(DeltaStencils(g, X, k), f, q, loc);
}

}  // namespace caps::ft
