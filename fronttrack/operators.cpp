#include "operators.hpp"

#include <algorithm>
#include <cmath>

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

AdvectionWork::AdvectionWork(const Grid& g) : uv(g, g.ny + 1), uw(g, g.ny), vw(g, g.ny + 1) {}

void advection(const Velocity& q, Velocity& N, AdvectionWork& work) {
  const Grid& g = q.u.g;
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const double ix = 1 / g.dx(), iy = 1 / g.dy(), iz = 1 / g.dz();
  const Field &u = q.u, &v = q.v, &w = q.w;
  Field &UV = work.uv, &UW = work.uw, &VW = work.vw;
  auto row = [&](const Field& f, int j, int k) { return &f.data[g.at(0, j, k)]; };
  auto out = [&](Field& f, int j, int k) { return &f.data[g.at(0, j, k)]; };
  // Edge products, each computed once, e.g. uv at the x–y edge (i dx, j dy): u averaged in y
  // times v averaged in x. uv and vw vanish on the wall planes j = 0, ny, where v = 0.
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= ny; ++j)
    for (int k = 0; k < nz; ++k) {
      const int km = k == 0 ? nz - 1 : k - 1;
      double *uv = out(UV, j, k), *vw = out(VW, j, k);
      if (j == 0 || j == ny) {
        std::fill(uv, uv + nx, 0.0);
        std::fill(vw, vw + nx, 0.0);
      } else {
        const double *Uj = row(u, j, k), *Ujm = row(u, j - 1, k), *Vj = row(v, j, k),
                     *Vkm = row(v, j, km), *Wj = row(w, j, k), *Wjm = row(w, j - 1, k);
        for_each_periodic(nx, [&](int i, int im, int) {
          uv[i] = 0.25 * (Ujm[i] + Uj[i]) * (Vj[im] + Vj[i]);
          vw[i] = 0.25 * (Vkm[i] + Vj[i]) * (Wjm[i] + Wj[i]);
        });
      }
      if (j < ny) {
        const double *Uj = row(u, j, k), *Ukm = row(u, j, km), *Wj = row(w, j, k);
        double* uw = out(UW, j, k);
        for_each_periodic(nx, [&](int i, int im, int) {
          uw[i] = 0.25 * (Ukm[i] + Uj[i]) * (Wj[im] + Wj[i]);
        });
      }
    }
#pragma omp parallel for schedule(static)
  for (int j = 0; j < ny; ++j)
    for (int k = 0; k < nz; ++k) {
      const int kp = k == nz - 1 ? 0 : k + 1, km = k == 0 ? nz - 1 : k - 1;
      const double *Uj = row(u, j, k), *Wj = row(w, j, k), *Wkp = row(w, j, kp),
                   *Wkm = row(w, j, km);
      const double *uv = row(UV, j, k), *uvp = row(UV, j + 1, k), *uw = row(UW, j, k),
                   *uwp = row(UW, j, kp), *vw = row(VW, j, k), *vwp = row(VW, j + 1, k),
                   *vwkp = row(VW, j, kp);
      double *Nu = out(N.u, j, k), *Nw = out(N.w, j, k);
      for_each_periodic(nx, [&](int i, int im, int ip) {
        // u at (i dx, (j+½) dy, (k+½) dz)
        const double a = 0.5 * (Uj[i] + Uj[ip]), b = 0.5 * (Uj[im] + Uj[i]);
        Nu[i] = (a * a - b * b) * ix + (uvp[i] - uv[i]) * iy + (uwp[i] - uw[i]) * iz;
        // w at ((i+½) dx, (j+½) dy, k dz)
        const double c = 0.5 * (Wj[i] + Wkp[i]), d = 0.5 * (Wkm[i] + Wj[i]);
        Nw[i] = (uw[ip] - uw[i]) * ix + (vwp[i] - vw[i]) * iy + (c * c - d * d) * iz;
      });
      // v at ((i+½) dx, j dy, (k+½) dz), interior faces j = 1..ny−1
      if (j > 0) {
        const double *Vj = row(v, j, k), *Vjp = row(v, j + 1, k), *Vjm = row(v, j - 1, k);
        double* Nv = out(N.v, j, k);
        for_each_periodic(nx, [&](int i, int, int ip) {
          const double a = 0.5 * (Vj[i] + Vjp[i]), b = 0.5 * (Vjm[i] + Vj[i]);
          Nv[i] = (uv[ip] - uv[i]) * ix + (a * a - b * b) * iy + (vwkp[i] - vw[i]) * iz;
        });
      }
    }
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) N.v(i, 0, k) = N.v(i, ny, k) = 0.0;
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
