#include "shear_helmholtz.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <list>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "fft_solver.hpp"
#include "operators.hpp"
#include "walls.hpp"

namespace caps::ft {

namespace {

void check_shear_field(const Field& f, const Grid& g, Loc loc, const char* what) {
  if (!f.fits(g, loc))
    throw std::invalid_argument(std::string("shear_helmholtz: ") + what +
                                " has the wrong grid or plane count");
}

// y of field plane j at loc: cell centres (j + ½)Δy, y-faces jΔy.
double plane_y(const Grid& g, Loc loc, int j) {
  return (loc == Loc::YFace ? j : j + 0.5) * g.dy();
}

struct FftwBuffer {
  fftw_complex* p = nullptr;
  explicit FftwBuffer(std::size_t n) : p(fftw_alloc_complex(n)) {
    if (!p) throw std::bad_alloc();
  }
  ~FftwBuffer() { fftw_free(p); }
  FftwBuffer(const FftwBuffer&) = delete;
  FftwBuffer& operator=(const FftwBuffer&) = delete;
};

struct OwnedPlan {
  fftw_plan p = nullptr;
  OwnedPlan() = default;
  OwnedPlan(const OwnedPlan&) = delete;
  OwnedPlan& operator=(const OwnedPlan&) = delete;
  ~OwnedPlan() {
    if (p) {
      std::lock_guard lock(planner_mutex());
      fftw_destroy_plan(p);
    }
  }
};

constexpr std::size_t kBlock = 8;  // modes per sweep block: fixed, so any thread count agrees

}  // namespace

void apply_shear_operator(Loc loc, double a, double b, double c, double U_top, const Field& phi,
                          Field& out, double g_bottom, double g_top) {
  if (loc != Loc::Centre && loc != Loc::YFace)
    throw std::invalid_argument("apply_shear_operator: loc must be Centre or YFace");
  apply_operator(loc, Bc::Dirichlet, a, b, phi, out, g_bottom, g_top);
  add_shear_advection(phi, loc == Loc::YFace, U_top, c, out);
}

struct ShearHelmholtz::Impl {
  Grid g;
  Loc loc;
  double U_top;
  int n, j0, nxh;
  std::size_t nm, ps;
  FftwBuffer spec;
  std::vector<double> scratch;  // one real plane, for planning
  OwnedPlan r2c, c2r;           // FFTW_UNALIGNED: the field planes are std::vector storage
  std::vector<double> lam, sx;  // per mode: x–z eigenvalue of ∇²_h, sin(2π kx/nx)/Δx
  std::vector<double> U;        // per unknown plane: U(y)

  struct Factor {
    double a = 0.0, b = 0.0, c = 0.0;
    double l = 0.0;              // off-diagonal −b/Δy², × N
    std::vector<double> ip, cb;  // per plane and mode, re/im: 1/pivot, l/pivot
  };
  std::list<Factor> cache;

  Impl(const Grid& grid, Loc l, double Ut)
      : g(grid),
        loc(l),
        U_top(Ut),
        n(l == Loc::YFace ? grid.ny - 1 : grid.ny),
        j0(l == Loc::YFace ? 1 : 0),
        nxh(grid.nx / 2 + 1),
        nm(static_cast<std::size_t>(grid.nz) * nxh),
        ps((nm + 3) / 4 * 4),
        spec(ps * std::max(n, 1)),
        scratch(grid.plane()) {}

  double* X(int j) const { return reinterpret_cast<double*>(spec.p + j * ps); }
  const Factor& factor(double a, double b, double c);
};

const ShearHelmholtz::Impl::Factor& ShearHelmholtz::Impl::factor(double a, double b, double c) {
  for (auto it = cache.begin(); it != cache.end(); ++it)
    if (it->a == a && it->b == b && it->c == c) {
      cache.splice(cache.begin(), cache, it);
      return cache.front();
    }
  if (cache.size() >= 2) cache.pop_back();
  Factor f;
  // Everything × N = nx nz, so that FFTW's unnormalised round trip needs no scaling pass.
  const double N = static_cast<double>(g.nx) * g.nz, cy = b / (g.dy() * g.dy());
  const double end_shift = -reflect(j0 - 1, g.ny, loc, Bc::Dirichlet).sign * cy;
  f.l = -cy * N;
  f.ip.resize(2 * static_cast<std::size_t>(n) * nm);
  f.cb.resize(f.ip.size());
  const double l2 = f.l * f.l;
  const std::size_t blocks = (nm + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(static)
  for (std::size_t bl = 0; bl < blocks; ++bl) {
    const std::size_t m0 = bl * kBlock, m1 = std::min(nm, m0 + kBlock);
    for (int j = 0; j < n; ++j) {
      const double sh = 2.0 * cy + (j == 0 ? end_shift : 0.0) + (j == n - 1 ? end_shift : 0.0);
      double* ip = f.ip.data() + 2 * static_cast<std::size_t>(j) * nm;
      double* cb = f.cb.data() + 2 * static_cast<std::size_t>(j) * nm;
      const double* prev = j == 0 ? nullptr : ip - 2 * nm;
      for (std::size_t m = m0; m < m1; ++m) {
        double dr = (a - b * lam[m] + sh) * N, di = c * U[j] * sx[m] * N;
        if (prev) {  // p_j = D_j − l² / p_{j−1}
          dr -= l2 * prev[2 * m];
          di -= l2 * prev[2 * m + 1];
        }
        const double q = 1.0 / (dr * dr + di * di);
        ip[2 * m] = dr * q;
        ip[2 * m + 1] = -di * q;
        cb[2 * m] = f.l * ip[2 * m];
        cb[2 * m + 1] = f.l * ip[2 * m + 1];
      }
    }
  }
  if (!std::all_of(f.ip.begin(), f.ip.end(), [](double v) { return std::isfinite(v); }))
    throw std::runtime_error("shear_helmholtz: zero pivot in the y sweep");
  f.a = a;
  f.b = b;
  f.c = c;
  cache.push_front(std::move(f));
  return cache.front();
}

ShearHelmholtz::ShearHelmholtz(const Grid& g, Loc loc, double U_top) {
  if (loc != Loc::Centre && loc != Loc::YFace)
    throw std::invalid_argument("ShearHelmholtz: loc must be Centre (u, w) or YFace (v)");
  if (g.nx < 1 || g.ny < 2 || g.nz < 1 || !(g.Lx > 0) || !(g.Ly > 0) || !(g.Lz > 0))
    throw std::invalid_argument("ShearHelmholtz: bad grid");
  impl_ = std::make_unique<Impl>(g, loc, U_top);
  Impl& s = *impl_;
  {
    std::lock_guard lock(planner_mutex());
    const unsigned flags = FFTW_ESTIMATE | FFTW_UNALIGNED;
    s.r2c.p = fftw_plan_dft_r2c_2d(g.nz, g.nx, s.scratch.data(), s.spec.p, flags);
    s.c2r.p = fftw_plan_dft_c2r_2d(g.nz, g.nx, s.spec.p, s.scratch.data(), flags);
  }
  if (!s.r2c.p || !s.c2r.p) throw std::runtime_error("ShearHelmholtz: FFTW planning failed");
  s.lam.resize(s.nm);
  s.sx.resize(s.nm);
  const double cx = 4.0 / (g.dx() * g.dx()), cz = 4.0 / (g.dz() * g.dz());
  for (int kz = 0; kz < g.nz; ++kz)
    for (int kx = 0; kx < s.nxh; ++kx) {
      const double hx = std::sin(std::numbers::pi * kx / g.nx);
      const double hz = std::sin(std::numbers::pi * kz / g.nz);
      const std::size_t m = static_cast<std::size_t>(kz) * s.nxh + kx;
      s.lam[m] = -cx * hx * hx - cz * hz * hz;
      // Exactly 0 on the kx = 0 and Nyquist columns, which must stay real.
      s.sx[m] = (2 * kx == g.nx || kx == 0) ? 0.0 : std::sin(2.0 * std::numbers::pi * kx / g.nx) / g.dx();
    }
  s.U.resize(s.n);
  for (int p = 0; p < s.n; ++p) s.U[p] = U_top * plane_y(g, loc, s.j0 + p) / g.Ly;
}

ShearHelmholtz::~ShearHelmholtz() = default;
ShearHelmholtz::ShearHelmholtz(ShearHelmholtz&&) noexcept = default;
ShearHelmholtz& ShearHelmholtz::operator=(ShearHelmholtz&&) noexcept = default;

void ShearHelmholtz::solve(double a, double b, double c, const Field& f, Field& phi,
                           double g_bottom, double g_top) {
  Impl& s = *impl_;
  const Grid& g = s.g;
  check_shear_field(f, g, s.loc, "f");
  check_shear_field(phi, g, s.loc, "phi");
  if (!(a > 0.0) || b < 0.0) throw std::invalid_argument("ShearHelmholtz::solve: need a > 0, b ≥ 0");
  const Impl::Factor& fac = s.factor(a, b, c);
  const std::size_t pl = g.plane(), nm = s.nm;
  const int n = s.n;
  const double N = static_cast<double>(pl);
  // Wall values through the ghost rule φ_ghost = 2g − φ (walls.hpp): 2b g/Δy² on the end rows.
  const double w = reflect(s.j0 - 1, g.ny, s.loc, Bc::Dirichlet).weight * b / (g.dy() * g.dy()) * N;
  const std::size_t blocks = (nm + kBlock - 1) / kBlock;
  const double* F = f.data.data();
  double* P = phi.data.data();
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (int j = 0; j < n; ++j)
      fftw_execute_dft_r2c(s.r2c.p, const_cast<double*>(F + static_cast<std::size_t>(s.j0 + j) * pl),
                           s.spec.p + j * s.ps);
#pragma omp single
    {
      s.X(0)[0] += w * g_bottom;
      s.X(n - 1)[0] += w * g_top;
    }
#pragma omp for schedule(static)
    for (std::size_t bl = 0; bl < blocks; ++bl) {
      const std::size_t m0 = bl * kBlock, m1 = std::min(nm, m0 + kBlock);
      const double l = fac.l;
      for (int j = 0; j < n; ++j) {  // y_j = (r_j − l y_{j−1}) / p_j
        double* x = s.X(j);
        const double* xm = j == 0 ? nullptr : s.X(j - 1);
        const double* ip = fac.ip.data() + 2 * static_cast<std::size_t>(j) * nm;
        for (std::size_t m = m0; m < m1; ++m) {
          double rr = x[2 * m], ri = x[2 * m + 1];
          if (xm) {
            rr -= l * xm[2 * m];
            ri -= l * xm[2 * m + 1];
          }
          x[2 * m] = rr * ip[2 * m] - ri * ip[2 * m + 1];
          x[2 * m + 1] = rr * ip[2 * m + 1] + ri * ip[2 * m];
        }
      }
      for (int j = n - 2; j >= 0; --j) {  // x_j = y_j − (l/p_j) x_{j+1}
        double* x = s.X(j);
        const double* xp = s.X(j + 1);
        const double* cb = fac.cb.data() + 2 * static_cast<std::size_t>(j) * nm;
        for (std::size_t m = m0; m < m1; ++m) {
          const double vr = xp[2 * m], vi = xp[2 * m + 1];
          x[2 * m] -= cb[2 * m] * vr - cb[2 * m + 1] * vi;
          x[2 * m + 1] -= cb[2 * m] * vi + cb[2 * m + 1] * vr;
        }
      }
    }
#pragma omp for schedule(static)
    for (int j = 0; j < n; ++j)
      fftw_execute_dft_c2r(s.c2r.p, s.spec.p + j * s.ps, P + static_cast<std::size_t>(s.j0 + j) * pl);
  }
  if (s.loc == Loc::YFace) {
    std::fill(P, P + pl, 0.0);
    std::fill(P + pl * g.ny, P + pl * (g.ny + 1), 0.0);
  }
}

}  // namespace caps::ft
