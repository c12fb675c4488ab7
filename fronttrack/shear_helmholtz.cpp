#include "shear_helmholtz.hpp"

#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <list>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "fft_solver.hpp"
#include "fftw_memory.hpp"
#include "plane_fft.hpp"
#include "operators.hpp"
#include "shear_sweep.hpp"
#include "walls.hpp"

namespace caps::ft {

namespace {

using namespace shear_sweep;

void check_shear_field(const Field& f, const Grid& g, Loc loc, const char* what) {
  if (!f.fits(g, loc))
    throw std::invalid_argument(std::string("shear_helmholtz: ") + what +
                                " has the wrong grid or plane count");
}

// y of field plane j at loc: cell centres (j + ½)Δy, y-faces jΔy.
double plane_y(const Grid& g, Loc loc, int j) {
  return (loc == Loc::YFace ? j : j + 0.5) * g.dy();
}

}  // namespace

void apply_shear_operator(Loc loc, double a, double b, double c, double U_top, const Field& phi,
                          Field& out, double g_bottom, double g_top) {
  if (loc != Loc::Centre && loc != Loc::YFace)
    throw std::invalid_argument("apply_shear_operator: loc must be Centre or YFace");
  apply_operator(loc, Bc::Dirichlet, a, b, phi, out, g_bottom, g_top);
  add_shear_advection(phi, loc == Loc::YFace, U_top, c, out);
}

// Spectral layout as in fft_solver.cpp: n planes (the unknown y planes), each nz × nxh complex
// modes (m = kz·nxh + kx, FFTW's r2c order) padded to a stride of ps modes, so every plane has the
// same FFTW alignment. The y systems are solved by the same two-ended ("twisted") Thomas
// factorisation, with complex pivots: elimination from the bottom wall up to the middle plane k
// and from the top wall down to it, the middle row, then back substitution outwards. With one or
// two threads each half of the planes is transformed, eliminated, back-substituted and
// transformed back plane by plane while the plane is in that core's cache; with more threads the
// FFTs are split by plane and the sweeps by blocks of modes. The per-mode arithmetic is the same
// in every schedule, so the result does not depend on it.
struct ShearHelmholtz::Impl {
  Grid g;
  Loc loc;
  double U_top;
  int n, j0, k, nxh;
  std::size_t nm, ps;
  FftwArray<fftw_complex> spec;  // n planes
  // Per half (lower, upper): x_k, and x_{k∓1}, kept out of place so that neither half
  // overwrites a plane the other half still reads.
  FftwArray<fftw_complex> xmid[2], xnext[2];
  PlaneFft fft;  // ESTIMATE plans (deterministic; plane_fft.hpp)
  std::vector<double> lam, sx;  // per mode: x–z eigenvalue of ∇²_h, sin(2π kx/nx)/Δx
  std::vector<double> U;        // per unknown plane: U(y)

  struct Factor {
    double a = 0.0, b = 0.0, c = 0.0;
    double l = 0.0;          // off-diagonal −b/Δy², × N
    std::vector<double> ip;  // n planes × nm modes, re/im: inverse pivots (middle one at j = k)
  };
  std::list<Factor> cache;

  Impl(const Grid& grid, Loc l, double Ut)
      : g(grid),
        loc(l),
        U_top(Ut),
        n(l == Loc::YFace ? grid.ny - 1 : grid.ny),
        j0(l == Loc::YFace ? 1 : 0),
        k(std::max(n - 1, 0) / 2),
        nxh(grid.nx / 2 + 1),
        nm(static_cast<std::size_t>(grid.nz) * nxh),
        ps((nm + 3) / 4 * 4),  // 64-byte plane stride
        spec(ps * std::max(n, 1)),
        xmid{FftwArray<fftw_complex>(ps), FftwArray<fftw_complex>(ps)},
        xnext{FftwArray<fftw_complex>(ps), FftwArray<fftw_complex>(ps)},
        fft(grid.nx, grid.nz, FFTW_ESTIMATE) {}

  const Factor& factor(double a, double b, double c);
};

const ShearHelmholtz::Impl::Factor& ShearHelmholtz::Impl::factor(double a, double b, double c) {
  for (auto it = cache.begin(); it != cache.end(); ++it)
    if (it->a == a && it->b == b && it->c == c) {
      cache.splice(cache.begin(), cache, it);
      return cache.front();
    }
  // Reuse the least recently used entry's storage when full: fresh pages are not free.
  if (cache.size() >= 2)
    cache.splice(cache.begin(), cache, std::prev(cache.end()));
  else
    cache.emplace_front();
  Factor& f = cache.front();
  f.a = f.b = f.c = std::numeric_limits<double>::quiet_NaN();  // invalid until complete
  // Everything × N = nx nz, so that FFTW's unnormalised round trip needs no scaling pass.
  const double N = static_cast<double>(g.nx) * g.nz, cy = b / (g.dy() * g.dy());
  const double end_shift = -reflect(j0 - 1, g.ny, loc, Bc::Dirichlet).sign * cy;
  f.l = -cy * N;
  f.ip.resize(2 * static_cast<std::size_t>(n) * nm);
  const double l2 = f.l * f.l;
  auto IP = [&](int j) { return f.ip.data() + 2 * static_cast<std::size_t>(j) * nm; };
  // 2b/Δy² plus, on the end rows, the ghost rule (both ends at once when n = 1).
  auto shift = [&](int j) {
    return 2.0 * cy + ((j == 0 ? end_shift : 0.0) + (j == n - 1 ? end_shift : 0.0));
  };
  // ip ← 1 / (D_j − l²·lo − l²·hi) for mode m, lo / hi the neighbours' inverse pivots or null.
  auto pivot = [&](int j, std::size_t m, const double* lo, const double* hi) {
    double dr = (fnma(b, lam[m], a) + shift(j)) * N, di = c * U[j] * sx[m] * N;
    if (lo) {
      dr = fnma(l2, lo[2 * m], dr);
      di = fnma(l2, lo[2 * m + 1], di);
    }
    if (hi) {
      dr = fnma(l2, hi[2 * m], dr);
      di = fnma(l2, hi[2 * m + 1], di);
    }
    const double q = 1.0 / fma_(dr, dr, di * di);
    IP(j)[2 * m] = dr * q;
    IP(j)[2 * m + 1] = -di * q;
  };
  // j outer, modes inner: the pivot recurrences are serial in j but independent across modes.
#pragma omp parallel
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    const std::size_t chunk = (nm + nt - 1) / nt;
    const std::size_t m0 = std::min(nm, chunk * t), m1 = std::min(nm, m0 + chunk);
    for (int j = 0; j < k; ++j)  // from the bottom: p_j = D_j − l²/p_{j−1}
      for (std::size_t m = m0; m < m1; ++m) pivot(j, m, j == 0 ? nullptr : IP(j - 1), nullptr);
    for (int j = n - 1; j > k; --j)  // from the top: q_j = D_j − l²/q_{j+1}
      for (std::size_t m = m0; m < m1; ++m) pivot(j, m, nullptr, j == n - 1 ? nullptr : IP(j + 1));
    for (std::size_t m = m0; m < m1; ++m)  // the middle row: D_k − l²/p_{k−1} − l²/q_{k+1}
      pivot(k, m, k > 0 ? IP(k - 1) : nullptr, k < n - 1 ? IP(k + 1) : nullptr);
  }
  if (!std::all_of(f.ip.begin(), f.ip.end(), [](double v) { return std::isfinite(v); }))
    throw std::runtime_error("shear_helmholtz: zero pivot in the y sweep");
  f.a = a;
  f.b = b;
  f.c = c;
  return f;
}

ShearHelmholtz::ShearHelmholtz(const Grid& g, Loc loc, double U_top) {
  if (loc != Loc::Centre && loc != Loc::YFace)
    throw std::invalid_argument("ShearHelmholtz: loc must be Centre (u, w) or YFace (v)");
  if (g.nx < 1 || g.ny < 2 || g.nz < 1 || !(g.Lx > 0) || !(g.Ly > 0) || !(g.Lz > 0))
    throw std::invalid_argument("ShearHelmholtz: bad grid");
  impl_ = std::make_unique<Impl>(g, loc, U_top);
  Impl& s = *impl_;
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
  const int n = s.n, k = s.k;
  const double l = fac.l;
  // Wall values through the ghost rule φ_ghost = 2g − φ (walls.hpp): 2b g/Δy² on the end rows,
  // in FFT units; uniform, so only the (0,0) mode sees them.
  const double w = reflect(s.j0 - 1, g.ny, s.loc, Bc::Dirichlet).weight * b / (g.dy() * g.dy()) *
                   static_cast<double>(pl);

  const double* F = f.data.data();
  double* P = phi.data.data();

  auto X = [&](int j) { return reinterpret_cast<double*>(s.spec.p + j * s.ps); };
  auto IP = [&](int j) { return fac.ip.data() + 2 * static_cast<std::size_t>(j) * nm; };
  auto mid = [&](int h) { return reinterpret_cast<double*>(s.xmid[h].p); };
  auto next = [&](int h) { return reinterpret_cast<double*>(s.xnext[h].p); };
  auto forward = [&](int j) {
    s.fft.forward(F + static_cast<std::size_t>(s.j0 + j) * pl, s.spec.p + j * s.ps);
    if (j == 0) X(j)[0] += w * g_bottom;
    if (j == n - 1) X(j)[0] += w * g_top;
  };
  auto inverse = [&](int j, double* src) {
    s.fft.inverse(reinterpret_cast<fftw_complex*>(src), P + static_cast<std::size_t>(s.j0 + j) * pl);
  };
  auto eliminate_lower = [&](int j, std::size_t m0, std::size_t m1) {
    if (j == 0)
      sweep_scale(X(j), IP(j), m0, m1);
    else
      sweep_elim(X(j), X(j - 1), IP(j), l, m0, m1);
  };
  auto eliminate_upper = [&](int j, std::size_t m0, std::size_t m1) {
    if (j == n - 1)
      sweep_scale(X(j), IP(j), m0, m1);
    else
      sweep_elim(X(j), X(j + 1), IP(j), l, m0, m1);
  };
  auto middle = [&](double* out, std::size_t m0, std::size_t m1) {
    sweep_middle(out, X(k), k > 0 ? X(k - 1) : nullptr, k < n - 1 ? X(k + 1) : nullptr, IP(k), l,
                 m0, m1);
  };
  // Back substitution of one half from x_k (in xk); x_{k∓1} goes to xn. With `invert`, each
  // plane is transformed back as soon as the plane after it no longer needs it (c2r overwrites
  // its input).
  auto back_lower = [&](const double* xk, double* xn, std::size_t m0, std::size_t m1, bool invert) {
    if (k == 0) return;
    sweep_back(xn, X(k - 1), xk, IP(k - 1), l, m0, m1);
    double* prev = xn;
    for (int j = k - 2; j >= 0; --j) {
      sweep_back(X(j), X(j), prev, IP(j), l, m0, m1);
      if (invert) inverse(j + 1, prev);
      prev = X(j);
    }
    if (invert) inverse(0, prev);
  };
  auto back_upper = [&](const double* xk, double* xn, std::size_t m0, std::size_t m1, bool invert) {
    if (k == n - 1) return;
    sweep_back(xn, X(k + 1), xk, IP(k + 1), l, m0, m1);
    double* prev = xn;
    for (int j = k + 2; j < n; ++j) {
      sweep_back(X(j), X(j), prev, IP(j), l, m0, m1);
      if (invert) inverse(j - 1, prev);
      prev = X(j);
    }
    if (invert) inverse(n - 1, prev);
  };

#pragma omp parallel
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    if (nt <= 2) {
      // Halves: thread 0 the planes 0..k, thread 1 (or thread 0 again) the planes k+1..n−1.
      if (t == 0)
        for (int j = 0; j <= k; ++j) {
          forward(j);
          if (j < k) eliminate_lower(j, 0, nm);
        }
      if (t == nt - 1)
        for (int j = n - 1; j > k; --j) {
          forward(j);
          eliminate_upper(j, 0, nm);
        }
#pragma omp barrier
      // Each half solves the middle row itself, into its own buffer: the duplicated work is one
      // plane, and no second barrier is needed.
      middle(mid(t), 0, nm);
      if (t == nt - 1) back_upper(mid(t), next(1), 0, nm, true);
      if (t == 0) {
        back_lower(mid(t), next(0), 0, nm, true);
        inverse(k, mid(t));
      }
    } else {
#pragma omp for schedule(static)
      for (int j = 0; j < n; ++j) forward(j);
      // Contiguous block of modes per thread, a multiple of 8 so blocks do not share cache lines.
      const std::size_t chunk = ((nm + nt - 1) / nt + 7) / 8 * 8;
      const std::size_t m0 = std::min(nm, chunk * t), m1 = std::min(nm, m0 + chunk);
      if (m0 < m1) {
        for (int j = 0; j < k; ++j) eliminate_lower(j, m0, m1);
        for (int j = n - 1; j > k; --j) eliminate_upper(j, m0, m1);
        middle(mid(0), m0, m1);
        back_lower(mid(0), next(0), m0, m1, false);
        back_upper(mid(0), next(1), m0, m1, false);
      }
#pragma omp barrier
#pragma omp for schedule(static)
      for (int j = 0; j < n; ++j)
        inverse(j, j == k ? mid(0) : j == k - 1 ? next(0) : j == k + 1 ? next(1) : X(j));
    }
  }
  if (s.loc == Loc::YFace) {
    std::fill(P, P + pl, 0.0);
    std::fill(P + pl * g.ny, P + pl * (g.ny + 1), 0.0);
  }
}

}  // namespace caps::ft
