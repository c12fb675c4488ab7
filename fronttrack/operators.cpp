#include "operators.hpp"

#include <algorithm>
#include <cmath>

#include "advection_rows.hpp"

namespace caps::ft {

// The loops below walk rows of fixed (j, k) with for_each_periodic (grid.hpp); the arithmetic
// of each value is written as in the stencil formulas, so the order does not change a bit.

void divergence(const Velocity& u, Field& div) {
  const Grid& g = u.u.g;
  const double ix = 1 / g.dx(), iy = 1 / g.dy(), iz = 1 / g.dz();
#pragma omp parallel for schedule(static)
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k) {
      const int kp = wrap(k + 1, g.nz);
      const double* U = &u.u.data[g.at(0, j, k)];
      const double* V0 = &u.v.data[g.at(0, j, k)];
      const double* V1 = &u.v.data[g.at(0, j + 1, k)];
      const double* W0 = &u.w.data[g.at(0, j, k)];
      const double* Wp = &u.w.data[g.at(0, j, kp)];
      double* D = &div.data[g.at(0, j, k)];
      for_each_periodic(g.nx, [&](int i, int, int ip) {
        D[i] = (U[ip] - U[i]) * ix + (V1[i] - V0[i]) * iy + (Wp[i] - W0[i]) * iz;
      });
    }
}

void add_gradient(const Field& phi, double s, Velocity& u) {
  const Grid& g = phi.g;
  const double ix = s / g.dx(), iy = s / g.dy(), iz = s / g.dz();
#pragma omp parallel for schedule(static)
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k) {
      const int km = wrap(k - 1, g.nz);
      const double* P = &phi.data[g.at(0, j, k)];
      const double* Pkm = &phi.data[g.at(0, j, km)];
      double* Uu = &u.u.data[g.at(0, j, k)];
      double* Uw = &u.w.data[g.at(0, j, k)];
      for_each_periodic(g.nx, [&](int i, int im, int) {
        Uu[i] += (P[i] - P[im]) * ix;
        Uw[i] += (P[i] - Pkm[i]) * iz;
      });
      if (j > 0) {
        const double* Pjm = &phi.data[g.at(0, j - 1, k)];
        double* Uv = &u.v.data[g.at(0, j, k)];
        for (int i = 0; i < g.nx; ++i) Uv[i] += (P[i] - Pjm[i]) * iy;
      }
    }
}

void advection(const Velocity& q, Velocity& N) {
  AdvectionWork w(q.u.g);
  advection(q, N, w);
}

AdvectionWork::AdvectionWork(const Grid& grid) : g(grid) {}

void AdvectionWork::reserve_threads(int n) {
  if (static_cast<int>(threads.size()) >= n) return;
  threads.resize(n);
  for (Planes& t : threads) {
    t.uv.resize(2 * g.plane());
    t.vw.resize(2 * g.plane());
    t.uw.resize(g.plane());
  }
}

// Each edge product computed once per call, e.g. uv at the x–y edge (i dx, j dy): u averaged in
// y times v averaged in x. uv and vw vanish on the wall planes j = 0, ny, where v = 0.
void edge_plane_uv_vw(const Velocity& q, int j, double* UV, double* VW) {
  const Grid& g = q.u.g;
  const int nx = g.nx, nz = g.nz;
  auto row = [&](const Field& f, int jj, int k) { return &f.data[g.at(0, jj, k)]; };
  if (j == 0 || j == g.ny) {
    std::fill(UV, UV + g.plane(), 0.0);
    std::fill(VW, VW + g.plane(), 0.0);
    return;
  }
  for (int k = 0; k < nz; ++k) {
    const int km = k == 0 ? nz - 1 : k - 1;
    double *uv = UV + static_cast<std::size_t>(k) * nx, *vw = VW + static_cast<std::size_t>(k) * nx;
    const double *Uj = row(q.u, j, k), *Ujm = row(q.u, j - 1, k), *Vj = row(q.v, j, k),
                 *Vkm = row(q.v, j, km), *Wj = row(q.w, j, k), *Wjm = row(q.w, j - 1, k);
    for_each_periodic(nx, [&](int i, int im, int) {
      uv[i] = 0.25 * (Ujm[i] + Uj[i]) * (Vj[im] + Vj[i]);
      vw[i] = 0.25 * (Vkm[i] + Vj[i]) * (Wjm[i] + Wj[i]);
    });
  }
}

void edge_plane_uw(const Velocity& q, int j, double* UW) {
  const Grid& g = q.u.g;
  const int nx = g.nx, nz = g.nz;
  auto row = [&](const Field& f, int k) { return &f.data[g.at(0, j, k)]; };
  for (int k = 0; k < nz; ++k) {
    const int km = k == 0 ? nz - 1 : k - 1;
    const double *Uj = row(q.u, k), *Ukm = row(q.u, km), *Wj = row(q.w, k);
    double* uw = UW + static_cast<std::size_t>(k) * nx;
    for_each_periodic(nx, [&](int i, int im, int) {
      uw[i] = 0.25 * (Ukm[i] + Uj[i]) * (Wj[im] + Wj[i]);
    });
  }
}

namespace {

// advection_rows' sink that stores N.
struct StoreN {
  Velocity* N;
  double *nu = nullptr, *nw = nullptr, *nv = nullptr;
  void cells(int j, int k) {
    const std::size_t o = N->u.g.at(0, j, k);
    nu = &N->u.data[o];
    nw = &N->w.data[o];
  }
  void put_u(int i, int, int, double x) { nu[i] = x; }
  void put_w(int i, int, int, double x) { nw[i] = x; }
  void faces(int j, int k) { nv = &N->v.data[N->v.g.at(0, j, k)]; }
  void put_v(int i, int, int, double v) { nv[i] = v; }
};

}  // namespace

void advection(const Velocity& q, Velocity& N, AdvectionWork& work) {
  const Grid& g = q.u.g;
  advection_rows(q, work, StoreN{&N});
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) N.v(i, 0, k) = N.v(i, g.ny, k) = 0.0;
}

void add_shear_advection(const Field& q, bool yface, double U_top, double s, Field& out) {
  const Grid& g = q.g;
  const double c = s * U_top / g.Ly / (2.0 * g.dx());
  // Cell-centred fields at y = (j + ½)Δy; y-face fields at y = jΔy, interior faces only.
  const int j0 = yface ? 1 : 0;
#pragma omp parallel for schedule(static)
  for (int j = j0; j < g.ny; ++j) {
    const double cu = c * (yface ? j : j + 0.5) * g.dy();
    for (int k = 0; k < g.nz; ++k) {
      const double* P = &q.data[g.at(0, j, k)];
      double* R = &out.data[g.at(0, j, k)];
      for_each_periodic(g.nx, [&](int i, int im, int ip) { R[i] += cu * (P[ip] - P[im]); });
    }
  }
}

void add_base_advection(const Velocity& q, double U_top, double s, Velocity& N) {
  add_shear_advection(q.u, false, U_top, s, N.u);
  add_shear_advection(q.v, true, U_top, s, N.v);
  add_shear_advection(q.w, false, U_top, s, N.w);
}

double max_disturbance_speed(const Velocity& u, double U_top) {
  const Grid& g = u.u.g;
  double m = 0;
  for (int j = 0; j < g.ny; ++j) {
    const double U = U_top * (j + 0.5) * g.dy() / g.Ly;
    for (std::size_t n = g.at(0, j, 0); n < g.at(0, j + 1, 0); ++n)
      m = std::max({m, std::abs(u.u.data[n] - U), std::abs(u.w.data[n])});
  }
  for (double x : u.v.data) m = std::max(m, std::abs(x));
  return m;
}

double max_abs_divergence(const Velocity& u) {
  Field d(u.u.g, u.u.g.ny);
  divergence(u, d);
  double m = 0;
  for (double x : d.data) m = std::max(m, std::abs(x));
  return m;
}

double max_speed(const Velocity& u) {
  double m = 0;
  for (const Field* f : {&u.u, &u.v, &u.w})
    for (double x : f->data) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace caps::ft
