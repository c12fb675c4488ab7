#pragma once
// The advection N = ∇·(uu) (operators.hpp), written once for every caller: per row (j, k) it
// forms N_u, N_w at the cell-centred rows and N_v at the interior y-face rows from uⁿ and the
// edge products (edge_plane_*, made plane by plane in work's per-thread planes), and hands each
// value to a Sink instead of storing it. advection() stores them; predictor_rhs()
// (predictor_rhs.hpp) also builds the predictor's right-hand side from them in the same pass,
// so that neither Nⁿ nor the edge products are read back from memory.
//
// Sink (copied once per row, so one copy per thread):
//   void cells(int j, int k);                          before the cell-centred row (j, k)
//   void put_u(int i, int im, int ip, double nu);      then each N_u of the row,
//   void put_w(int i, int im, int ip, double nw);      then each N_w
//   void faces(int j, int k);                          before the y-face row (j, k), 0 < j < ny
//   void put_v(int i, int im, int ip, double nv);
// The wall planes j = 0, ny of v are the caller's (no advective flux crosses a wall).
#include <omp.h>

#include "grid.hpp"
#include "operators.hpp"

namespace caps::ft {

template <class Sink>
void advection_rows(const Velocity& q, AdvectionWork& work, const Sink& proto) {
  const Grid& g = q.u.g;
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const std::size_t pl = g.plane();
  const double ix = 1 / g.dx(), iy = 1 / g.dy(), iz = 1 / g.dz();
  const Field &u = q.u, &v = q.v, &w = q.w;
  auto row = [&](const Field& f, int j, int k) { return &f.data[g.at(0, j, k)]; };
  work.reserve_threads(omp_get_max_threads());
#pragma omp parallel
  {
    // The edge products of the planes j and j + 1 this thread needs, made as it goes (a thread's
    // planes are consecutive): each is made once, and read while it is in cache.
    AdvectionWork::Planes& E = work.threads[omp_get_thread_num()];
    int last = -2;
#pragma omp for schedule(static)
    for (int j = 0; j < ny; ++j) {
      if (j != last + 1) edge_plane_uv_vw(q, j, &E.uv[(j % 2) * pl], &E.vw[(j % 2) * pl]);
      edge_plane_uv_vw(q, j + 1, &E.uv[((j + 1) % 2) * pl], &E.vw[((j + 1) % 2) * pl]);
      edge_plane_uw(q, j, E.uw.data());
      last = j;
      const double *UV0 = &E.uv[(j % 2) * pl], *UV1 = &E.uv[((j + 1) % 2) * pl],
                   *VW0 = &E.vw[(j % 2) * pl], *VW1 = &E.vw[((j + 1) % 2) * pl],
                   *UW0 = E.uw.data();
      for (int k = 0; k < nz; ++k) {
        const int kp = k == nz - 1 ? 0 : k + 1, km = k == 0 ? nz - 1 : k - 1;
        const std::size_t rk = static_cast<std::size_t>(k) * nx, rkp = static_cast<std::size_t>(kp) * nx;
        const double *Uj = row(u, j, k), *Wj = row(w, j, k), *Wkp = row(w, j, kp),
                     *Wkm = row(w, j, km);
        const double *uv = UV0 + rk, *uvp = UV1 + rk, *uw = UW0 + rk, *uwp = UW0 + rkp,
                     *vw = VW0 + rk, *vwp = VW1 + rk, *vwkp = VW0 + rkp;
        Sink s = proto;
        s.cells(j, k);
        // One loop per component: with both in one loop the row pointers no longer fit the
        // registers.
        for_each_periodic(nx, [&](int i, int im, int ip) {
          // u at (i dx, (j+½) dy, (k+½) dz)
          const double a = 0.5 * (Uj[i] + Uj[ip]), b = 0.5 * (Uj[im] + Uj[i]);
          s.put_u(i, im, ip, (a * a - b * b) * ix + (uvp[i] - uv[i]) * iy + (uwp[i] - uw[i]) * iz);
        });
        for_each_periodic(nx, [&](int i, int im, int ip) {
          // w at ((i+½) dx, (j+½) dy, k dz)
          const double c = 0.5 * (Wj[i] + Wkp[i]), d = 0.5 * (Wkm[i] + Wj[i]);
          s.put_w(i, im, ip, (uw[ip] - uw[i]) * ix + (vwp[i] - vw[i]) * iy + (c * c - d * d) * iz);
        });
        // v at ((i+½) dx, j dy, (k+½) dz), interior faces j = 1..ny−1
        if (j > 0) {
          const double *Vj = row(v, j, k), *Vjp = row(v, j + 1, k), *Vjm = row(v, j - 1, k);
          s.faces(j, k);
          for_each_periodic(nx, [&](int i, int im, int ip) {
            const double a = 0.5 * (Vj[i] + Vjp[i]), b = 0.5 * (Vjm[i] + Vj[i]);
            s.put_v(i, im, ip, (uv[ip] - uv[i]) * ix + (a * a - b * b) * iy + (vwkp[i] - vw[i]) * iz);
          });
        }
      }
    }
  }
}

}  // namespace caps::ft
