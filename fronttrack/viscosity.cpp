#include "viscosity.hpp"

#include <omp.h>

#include <algorithm>
#include <vector>

#include "walls.hpp"

namespace caps::ft {

namespace {
inline int prev(int i, int n) { return i == 0 ? n - 1 : i - 1; }
inline int next(int i, int n) { return i == n - 1 ? 0 : i + 1; }
// Harmonic mean of four values from their reciprocals (the same roundings as
// 4/(1/a + 1/b + 1/c + 1/d), one division instead of five).
inline double harmonic4(double ia, double ib, double ic, double id) {
  return 4.0 / (ia + ib + ic + id);
}
}  // namespace

Viscosity::Viscosity(const Grid& g)
    : centre(g, g.ny), xy(g, g.ny + 1), yz(g, g.ny + 1), xz(g, g.ny) {}

void Viscosity::set_from_indicator(const Field& I, double mu_m, double lambda) {
  for (std::size_t m = 0; m < I.data.size(); ++m)
    centre.data[m] = mu_m * (1.0 + (lambda - 1.0) * I.data[m]);
  bound = mu_m * std::max(1.0, lambda);
  update_edges();
}

void Viscosity::set_uniform(double mu) {
  std::fill(centre.data.begin(), centre.data.end(), mu);
  bound = mu;
  update_edges();
}

void Viscosity::update_edges() {
  const Grid& g = centre.g;
  inverse_.resize(centre.data.size());
#pragma omp parallel for schedule(static)
  for (std::size_t m = 0; m < inverse_.size(); ++m) inverse_[m] = 1.0 / centre.data[m];
  auto c = [&](int j, int k) { return &inverse_[g.at(0, j, k)]; };
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= g.ny; ++j) {
    // Cells below / above the edge plane j; at a wall the even (Neumann) ghost of μ.
    const int jb = reflect(j - 1, g.ny, Loc::Centre, Bc::Neumann).from;
    const int ja = reflect(j, g.ny, Loc::Centre, Bc::Neumann).from;
    for (int k = 0; k < g.nz; ++k) {
      const int km = prev(k, g.nz);
      const double *b = c(jb, k), *bm = c(jb, km), *t = c(ja, k), *tm = c(ja, km);
      double* exy = &xy.data[g.at(0, j, k)];
      double* eyz = &yz.data[g.at(0, j, k)];
      for_each_periodic(g.nx, [&](int i, int im, int) {
        exy[i] = harmonic4(b[im], b[i], t[im], t[i]);
        eyz[i] = harmonic4(bm[i], b[i], tm[i], t[i]);
      });
      if (j < g.ny) {
        const double *cj = c(j, k), *cjm = c(j, km);
        double* exz = &xz.data[g.at(0, j, k)];
        for_each_periodic(g.nx, [&](int i, int im, int) {
          exz[i] = harmonic4(cjm[im], cjm[i], cj[im], cj[i]);
        });
      }
    }
  }
  const auto [lo, hi] = std::minmax_element(centre.data.begin(), centre.data.end());
  min = *lo;
  max = *hi;
}

StressDivergence::StressDivergence(const Grid& g) : g_(g) {}

namespace {

using Planes = StressDivergence::Planes;

// The shear stresses τ_xy, τ_yz of edge plane j (0..ny) into slot j % 2 of t. u and w below /
// above the walls: the no-slip ghosts (walls.hpp), built into one row each where a stencil
// reaches past a wall; every other row is read in place. The rows are walked with i − 1, i + 1
// inside and the periodic ends done apart, so that the body vectorises (the loops are declared
// free of dependences: with this many row pointers the compiler's own alias checks give up);
// the arithmetic is that of the stencils in the header, in the same order.
void edge_stresses(const Viscosity& mu, const Velocity& u, double u_top, int j, Planes& t) {
  const Grid& g = u.u.g;
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const double ix = 1 / g.dx(), iy = 1 / g.dy(), iz = 1 / g.dz();
  const WallValues wall_u{0.0, u_top}, wall_w{};
  const Ghost u_lo = reflect(-1, ny, Loc::XFace, Bc::Dirichlet),
              u_hi = reflect(ny, ny, Loc::XFace, Bc::Dirichlet);
  const std::size_t slot = (j % 2) * g.plane();
  for (int k = 0; k < nz; ++k) {
    const int km = prev(k, nz);
    // Rows of u, w at j and j − 1 (ghosts at the walls).
    const double *Uc, *Ud, *Wc, *Wd;
    if (j == 0) {
      for (int i = 0; i < nx; ++i) {
        t.gu[i] = ghost_value(u_lo, u.u(i, 0, k), wall_u);
        t.gw[i] = ghost_value(u_lo, u.w(i, 0, k), wall_w);
      }
      Ud = t.gu.data(), Wd = t.gw.data();
      Uc = &u.u.data[g.at(0, j, k)], Wc = &u.w.data[g.at(0, j, k)];
    } else if (j == ny) {
      for (int i = 0; i < nx; ++i) {
        t.gu[i] = ghost_value(u_hi, u.u(i, ny - 1, k), wall_u);
        t.gw[i] = ghost_value(u_hi, u.w(i, ny - 1, k), wall_w);
      }
      Uc = t.gu.data(), Wc = t.gw.data();
      Ud = &u.u.data[g.at(0, j - 1, k)], Wd = &u.w.data[g.at(0, j - 1, k)];
    } else {
      Uc = &u.u.data[g.at(0, j, k)], Wc = &u.w.data[g.at(0, j, k)];
      Ud = &u.u.data[g.at(0, j - 1, k)], Wd = &u.w.data[g.at(0, j - 1, k)];
    }
    const double* V = &u.v.data[g.at(0, j, k)];
    const double* Vkm = &u.v.data[g.at(0, j, km)];
    const double* mxy = &mu.xy.data[g.at(0, j, k)];
    const double* myz = &mu.yz.data[g.at(0, j, k)];
    double* sxy = &t.txy[slot + static_cast<std::size_t>(k) * nx];
    double* syz = &t.tyz[slot + static_cast<std::size_t>(k) * nx];
    auto edges = [&](int i, int im) {
      sxy[i] = mxy[i] * ((Uc[i] - Ud[i]) * iy + (V[i] - V[im]) * ix);
      syz[i] = myz[i] * ((V[i] - Vkm[i]) * iz + (Wc[i] - Wd[i]) * iy);
    };
    edges(0, nx - 1);
#pragma omp simd
    for (int i = 1; i < nx; ++i) edges(i, i - 1);
  }
}

// The stresses at the cell centres (τ_xx, τ_yy, τ_zz) and on the xz edges of plane j (0..ny − 1)
// into slot j % 2 of t.
void cell_stresses(const Viscosity& mu, const Velocity& u, int j, Planes& t) {
  const Grid& g = u.u.g;
  const int nx = g.nx, nz = g.nz;
  const double ix = 1 / g.dx(), iy = 1 / g.dy(), iz = 1 / g.dz();
  const std::size_t slot = (j % 2) * g.plane();
  for (int k = 0; k < nz; ++k) {
    const int km = prev(k, nz), kp = next(k, nz);
    const std::size_t r = slot + static_cast<std::size_t>(k) * nx;
    const double *Uc = &u.u.data[g.at(0, j, k)], *Wc = &u.w.data[g.at(0, j, k)];
    const double* V = &u.v.data[g.at(0, j, k)];
    const double* Vp = &u.v.data[g.at(0, j + 1, k)];
    const double* Ukm = &u.u.data[g.at(0, j, km)];
    const double* Wkp = &u.w.data[g.at(0, j, kp)];
    const double* mc = &mu.centre.data[g.at(0, j, k)];
    const double* mxz = &mu.xz.data[g.at(0, j, k)];
    double *sxx = &t.txx[r], *syy = &t.tyy[r], *szz = &t.tzz[r], *sxz = &t.txz[r];
    auto cells = [&](int i, int im, int ip) {
      const double m2 = 2.0 * mc[i];
      sxx[i] = m2 * (Uc[ip] - Uc[i]) * ix;
      syy[i] = m2 * (Vp[i] - V[i]) * iy;
      szz[i] = m2 * (Wkp[i] - Wc[i]) * iz;
      sxz[i] = mxz[i] * ((Uc[i] - Ukm[i]) * iz + (Wc[i] - Wc[im]) * ix);
    };
    cells(0, nx - 1, nx > 1 ? 1 : 0);
#pragma omp simd
    for (int i = 1; i < nx - 1; ++i) cells(i, i - 1, i + 1);
    if (nx > 1) cells(nx - 1, nx - 2, 0);
  }
}

}  // namespace

void StressDivergence::apply(const Viscosity& mu, const Velocity& u, Velocity& out, double u_top) {
  const Grid& g = u.u.g;
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const std::size_t pl = g.plane();
  const double ix = 1 / g.dx(), iy = 1 / g.dy(), iz = 1 / g.dz();
  const int nt = omp_get_max_threads();
  if (static_cast<int>(threads_.size()) < nt) {
    threads_.resize(nt);
    for (Planes& t : threads_) {
      for (auto* v : {&t.txx, &t.tyy, &t.tzz, &t.txy, &t.tyz, &t.txz}) v->resize(2 * pl);
      t.gu.resize(nx);
      t.gw.resize(nx);
    }
  }
#pragma omp parallel
  {
    Planes& t = threads_[omp_get_thread_num()];
    int last = -2;
    // Face plane j (0..ny) needs the edge stresses of planes j and j + 1 and the cell stresses
    // of planes j − 1 (τ_yy, for v) and j: a thread's planes are consecutive, so each is made
    // once, at the first face plane that needs it, except at the start of its range.
#pragma omp for schedule(static)
    for (int j = 0; j <= ny; ++j) {
      if (j != last + 1) {
        edge_stresses(mu, u, u_top, j, t);
        if (j >= 1) cell_stresses(mu, u, j - 1, t);
      }
      if (j < ny) {
        edge_stresses(mu, u, u_top, j + 1, t);
        cell_stresses(mu, u, j, t);
      }
      last = j;
      const std::size_t s0 = (j % 2) * pl, s1 = ((j + 1) % 2) * pl;  // planes j and j ± 1
      for (int k = 0; k < nz; ++k) {
        const int km = prev(k, nz), kp = next(k, nz);
        const std::size_t rk = static_cast<std::size_t>(k) * nx,
                          rkp = static_cast<std::size_t>(kp) * nx,
                          rkm = static_cast<std::size_t>(km) * nx;
        double* ov = &out.v.data[g.at(0, j, k)];
        if (j == 0 || j == ny) {
          std::fill(ov, ov + nx, 0.0);
        } else {
          const double* sxy = &t.txy[s0 + rk];
          const double* syy = &t.tyy[s0 + rk];
          const double* syy_d = &t.tyy[s1 + rk];  // plane j − 1
          const double* syz = &t.tyz[s0 + rk];
          const double* syz_p = &t.tyz[s0 + rkp];
          auto face_v = [&](int i, int ip) {
            ov[i] = (sxy[ip] - sxy[i]) * ix + (syy[i] - syy_d[i]) * iy + (syz_p[i] - syz[i]) * iz;
          };
#pragma omp simd
          for (int i = 0; i < nx - 1; ++i) face_v(i, i + 1);
          face_v(nx - 1, 0);
        }
        if (j == ny) continue;
        const double* sxx = &t.txx[s0 + rk];
        const double* sxy = &t.txy[s0 + rk];
        const double* sxy_u = &t.txy[s1 + rk];  // plane j + 1
        const double* sxz = &t.txz[s0 + rk];
        const double* sxz_p = &t.txz[s0 + rkp];
        const double* syz = &t.tyz[s0 + rk];
        const double* syz_u = &t.tyz[s1 + rk];
        const double* szz = &t.tzz[s0 + rk];
        const double* szz_m = &t.tzz[s0 + rkm];
        double* ou = &out.u.data[g.at(0, j, k)];
        double* ow = &out.w.data[g.at(0, j, k)];
        auto faces = [&](int i, int im, int ip) {
          ou[i] = (sxx[i] - sxx[im]) * ix + (sxy_u[i] - sxy[i]) * iy + (sxz_p[i] - sxz[i]) * iz;
          ow[i] = (sxz[ip] - sxz[i]) * ix + (syz_u[i] - syz[i]) * iy + (szz[i] - szz_m[i]) * iz;
        };
        faces(0, nx - 1, nx > 1 ? 1 : 0);
#pragma omp simd
        for (int i = 1; i < nx - 1; ++i) faces(i, i - 1, i + 1);
        if (nx > 1) faces(nx - 1, nx - 2, 0);
      }
    }
  }
}

void add_top_wall_term(const Viscosity& mu, double u_top, double s, Field& out_u) {
  const Grid& g = out_u.g;
  // The ghost u_ny = 2U − u_{ny−1}: its wall part, weight · U, enters τ_xy on the wall edges.
  const double weight = reflect(g.ny, g.ny, Loc::XFace, Bc::Dirichlet).weight;
  const double iy = 1 / g.dy(), c = s * weight * u_top * iy * iy;
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) out_u(i, g.ny - 1, k) += c * mu.xy(i, g.ny, k);
}

}  // namespace caps::ft
