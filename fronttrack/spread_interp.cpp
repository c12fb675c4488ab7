#include "spread_interp.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace caps::ft {

namespace {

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

bool same_grid(const Grid& a, const Grid& b) {
  return a.nx == b.nx && a.ny == b.ny && a.nz == b.nz && a.Lx == b.Lx && a.Ly == b.Ly &&
         a.Lz == b.Lz;
}

void check_field(const DeltaStencils& s, const Field& f, Loc loc, const char* what) {
  const int planes = loc == Loc::YFace ? s.g.ny + 1 : s.g.ny;
  if (!same_grid(s.g, f.g) || f.planes != planes || f.data.size() != s.g.plane() * planes)
    throw std::invalid_argument(std::string(what) + ": field does not match the grid or location");
}

void check_count(const DeltaStencils& s, std::size_t count, const char* what) {
  if (count != static_cast<std::size_t>(s.n))
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(count) +
                                " values for " + std::to_string(s.n) + " nodes");
}

DeltaStencils::Periodic periodic(double xi, int nper, Kernel k) {
  // Reduce to one period first so that the integer index cannot overflow after long drifts.
  xi -= nper * std::floor(xi / nper);
  const Stencil1D s = stencil1d(xi, k);
  DeltaStencils::Periodic p;
  p.w = s.w;
  for (int m = 0; m < 4; ++m) p.idx[m] = wrap(s.i0 + m, nper);
  return p;
}

// Adds every node's contribution q(n) δ_h to plane j of a field at offsets o. Only this call
// writes plane j, and it visits the nodes in a fixed order: the result is independent of how
// planes are shared among threads.
template <class Q>
void spread_plane(const DeltaStencils& s, Offsets o, Q q, std::vector<double>& field, int j) {
  const auto& ys = s.y[o.y];
  const auto& xs = s.x[o.x];
  const auto& zs = s.z[o.z];
  const auto& order = s.order[o.y];
  const auto& start = s.start[o.y];
  const std::size_t nx = s.g.nx;
  double* plane = field.data() + s.g.plane() * j;
  const double inv_dv = 1.0 / (s.g.dx() * s.g.dy() * s.g.dz());
  const int b_end = std::min(j, s.jhi[o.y] - 3);
  for (int b = std::max(j - 3, s.jlo[o.y]); b <= b_end; ++b) {
    for (int p = start[b]; p < start[b + 1]; ++p) {
      const int n = order[p];
      const double a = q(n) * ys[n].w[j - b] * inv_dv;
      const auto& X = xs[n];
      const auto& Z = zs[n];
      for (int c = 0; c < 4; ++c) {
        double* row = plane + Z.idx[c] * nx;
        const double az = a * Z.w[c];
        for (int l = 0; l < 4; ++l) row[X.idx[l]] += az * X.w[l];
      }
    }
  }
}

// Σ over the 64 points of f × weights (no 1/dV: interpolation carries the factor dx dy dz).
double interp_node(const DeltaStencils& s, Offsets o, const std::vector<double>& field, int n) {
  const Stencil1D& Y = s.y[o.y][n];
  const auto& X = s.x[o.x][n];
  const auto& Z = s.z[o.z][n];
  const std::size_t nx = s.g.nx;
  double sum = 0.0;
  for (int m = 0; m < 4; ++m) {
    const double* plane = field.data() + s.g.plane() * (Y.i0 + m);
    double sm = 0.0;
    for (int c = 0; c < 4; ++c) {
      const double* row = plane + Z.idx[c] * nx;
      const double sx = row[X.idx[0]] * X.w[0] + row[X.idx[1]] * X.w[1] +
                        row[X.idx[2]] * X.w[2] + row[X.idx[3]] * X.w[3];
      sm += Z.w[c] * sx;
    }
    sum += Y.w[m] * sm;
  }
  return sum;
}

}  // namespace

DeltaStencils::DeltaStencils(const Grid& grid, const Points& X, Kernel k)
    : g(grid), kernel(k), n(static_cast<int>(X.size())) {
  const double dx = g.dx(), dy = g.dy(), dz = g.dz();
  // Checked serially so that the message names the first offending node.
  for (int i = 0; i < n; ++i) {
    if (!X[i].allFinite())
      throw std::runtime_error("front node " + std::to_string(i) + " has a non-finite position");
    const double eta = X[i].y() / dy;
    if (!(eta >= 2.0 && eta <= g.ny - 2.0)) {
      std::ostringstream msg;
      msg << "front node at y = " << X[i].y() << " is within two cells of the wall (dy = " << dy
          << ", node " << i << ")";
      throw std::runtime_error(msg.str());
    }
  }
  for (int o = 0; o < 2; ++o) {
    x[o].resize(n);
    y[o].resize(n);
    z[o].resize(n);
  }
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    for (int o = 0; o < 2; ++o) {
      const double off = 0.5 * o;
      x[o][i] = periodic(X[i].x() / dx - off, g.nx, k);
      z[o][i] = periodic(X[i].z() / dz - off, g.nz, k);
      Stencil1D sy = stencil1d(X[i].y() / dy - off, k);
      // A y-face node exactly 2 dy below the top wall would reach the wall face j = ny with
      // weight φ(2) = 0: shift the stencil down one point so the wall face is never touched.
      if (sy.i0 + 3 > g.ny - 1) sy = {sy.i0 - 1, {0.0, sy.w[0], sy.w[1], sy.w[2]}};
      y[o][i] = sy;
    }
  }
  // Bucket the nodes by their first y plane (counting sort, stable in node order).
  for (int o = 0; o < 2; ++o) {
    start[o].assign(g.ny + 2, 0);
    for (int i = 0; i < n; ++i) ++start[o][y[o][i].i0 + 1];
    for (int b = 0; b <= g.ny; ++b) start[o][b + 1] += start[o][b];
    order[o].resize(n);
    std::vector<int> fill(start[o].begin(), start[o].end() - 1);
    for (int i = 0; i < n; ++i) order[o][fill[y[o][i].i0]++] = i;
    if (n > 0) {
      const auto [lo, hi] = std::minmax_element(y[o].begin(), y[o].end(),
                                                [](const Stencil1D& a, const Stencil1D& b) {
                                                  return a.i0 < b.i0;
                                                });
      jlo[o] = lo->i0;
      jhi[o] = hi->i0 + 3;
    }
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
#pragma omp parallel for schedule(dynamic, 1)
  for (int j = lo; j <= hi; ++j) {
    if (j >= s.jlo[1] && j <= s.jhi[1]) {
      spread_plane(s, ou, [&F](int i) { return F[i].x(); }, f.u.data, j);
      spread_plane(s, ow, [&F](int i) { return F[i].z(); }, f.w.data, j);
    }
    if (j >= s.jlo[0] && j <= s.jhi[0])
      spread_plane(s, ov, [&F](int i) { return F[i].y(); }, f.v.data, j);
  }
}

namespace {

template <class Q>
void spread_one(const DeltaStencils& s, Q q, Field& f, Loc loc) {
  const Offsets o = offsets(loc);
#pragma omp parallel for schedule(dynamic, 1)
  for (int j = s.jlo[o.y]; j <= s.jhi[o.y]; ++j) spread_plane(s, o, q, f.data, j);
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

void interpolate(const DeltaStencils& s, const Velocity& u, Points& U) {
  check_field(s, u.u, Loc::XFace, "interpolate (u)");
  check_field(s, u.v, Loc::YFace, "interpolate (v)");
  check_field(s, u.w, Loc::ZFace, "interpolate (w)");
  const Offsets ou = offsets(Loc::XFace), ov = offsets(Loc::YFace), ow = offsets(Loc::ZFace);
  U.resize(s.n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < s.n; ++i)
    U[i] = Vec3(interp_node(s, ou, u.u.data, i), interp_node(s, ov, u.v.data, i),
                interp_node(s, ow, u.w.data, i));
}

void interpolate_scalar(const DeltaStencils& s, const Field& f, std::vector<double>& q, Loc loc) {
  check_field(s, f, loc, "interpolate_scalar");
  const Offsets o = offsets(loc);
  q.resize(s.n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < s.n; ++i) q[i] = interp_node(s, o, f.data, i);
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
