#include "fft_solver.hpp"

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

#include "fftw_memory.hpp"
#include "plane_fft.hpp"

namespace caps::ft {

std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

namespace {

void check_kind(Loc loc, Bc bc) {
  if (loc == Loc::YFace && bc != Bc::Dirichlet)
    throw std::invalid_argument("fft_solver: y-face fields take Dirichlet (v = 0) walls only");
}

void check_field(const Field& f, const Grid& g, Loc loc, const char* what) {
  if (!f.fits(g, loc))
    throw std::invalid_argument(std::string("fft_solver: ") + what +
                                " has the wrong grid or plane count");
}

}  // namespace

void apply_operator(Loc loc, Bc bc, double a, double b, const Field& phi, Field& out,
                    double g_bottom, double g_top) {
  check_kind(loc, bc);
  const Grid& g = phi.g;
  check_field(phi, g, loc, "phi");
  check_field(out, g, loc, "out");
  if (&phi == &out) throw std::invalid_argument("apply_operator: phi and out must differ");
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const double cx = 1.0 / (g.dx() * g.dx()), cy = 1.0 / (g.dy() * g.dy()),
               cz = 1.0 / (g.dz() * g.dz());
  const double* P = phi.data.data();
  double* O = out.data.data();
  const std::size_t pl = g.plane();
  // Field planes holding unknowns; the y neighbours outside them come from the ghost rule
  // (walls.hpp), as sign · (the unknown next to the wall) + weight · g.
  const int j0 = loc == Loc::YFace ? 1 : 0, j1 = ny;
  const Ghost lo = reflect(j0 - 1, ny, loc, bc), hi = reflect(j1, ny, loc, bc);
  const WallValues wall{g_bottom, g_top};
#pragma omp parallel for collapse(2) schedule(static)
  for (int j = j0; j < j1; ++j) {
    for (int k = 0; k < nz; ++k) {
      const double* c = P + g.at(0, j, k);
      const double* zm = P + g.at(0, j, wrap(k - 1, nz));
      const double* zp = P + g.at(0, j, wrap(k + 1, nz));
      // ym/yp: neighbouring row in y, or null when it is a ghost / wall.
      const double* ym = j - 1 >= j0 ? c - pl : nullptr;
      const double* yp = j + 1 < j1 ? c + pl : nullptr;
      double* o = O + g.at(0, j, k);
      for (int i = 0; i < nx; ++i) {
        const int im = i == 0 ? nx - 1 : i - 1, ip = i == nx - 1 ? 0 : i + 1;
        const double v = c[i];
        const double vm = ym ? ym[i] : ghost_value(lo, v, wall);
        const double vp = yp ? yp[i] : ghost_value(hi, v, wall);
        const double lap = cx * (c[ip] - 2.0 * v + c[im]) + cy * (vp - 2.0 * v + vm) +
                           cz * (zp[i] - 2.0 * v + zm[i]);
        o[i] = a * v - b * lap;
      }
    }
  }
  if (loc == Loc::YFace) {
    std::fill(O, O + pl, 0.0);
    std::fill(O + pl * ny, O + pl * (ny + 1), 0.0);
  }
}

namespace {

// c − a·b with a single rounding where the hardware has FMA. Written out so that every code path
// below (vector body, scalar remainder, any thread partition) rounds identically whatever the
// compiler's contraction choices.
inline double fnma(double a, double b, double c) {
#ifdef __FMA__
  return std::fma(-a, b, c);
#else
  return c - a * b;
#endif
}

// The y-sweep kernels, on modes [m0, m1) of planes stored as interleaved re/im; ip is one plane
// of (inverse) pivots, shared by re and im.
void sweep_scale(double* __restrict x, const double* __restrict ip, std::size_t m0,
                 std::size_t m1) {
  for (std::size_t m = m0; m < m1; ++m) {
    x[2 * m] *= ip[m];
    x[2 * m + 1] *= ip[m];
  }
}
// x ← (x − l·xn)·ip: one elimination step against the already eliminated neighbour xn.
void sweep_elim(double* __restrict x, const double* __restrict xn, const double* __restrict ip,
                double l, std::size_t m0, std::size_t m1) {
  for (std::size_t m = m0; m < m1; ++m) {
    x[2 * m] = fnma(l, xn[2 * m], x[2 * m]) * ip[m];
    x[2 * m + 1] = fnma(l, xn[2 * m + 1], x[2 * m + 1]) * ip[m];
  }
}
// out ← y − (l·ip)·xn: one back-substitution step (out may be y).
void sweep_back(double* out, const double* y, const double* __restrict xn,
                const double* __restrict ip, double l, std::size_t m0, std::size_t m1) {
  for (std::size_t m = m0; m < m1; ++m) {
    const double c = l * ip[m];
    out[2 * m] = fnma(c, xn[2 * m], y[2 * m]);
    out[2 * m + 1] = fnma(c, xn[2 * m + 1], y[2 * m + 1]);
  }
}
// out ← (r − l·lo − l·hi)·w: the middle row, where the two eliminations meet; lo / hi are absent
// when the middle row is a wall row.
template <bool Lo, bool Hi>
void sweep_middle_t(double* __restrict out, const double* __restrict r,
                    const double* __restrict lo, const double* __restrict hi,
                    const double* __restrict w, double l, std::size_t m0, std::size_t m1) {
  for (std::size_t m = m0; m < m1; ++m)
    for (std::size_t c = 2 * m; c < 2 * m + 2; ++c) {
      double v = r[c];
      if constexpr (Lo) v = fnma(l, lo[c], v);
      if constexpr (Hi) v = fnma(l, hi[c], v);
      out[c] = v * w[m];
    }
}
void sweep_middle(double* out, const double* r, const double* lo, const double* hi,
                  const double* w, double l, std::size_t m0, std::size_t m1) {
  if (lo && hi)
    sweep_middle_t<true, true>(out, r, lo, hi, w, l, m0, m1);
  else if (lo)
    sweep_middle_t<true, false>(out, r, lo, hi, w, l, m0, m1);
  else if (hi)
    sweep_middle_t<false, true>(out, r, lo, hi, w, l, m0, m1);
  else
    sweep_middle_t<false, false>(out, r, lo, hi, w, l, m0, m1);
}

}  // namespace

// Spectral layout: n planes (the unknown y planes), each nz × nxh complex modes
// (m = kz·nxh + kx, FFTW's r2c order) padded to a stride of ps modes so that every plane has the
// same FFTW alignment. The y sweeps run over j with the modes contiguous in the inner loop.
//
// The y systems are solved by a two-ended ("twisted") Thomas factorisation: forward elimination
// from the bottom wall up to the middle plane k and from the top wall down to it, the middle row
// solved, then back substitution outwards. Its two halves are independent, so with two threads
// each one owns half of the planes and does the FFT, elimination, back substitution and inverse
// FFT of each of its planes while it is in its own cache; only the planes next to k are shared.
// With three or more threads, the planes are split for the FFTs and the modes for the sweeps.
// The per-mode arithmetic is the same in every schedule, so results do not depend on it.
struct FftSolver::Impl {
  Grid g;
  Loc loc;
  Bc bc;
  int n = 0;   // unknown y planes: ny (cell-centred) or ny − 1 (YFace)
  int j0 = 0;  // field plane of the first unknown
  int k = 0;   // middle plane of the two-ended elimination
  int nxh = 0;
  std::size_t nm = 0;  // Fourier modes per plane
  std::size_t ps = 0;  // padded plane stride of the spectral buffer, in complex numbers
  FftwArray<fftw_complex> spec;  // n planes
  // Per half (lower, upper): x_k, and x_{k∓1}, kept out of place so that neither half
  // overwrites a plane the other half still reads.
  FftwArray<fftw_complex> xmid[2], xnext[2];
  PlaneFft fft;
  std::vector<double> lam;      // x–z eigenvalue of every mode
  // The (0,0) mode, solved on its own: it alone sees the wall values and the mean projection.
  std::vector<double> raw00, sol00[2];  // its rhs and solution, re/im per plane

  struct Factor {
    double a = 0.0, b = 0.0;
    double l = 0.0;          // scaled off-diagonal
    std::vector<double> ip;  // n × nm: inverse pivots (j ≠ k), inverse middle pivot (j = k)
    bool singular = false;   // (0,0) mode pinned (Neumann, a = 0)
  };
  std::list<Factor> cache;
  std::size_t capacity = 2;

  Impl(const Grid& grid, Loc l, Bc b, Planning planning)
      : g(grid),
        loc(l),
        bc(b),
        n(l == Loc::YFace ? grid.ny - 1 : grid.ny),
        j0(l == Loc::YFace ? 1 : 0),
        k(std::max(n - 1, 0) / 2),
        nxh(grid.nx / 2 + 1),
        nm(static_cast<std::size_t>(grid.nz) * nxh),
        ps((nm + 3) / 4 * 4),  // 64-byte plane stride
        spec(ps * std::max(n, 1)),
        xmid{FftwArray<fftw_complex>(ps), FftwArray<fftw_complex>(ps)},
        xnext{FftwArray<fftw_complex>(ps), FftwArray<fftw_complex>(ps)},
        fft(grid.nx, grid.nz, planning == Planning::Measure ? FFTW_MEASURE : FFTW_ESTIMATE),
        raw00(2 * std::max(n, 1)),
        sol00{std::vector<double>(2 * std::max(n, 1)), std::vector<double>(2 * std::max(n, 1))} {}

  const Factor& factor(double a, double b);
  void solve_mode00(const Factor& f, double wall_bottom, double wall_top,
                    std::vector<double>& x) const;
};

const FftSolver::Impl::Factor& FftSolver::Impl::factor(double a, double b) {
  for (auto it = cache.begin(); it != cache.end(); ++it)
    if (it->a == a && it->b == b) {
      cache.splice(cache.begin(), cache, it);
      return cache.front();
    }
  // The y system of mode m is  l x_{j−1} + D_j x_j + l x_{j+1} = rhs_j  with l = −b/dy²,
  // D_j = a − b λ_m + 2b/dy² in the interior and the ghost rule folded into the end rows: the
  // value beyond an end unknown is sign · (that unknown) + weight · g (walls.hpp), so the end
  // row's diagonal gains −sign · b/dy² (the same at both walls) and g goes to the rhs.
  // Everything is multiplied by N = nx·nz so that FFTW's unnormalised round trip needs no
  // separate scaling pass.
  const double N = static_cast<double>(g.nx) * g.nz;
  const double cy = b / (g.dy() * g.dy());
  const double end_shift = -reflect(j0 - 1, g.ny, loc, bc).sign * cy;
  // Reuse the least recently used entry's storage when full: fresh pages are not free.
  if (cache.size() >= capacity)
    cache.splice(cache.begin(), cache, std::prev(cache.end()));
  else
    cache.emplace_front();
  Factor& f = cache.front();
  f.a = f.b = std::numeric_limits<double>::quiet_NaN();  // invalid until complete
  f.l = -cy * N;
  f.ip.resize(static_cast<std::size_t>(n) * nm);
  f.singular = loc != Loc::YFace && bc == Bc::Neumann && a == 0.0;
  const double l2 = f.l * f.l;
  auto IP = [&](int j) { return f.ip.data() + static_cast<std::size_t>(j) * nm; };
  // j outer, modes inner: the pivot recurrences are serial in j but independent across modes.
#pragma omp parallel
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    const std::size_t chunk = (nm + nt - 1) / nt;
    const std::size_t m0 = std::min(nm, chunk * t), m1 = std::min(nm, m0 + chunk);
    // 2b/dy² plus, on the end rows, the ghost rule (both ends at once when n = 1).
    auto shift = [&](int j) {
      return 2.0 * cy + ((j == 0 ? end_shift : 0.0) + (j == n - 1 ? end_shift : 0.0));
    };
    for (int j = 0; j < k; ++j) {  // from the bottom: p_j = D_j − l²/p_{j−1}
      const double sh = shift(j);
      double* ip = IP(j);
      const double* prev = j == 0 ? nullptr : IP(j - 1);
      for (std::size_t m = m0; m < m1; ++m) {
        const double d = (fnma(b, lam[m], a) + sh) * N;
        ip[m] = 1.0 / (prev ? fnma(l2, prev[m], d) : d);
      }
    }
    for (int j = n - 1; j > k; --j) {  // from the top: q_j = D_j − l²/q_{j+1}
      const double sh = shift(j);
      double* ip = IP(j);
      const double* prev = j == n - 1 ? nullptr : IP(j + 1);
      for (std::size_t m = m0; m < m1; ++m) {
        const double d = (fnma(b, lam[m], a) + sh) * N;
        ip[m] = 1.0 / (prev ? fnma(l2, prev[m], d) : d);
      }
    }
    {  // the middle row: D_k − l²/p_{k−1} − l²/q_{k+1}
      const double sh = shift(k);
      double* ip = IP(k);
      const double* lo = k > 0 ? IP(k - 1) : nullptr;
      const double* hi = k < n - 1 ? IP(k + 1) : nullptr;
      for (std::size_t m = m0; m < m1; ++m) {
        double d = (fnma(b, lam[m], a) + sh) * N;
        if (lo) d = fnma(l2, lo[m], d);
        if (hi) d = fnma(l2, hi[m], d);
        ip[m] = 1.0 / d;
      }
    }
  }
  // The singular (0,0) mode: pin x_k = 0; the remaining equations then fix the rest, and the
  // redundant one holds because the rhs has zero mean.
  if (f.singular) IP(k)[0] = 0.0;
  if (!std::all_of(f.ip.begin(), f.ip.end(), [](double v) { return std::isfinite(v); }))
    throw std::runtime_error("fft_solver: zero pivot in the y sweep (a, b not definite?)");
  f.a = a;
  f.b = b;
  return f;
}

// The (0,0) y line: the same two-ended elimination on one mode, with the wall terms moved to the
// rhs and, when singular, the mean of the rhs projected out and the mean of the solution removed.
void FftSolver::Impl::solve_mode00(const Factor& f, double wall_bottom, double wall_top,
                                   std::vector<double>& x) const {
  const double l = f.l;
  auto ip = [&](int j) { return f.ip[static_cast<std::size_t>(j) * nm]; };
  for (int c = 0; c < 2; ++c) {  // re, im
    auto X = [&](int j) -> double& { return x[2 * j + c]; };
    for (int j = 0; j < n; ++j) X(j) = raw00[2 * j + c];
    if (c == 0) {
      X(0) += wall_bottom;
      X(n - 1) += wall_top;
    }
    if (f.singular) {
      double sum = 0.0;
      for (int j = 0; j < n; ++j) sum += X(j);
      for (int j = 0; j < n; ++j) X(j) -= sum / n;
    }
    for (int j = 0; j < k; ++j) X(j) = (j == 0 ? X(j) : fnma(l, X(j - 1), X(j))) * ip(j);
    for (int j = n - 1; j > k; --j) X(j) = (j == n - 1 ? X(j) : fnma(l, X(j + 1), X(j))) * ip(j);
    double v = X(k);
    if (k > 0) v = fnma(l, X(k - 1), v);
    if (k < n - 1) v = fnma(l, X(k + 1), v);
    X(k) = v * ip(k);
    for (int j = k - 1; j >= 0; --j) X(j) = fnma(l * ip(j), X(j + 1), X(j));
    for (int j = k + 1; j < n; ++j) X(j) = fnma(l * ip(j), X(j - 1), X(j));
    if (f.singular) {
      double sum = 0.0;
      for (int j = 0; j < n; ++j) sum += X(j);
      for (int j = 0; j < n; ++j) X(j) -= sum / n;
    }
  }
}

namespace {
const Grid& checked(const Grid& g, Loc loc, Bc bc) {
  check_kind(loc, bc);
  if (g.nx < 1 || g.ny < 1 || g.nz < 1 || !(g.Lx > 0) || !(g.Ly > 0) || !(g.Lz > 0))
    throw std::invalid_argument("FftSolver: bad grid");
  return g;
}
}  // namespace

FftSolver::FftSolver(const Grid& g, Loc loc, Bc bc, Planning planning)
    : impl_(std::make_unique<Impl>(checked(g, loc, bc), loc, bc, planning)) {
  Impl& s = *impl_;
  s.lam.resize(s.nm);
  const double cx = 4.0 / (g.dx() * g.dx()), cz = 4.0 / (g.dz() * g.dz());
  for (int kz = 0; kz < g.nz; ++kz)
    for (int kx = 0; kx < s.nxh; ++kx) {
      const double sx = std::sin(std::numbers::pi * kx / g.nx);
      const double sz = std::sin(std::numbers::pi * kz / g.nz);
      s.lam[static_cast<std::size_t>(kz) * s.nxh + kx] = -cx * sx * sx - cz * sz * sz;
    }
}

FftSolver::~FftSolver() = default;
FftSolver::FftSolver(FftSolver&&) noexcept = default;
FftSolver& FftSolver::operator=(FftSolver&&) noexcept = default;

const Grid& FftSolver::grid() const { return impl_->g; }
Loc FftSolver::location() const { return impl_->loc; }
Bc FftSolver::bc() const { return impl_->bc; }
int FftSolver::planes() const { return planes_of(impl_->g, impl_->loc); }
void FftSolver::set_cache_capacity(int n) {
  impl_->capacity = static_cast<std::size_t>(std::max(n, 1));
  while (impl_->cache.size() > impl_->capacity) impl_->cache.pop_back();
}

void FftSolver::apply(double a, double b, const Field& phi, Field& out, double g_bottom,
                      double g_top) const {
  check_field(phi, impl_->g, impl_->loc, "phi");
  apply_operator(impl_->loc, impl_->bc, a, b, phi, out, g_bottom, g_top);
}

void FftSolver::solve(double a, double b, const Field& f, Field& phi, double g_bottom,
                      double g_top) {
  Impl& s = *impl_;
  const Grid& g = s.g;
  check_field(f, g, s.loc, "f");
  check_field(phi, g, s.loc, "phi");
  if (a == 0.0 && b == 0.0) throw std::invalid_argument("FftSolver::solve: a = b = 0");
  const std::size_t pl = g.plane();
  if (s.n == 0) {
    std::fill(phi.data.begin(), phi.data.end(), 0.0);
    return;
  }
  const Impl::Factor& fac = s.factor(a, b);

  const double* F = f.data.data();
  double* P = phi.data.data();

  const int n = s.n, k = s.k;
  const std::size_t nm = s.nm;
  const double l = fac.l;
  // Ghost terms of the (0,0) mode moved to the rhs (uniform wall values), in FFT units: the
  // weight of g in the ghost rule times b/dy², the same at both walls.
  const double wall = reflect(s.j0 - 1, g.ny, s.loc, s.bc).weight * b / (g.dy() * g.dy()) *
                      static_cast<double>(pl);

  auto X = [&](int j) { return reinterpret_cast<double*>(s.spec.p + j * s.ps); };
  auto IP = [&](int j) { return fac.ip.data() + static_cast<std::size_t>(j) * nm; };
  auto mid = [&](int h) { return reinterpret_cast<double*>(s.xmid[h].p); };
  auto next = [&](int h) { return reinterpret_cast<double*>(s.xnext[h].p); };
  auto forward = [&](int j) {
    s.fft.forward(F + static_cast<std::size_t>(s.j0 + j) * pl, s.spec.p + j * s.ps);
    s.raw00[2 * j] = X(j)[0];
    s.raw00[2 * j + 1] = X(j)[1];
  };
  // Inverse FFT of plane j from src, with its (0,0) mode from the separate line solve.
  auto inverse = [&](int j, double* src, const std::vector<double>& sol) {
    src[0] = sol[2 * j];
    src[1] = sol[2 * j + 1];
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
  // plane is transformed back as soon as the plane after it no longer needs it.
  auto back_lower = [&](const double* xk, double* xn, std::size_t m0, std::size_t m1,
                        const std::vector<double>* invert) {
    if (k == 0) return;
    sweep_back(xn, X(k - 1), xk, IP(k - 1), l, m0, m1);
    double* prev = xn;
    for (int j = k - 2; j >= 0; --j) {
      sweep_back(X(j), X(j), prev, IP(j), l, m0, m1);
      if (invert) inverse(j + 1, prev, *invert);
      prev = X(j);
    }
    if (invert) inverse(0, prev, *invert);
  };
  auto back_upper = [&](const double* xk, double* xn, std::size_t m0, std::size_t m1,
                        const std::vector<double>* invert) {
    if (k == n - 1) return;
    sweep_back(xn, X(k + 1), xk, IP(k + 1), l, m0, m1);
    double* prev = xn;
    for (int j = k + 2; j < n; ++j) {
      sweep_back(X(j), X(j), prev, IP(j), l, m0, m1);
      if (invert) inverse(j - 1, prev, *invert);
      prev = X(j);
    }
    if (invert) inverse(n - 1, prev, *invert);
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
      // Each half solves the middle row and the (0,0) line itself, into its own buffers: the
      // duplicated work is one plane, and no second barrier is needed.
      const int h = t;
      s.solve_mode00(fac, wall * g_bottom, wall * g_top, s.sol00[h]);
      middle(mid(h), 0, nm);
      if (t == nt - 1) back_upper(mid(h), next(1), 0, nm, &s.sol00[h]);
      if (t == 0) {
        back_lower(mid(h), next(0), 0, nm, &s.sol00[h]);
        inverse(k, mid(h), s.sol00[h]);
      }
    } else {
#pragma omp for schedule(static)
      for (int j = 0; j < n; ++j) forward(j);
#pragma omp single nowait
      s.solve_mode00(fac, wall * g_bottom, wall * g_top, s.sol00[0]);
      // Contiguous block of modes per thread, a multiple of 8 so blocks do not share cache lines.
      const std::size_t chunk = ((nm + nt - 1) / nt + 7) / 8 * 8;
      const std::size_t m0 = std::min(nm, chunk * t), m1 = std::min(nm, m0 + chunk);
      if (m0 < m1) {
        for (int j = 0; j < k; ++j) eliminate_lower(j, m0, m1);
        for (int j = n - 1; j > k; --j) eliminate_upper(j, m0, m1);
        middle(mid(0), m0, m1);
        back_lower(mid(0), next(0), m0, m1, nullptr);
        back_upper(mid(0), next(1), m0, m1, nullptr);
      }
#pragma omp barrier
#pragma omp for schedule(static)
      for (int j = 0; j < n; ++j)
        inverse(j, j == k ? mid(0) : j == k - 1 ? next(0) : j == k + 1 ? next(1) : X(j),
                s.sol00[0]);
    }
  }
  if (s.loc == Loc::YFace) {
    std::fill(P, P + pl, 0.0);
    std::fill(P + pl * g.ny, P + pl * (g.ny + 1), 0.0);
  }
}

}  // namespace caps::ft
