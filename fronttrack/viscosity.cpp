#include "viscosity.hpp"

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

StressDivergence::StressDivergence(const Grid& g)
    : txx_(g, g.ny), tyy_(g, g.ny), tzz_(g, g.ny), txy_(g, g.ny + 1), tyz_(g, g.ny + 1),
      txz_(g, g.ny) {}

void StressDivergence::apply(const Viscosity& mu, const Velocity& u, Velocity& out, double u_top) {
  const Grid& g = u.u.g;
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const double ix = 1 / g.dx(), iy = 1 / g.dy(), iz = 1 / g.dz();
  // u and w below / above the walls: the no-slip ghosts (walls.hpp), built into one row each
  // where a stencil reaches past a wall; every other row is read in place. The rows are walked
  // with i − 1, i + 1 inside and the periodic ends done apart, so that the body vectorises; the
  // arithmetic is that of the stencils in the header, in the same order.
  const WallValues wall_u{0.0, u_top}, wall_w{};
  const Ghost u_lo = reflect(-1, ny, Loc::XFace, Bc::Dirichlet),
              u_hi = reflect(ny, ny, Loc::XFace, Bc::Dirichlet);
  // Stresses.
#pragma omp parallel
  {
    std::vector<double> gu(nx), gw(nx);  // ghost rows of u and w
#pragma omp for schedule(static)
    for (int j = 0; j <= ny; ++j)
      for (int k = 0; k < nz; ++k) {
        const int km = prev(k, nz), kp = next(k, nz);
        // Rows of u, w at j and j − 1 (ghosts at the walls).
        const double *Uc, *Ud, *Wc, *Wd;
        if (j == 0) {
          for (int i = 0; i < nx; ++i) {
            gu[i] = ghost_value(u_lo, u.u(i, 0, k), wall_u);
            gw[i] = ghost_value(u_lo, u.w(i, 0, k), wall_w);
          }
          Ud = gu.data(), Wd = gw.data();
          Uc = &u.u.data[g.at(0, j, k)], Wc = &u.w.data[g.at(0, j, k)];
        } else if (j == ny) {
          for (int i = 0; i < nx; ++i) {
            gu[i] = ghost_value(u_hi, u.u(i, ny - 1, k), wall_u);
            gw[i] = ghost_value(u_hi, u.w(i, ny - 1, k), wall_w);
          }
          Uc = gu.data(), Wc = gw.data();
          Ud = &u.u.data[g.at(0, j - 1, k)], Wd = &u.w.data[g.at(0, j - 1, k)];
        } else {
          Uc = &u.u.data[g.at(0, j, k)], Wc = &u.w.data[g.at(0, j, k)];
          Ud = &u.u.data[g.at(0, j - 1, k)], Wd = &u.w.data[g.at(0, j - 1, k)];
        }
        const double* V = &u.v.data[g.at(0, j, k)];
        const double* Vkm = &u.v.data[g.at(0, j, km)];
        const double* mxy = &mu.xy.data[g.at(0, j, k)];
        const double* myz = &mu.yz.data[g.at(0, j, k)];
        double* sxy = &txy_.data[g.at(0, j, k)];
        double* syz = &tyz_.data[g.at(0, j, k)];
        auto edges = [&](int i, int im) {
          sxy[i] = mxy[i] * ((Uc[i] - Ud[i]) * iy + (V[i] - V[im]) * ix);
          syz[i] = myz[i] * ((V[i] - Vkm[i]) * iz + (Wc[i] - Wd[i]) * iy);
        };
        edges(0, nx - 1);
        for (int i = 1; i < nx; ++i) edges(i, i - 1);
        if (j == ny) continue;
        const double* Vp = &u.v.data[g.at(0, j + 1, k)];
        const double* Ukm = &u.u.data[g.at(0, j, km)];
        const double* Wkp = &u.w.data[g.at(0, j, kp)];
        const double* mc = &mu.centre.data[g.at(0, j, k)];
        const double* mxz = &mu.xz.data[g.at(0, j, k)];
        double* sxx = &txx_.data[g.at(0, j, k)];
        double* syy = &tyy_.data[g.at(0, j, k)];
        double* szz = &tzz_.data[g.at(0, j, k)];
        double* sxz = &txz_.data[g.at(0, j, k)];
        auto cells = [&](int i, int im, int ip) {
          const double m2 = 2.0 * mc[i];
          sxx[i] = m2 * (Uc[ip] - Uc[i]) * ix;
          syy[i] = m2 * (Vp[i] - V[i]) * iy;
          szz[i] = m2 * (Wkp[i] - Wc[i]) * iz;
          sxz[i] = mxz[i] * ((Uc[i] - Ukm[i]) * iz + (Wc[i] - Wc[im]) * ix);
        };
        cells(0, nx - 1, nx > 1 ? 1 : 0);
        for (int i = 1; i < nx - 1; ++i) cells(i, i - 1, i + 1);
        if (nx > 1) cells(nx - 1, nx - 2, 0);
      }
  }
  // Divergence on the faces.
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= ny; ++j)
    for (int k = 0; k < nz; ++k) {
      const int km = prev(k, nz), kp = next(k, nz);
      const std::size_t o = g.at(0, j, k);
      double* ov = &out.v.data[o];
      if (j == 0 || j == ny) {
        std::fill(ov, ov + nx, 0.0);
      } else {
        const double* sxy = &txy_.data[o];
        const double* syy = &tyy_.data[o];
        const double* syy_d = &tyy_.data[g.at(0, j - 1, k)];
        const double* syz = &tyz_.data[o];
        const double* syz_p = &tyz_.data[g.at(0, j, kp)];
        auto face_v = [&](int i, int ip) {
          ov[i] = (sxy[ip] - sxy[i]) * ix + (syy[i] - syy_d[i]) * iy + (syz_p[i] - syz[i]) * iz;
        };
        for (int i = 0; i < nx - 1; ++i) face_v(i, i + 1);
        face_v(nx - 1, 0);
      }
      if (j == ny) continue;
      const double* sxx = &txx_.data[o];
      const double* sxy = &txy_.data[o];
      const double* sxy_u = &txy_.data[g.at(0, j + 1, k)];
      const double* sxz = &txz_.data[o];
      const double* sxz_p = &txz_.data[g.at(0, j, kp)];
      const double* syz = &tyz_.data[o];
      const double* syz_u = &tyz_.data[g.at(0, j + 1, k)];
      const double* szz = &tzz_.data[o];
      const double* szz_m = &tzz_.data[g.at(0, j, km)];
      double* ou = &out.u.data[o];
      double* ow = &out.w.data[o];
      auto faces = [&](int i, int im, int ip) {
        ou[i] = (sxx[i] - sxx[im]) * ix + (sxy_u[i] - sxy[i]) * iy + (sxz_p[i] - sxz[i]) * iz;
        ow[i] = (sxz[ip] - sxz[i]) * ix + (syz_u[i] - syz[i]) * iy + (szz[i] - szz_m[i]) * iz;
      };
      faces(0, nx - 1, nx > 1 ? 1 : 0);
      for (int i = 1; i < nx - 1; ++i) faces(i, i - 1, i + 1);
      if (nx > 1) faces(nx - 1, nx - 2, 0);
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
