#include "viscosity.hpp"

#include <algorithm>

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
  for (std::size_t m = 0; m < inverse_.size(); ++m) inverse_[m] = 1.0 / centre.data[m];
  auto c = [&](int i, int j, int k) { return inverse_[g.at(i, j, k)]; };
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= g.ny; ++j) {
    // Cells below / above the edge plane j; at a wall the even (Neumann) ghost of μ.
    const int jb = reflect(j - 1, g.ny, Loc::Centre, Bc::Neumann).from;
    const int ja = reflect(j, g.ny, Loc::Centre, Bc::Neumann).from;
    for (int k = 0; k < g.nz; ++k) {
      const int km = prev(k, g.nz);
      for (int i = 0; i < g.nx; ++i) {
        const int im = prev(i, g.nx);
        xy(i, j, k) = harmonic4(c(im, jb, k), c(i, jb, k), c(im, ja, k), c(i, ja, k));
        yz(i, j, k) = harmonic4(c(i, jb, km), c(i, jb, k), c(i, ja, km), c(i, ja, k));
        if (j < g.ny) xz(i, j, k) = harmonic4(c(im, j, km), c(i, j, km), c(im, j, k), c(i, j, k));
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
  // u and w below / above the walls: the no-slip ghosts (walls.hpp).
  const WallValues wall_u{0.0, u_top}, wall_w{};
  auto U = [&](int i, int j, int k) {
    return value_at(u.u, Loc::XFace, Bc::Dirichlet, wall_u, i, j, k);
  };
  auto W = [&](int i, int j, int k) {
    return value_at(u.w, Loc::ZFace, Bc::Dirichlet, wall_w, i, j, k);
  };
  // Stresses.
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= ny; ++j)
    for (int k = 0; k < nz; ++k) {
      const int km = prev(k, nz), kp = next(k, nz);
      for (int i = 0; i < nx; ++i) {
        const int im = prev(i, nx), ip = next(i, nx);
        txy_(i, j, k) = mu.xy(i, j, k) * ((U(i, j, k) - U(i, j - 1, k)) * iy +
                                          (u.v(i, j, k) - u.v(im, j, k)) * ix);
        tyz_(i, j, k) = mu.yz(i, j, k) * ((u.v(i, j, k) - u.v(i, j, km)) * iz +
                                          (W(i, j, k) - W(i, j - 1, k)) * iy);
        if (j == ny) continue;
        const double m2 = 2.0 * mu.centre(i, j, k);
        txx_(i, j, k) = m2 * (u.u(ip, j, k) - u.u(i, j, k)) * ix;
        tyy_(i, j, k) = m2 * (u.v(i, j + 1, k) - u.v(i, j, k)) * iy;
        tzz_(i, j, k) = m2 * (u.w(i, j, kp) - u.w(i, j, k)) * iz;
        txz_(i, j, k) = mu.xz(i, j, k) * ((u.u(i, j, k) - u.u(i, j, km)) * iz +
                                          (u.w(i, j, k) - u.w(im, j, k)) * ix);
      }
    }
  // Divergence on the faces.
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= ny; ++j)
    for (int k = 0; k < nz; ++k) {
      const int km = prev(k, nz), kp = next(k, nz);
      for (int i = 0; i < nx; ++i) {
        const int im = prev(i, nx), ip = next(i, nx);
        if (j == 0 || j == ny) {
          out.v(i, j, k) = 0.0;
        } else {
          out.v(i, j, k) = (txy_(ip, j, k) - txy_(i, j, k)) * ix +
                           (tyy_(i, j, k) - tyy_(i, j - 1, k)) * iy +
                           (tyz_(i, j, kp) - tyz_(i, j, k)) * iz;
        }
        if (j == ny) continue;
        out.u(i, j, k) = (txx_(i, j, k) - txx_(im, j, k)) * ix +
                         (txy_(i, j + 1, k) - txy_(i, j, k)) * iy +
                         (txz_(i, j, kp) - txz_(i, j, k)) * iz;
        out.w(i, j, k) = (txz_(ip, j, k) - txz_(i, j, k)) * ix +
                         (tyz_(i, j + 1, k) - tyz_(i, j, k)) * iy +
                         (tzz_(i, j, k) - tzz_(i, j, km)) * iz;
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
