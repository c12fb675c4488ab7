#include "operators.hpp"

#include <algorithm>
#include <cmath>

namespace caps::ft {

void divergence(const Velocity& u, Field& div) {
  const Grid& g = u.u.g;
  const double ix = 1 / g.dx(), iy = 1 / g.dy(), iz = 1 / g.dz();
#pragma omp parallel for schedule(static)
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) {
        const int ip = wrap(i + 1, g.nx), kp = wrap(k + 1, g.nz);
        div(i, j, k) = (u.u(ip, j, k) - u.u(i, j, k)) * ix + (u.v(i, j + 1, k) - u.v(i, j, k)) * iy +
                       (u.w(i, j, kp) - u.w(i, j, k)) * iz;
      }
}

void add_gradient(const Field& phi, double s, Velocity& u) {
  const Grid& g = phi.g;
  const double ix = s / g.dx(), iy = s / g.dy(), iz = s / g.dz();
#pragma omp parallel for schedule(static)
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) {
        const int im = wrap(i - 1, g.nx), km = wrap(k - 1, g.nz);
        u.u(i, j, k) += (phi(i, j, k) - phi(im, j, k)) * ix;
        u.w(i, j, k) += (phi(i, j, k) - phi(i, j, km)) * iz;
        if (j > 0) u.v(i, j, k) += (phi(i, j, k) - phi(i, j - 1, k)) * iy;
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
  // Edge products, each computed once, e.g. uv at the x–y edge (i dx, j dy): u averaged in y
  // times v averaged in x. uv and vw vanish on the wall planes j = 0, ny, where v = 0.
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= ny; ++j)
    for (int k = 0; k < nz; ++k) {
      const int km = k == 0 ? nz - 1 : k - 1;
      for (int i = 0; i < nx; ++i) {
        const int im = i == 0 ? nx - 1 : i - 1;
        if (j == 0 || j == ny) {
          UV(i, j, k) = VW(i, j, k) = 0.0;
        } else {
          UV(i, j, k) = 0.25 * (u(i, j - 1, k) + u(i, j, k)) * (v(im, j, k) + v(i, j, k));
          VW(i, j, k) = 0.25 * (v(i, j, km) + v(i, j, k)) * (w(i, j - 1, k) + w(i, j, k));
        }
        if (j < ny) UW(i, j, k) = 0.25 * (u(i, j, km) + u(i, j, k)) * (w(im, j, k) + w(i, j, k));
      }
    }
#pragma omp parallel for schedule(static)
  for (int j = 0; j < ny; ++j)
    for (int k = 0; k < nz; ++k) {
      const int kp = k == nz - 1 ? 0 : k + 1, km = k == 0 ? nz - 1 : k - 1;
      for (int i = 0; i < nx; ++i) {
        const int ip = i == nx - 1 ? 0 : i + 1, im = i == 0 ? nx - 1 : i - 1;
        // u at (i dx, (j+½) dy, (k+½) dz)
        {
          const double a = 0.5 * (u(i, j, k) + u(ip, j, k)), b = 0.5 * (u(im, j, k) + u(i, j, k));
          N.u(i, j, k) = (a * a - b * b) * ix + (UV(i, j + 1, k) - UV(i, j, k)) * iy +
                         (UW(i, j, kp) - UW(i, j, k)) * iz;
        }
        // w at ((i+½) dx, (j+½) dy, k dz)
        {
          const double a = 0.5 * (w(i, j, k) + w(i, j, kp)), b = 0.5 * (w(i, j, km) + w(i, j, k));
          N.w(i, j, k) = (UW(ip, j, k) - UW(i, j, k)) * ix + (VW(i, j + 1, k) - VW(i, j, k)) * iy +
                         (a * a - b * b) * iz;
        }
        // v at ((i+½) dx, j dy, (k+½) dz), interior faces j = 1..ny−1
        if (j > 0) {
          const double a = 0.5 * (v(i, j, k) + v(i, j + 1, k)), b = 0.5 * (v(i, j - 1, k) + v(i, j, k));
          N.v(i, j, k) = (UV(ip, j, k) - UV(i, j, k)) * ix + (a * a - b * b) * iy +
                         (VW(i, j, kp) - VW(i, j, k)) * iz;
        }
      }
    }
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) N.v(i, 0, k) = N.v(i, ny, k) = 0.0;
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
