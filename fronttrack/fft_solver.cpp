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

namespace caps::ft {

namespace {

std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

bool same_grid(const Grid& a, const Grid& b) {
  return a.nx == b.nx && a.ny == b.ny && a.nz == b.nz && a.Lx == b.Lx && a.Ly == b.Ly &&
         a.Lz == b.Lz;
}

void check_kind(Location loc, Bc bc) {
  if (loc == Location::FaceY && bc != Bc::Dirichlet)
    throw std::invalid_argument("fft_solver: y-face fields take Dirichlet (v = 0) walls only");
}

void check_field(const Field& f, const Grid& g, Location loc, const char* what) {
  if (!same_grid(f.g, g) || f.planes != planes_of(g, loc) ||
      f.data.size() != g.plane() * static_cast<std::size_t>(f.planes))
    throw std::invalid_argument(std::string("fft_solver: ") + what +
                                " has the wrong grid or plane count");
}

// fftw_malloc'd array, so the plans made on it use the SIMD codelets.
template <class T>
struct FftwArray {
  T* p = nullptr;
  explicit FftwArray(std::size_t n = 0) {
    if (n) {
      p = static_cast<T*>(fftw_malloc(sizeof(T) * n));
      if (!p) throw std::bad_alloc();
    }
  }
  ~FftwArray() { fftw_free(p); }
  FftwArray(const FftwArray&) = delete;
  FftwArray& operator=(const FftwArray&) = delete;
};

struct Plan {
  fftw_plan p = nullptr;
  Plan() = default;
  Plan(const Plan&) = delete;
  Plan& operator=(const Plan&) = delete;
  ~Plan() {
    if (p) {
      std::lock_guard lock(planner_mutex());
      fftw_destroy_plan(p);
    }
  }
};

}  // namespace

int planes_of(const Grid& g, Location loc) { return loc == Location::CellY ? g.ny : g.ny + 1; }

void apply_operator(Location loc, Bc bc, double a, double b, const Field& phi, Field& out,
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
  // Field planes holding unknowns; the y neighbours outside them come from the ghost rules.
  const int j0 = loc == Location::CellY ? 0 : 1, j1 = ny;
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
        double vm, vp;
        if (loc == Location::FaceY) {
          vm = ym ? ym[i] : 0.0;
          vp = yp ? yp[i] : 0.0;
        } else if (bc == Bc::Neumann) {
          vm = ym ? ym[i] : v;
          vp = yp ? yp[i] : v;
        } else {
          vm = ym ? ym[i] : 2.0 * g_bottom - v;
          vp = yp ? yp[i] : 2.0 * g_top - v;
        }
        const double lap = cx * (c[ip] - 2.0 * v + c[im]) + cy * (vp - 2.0 * v + vm) +
                           cz * (zp[i] - 2.0 * v + zm[i]);
        o[i] = a * v - b * lap;
      }
    }
  }
  if (loc == Location::FaceY) {
    std::fill(O, O + pl, 0.0);
    std::fill(O + pl * ny, O + pl * (ny + 1), 0.0);
  }
}

// Spectral layout: n planes (the unknown y planes), each nz × nxh complex modes
// (m = kz·nxh + kx, FFTW's r2c order) padded to a stride of ps modes so that every plane has the
// same FFTW alignment. The y sweeps run over j with the modes contiguous in the inner loop.
struct FftSolver::Impl {
  Grid g;
  Location loc;
  Bc bc;
  int n = 0;   // unknown y planes: ny (CellY) or ny − 1 (FaceY)
  int j0 = 0;  // field plane of the first unknown
  int nxh = 0;
  std::size_t nm = 0;  // Fourier modes per plane
  std::size_t ps = 0;  // padded plane stride of the spectral buffer, in complex numbers
  unsigned flags = 0;
  FftwArray<fftw_complex> spec;
  FftwArray<double> scratch;  // one real plane, for planning
  int real_align = 0;
  Plan r2c, c2r, r2c_u, c2r_u;  // aligned plans; unaligned ones made when first needed
  std::vector<double> lam;      // x–z eigenvalue of every mode

  struct Factor {
    double a = 0.0, b = 0.0;
    double l = 0.0;          // scaled off-diagonal
    std::vector<double> ip;  // scaled inverse pivots, n × nm
    bool singular = false;   // (0,0) mode pinned (Neumann, a = 0)
  };
  std::list<Factor> cache;
  std::size_t capacity = 2;

  Impl(const Grid& grid, Location l, Bc b, Planning planning)
      : g(grid),
        loc(l),
        bc(b),
        n(l == Location::CellY ? grid.ny : grid.ny - 1),
        j0(l == Location::CellY ? 0 : 1),
        nxh(grid.nx / 2 + 1),
        nm(static_cast<std::size_t>(grid.nz) * nxh),
        ps((nm + 3) / 4 * 4),  // 64-byte plane stride
        flags(planning == Planning::Measure ? FFTW_MEASURE : FFTW_ESTIMATE),
        spec(ps * std::max(n, 1)),
        scratch(grid.plane()) {}

  void make_unaligned(Plan& pr, Plan& pc) const {
    std::lock_guard lock(planner_mutex());
    // The aligned plans exist already; planning on the internal arrays is harmless.
    if (!pr.p)
      pr.p = fftw_plan_dft_r2c_2d(g.nz, g.nx, scratch.p, spec.p, flags | FFTW_UNALIGNED);
    if (!pc.p)
      pc.p = fftw_plan_dft_c2r_2d(g.nz, g.nx, spec.p, scratch.p, flags | FFTW_UNALIGNED);
    if (!pr.p || !pc.p) throw std::runtime_error("fft_solver: FFTW planning failed");
  }

  const Factor& factor(double a, double b);
};

const FftSolver::Impl::Factor& FftSolver::Impl::factor(double a, double b) {
  for (auto it = cache.begin(); it != cache.end(); ++it)
    if (it->a == a && it->b == b) {
      cache.splice(cache.begin(), cache, it);
      return cache.front();
    }
  // The y system of mode m is  l x_{j−1} + D_j x_j + l x_{j+1} = rhs_j  with l = −b/dy²,
  // D_j = a − b λ_m + 2b/dy² in the interior and the ghost rule folded into the end rows.
  // Everything is multiplied by N = nx·nz so that FFTW's unnormalised round trip needs no
  // separate scaling pass.
  const double N = static_cast<double>(g.nx) * g.nz;
  const double cy = b / (g.dy() * g.dy());
  const double end_shift = loc == Location::FaceY ? 0.0 : (bc == Bc::Neumann ? -cy : cy);
  // Reuse the least recently used entry's storage when full: fresh pages are not free.
  if (cache.size() >= capacity)
    cache.splice(cache.begin(), cache, std::prev(cache.end()));
  else
    cache.emplace_front();
  Factor& f = cache.front();
  f.a = f.b = std::numeric_limits<double>::quiet_NaN();  // invalid until complete
  f.l = -cy * N;
  f.ip.resize(static_cast<std::size_t>(n) * nm);
  f.singular = loc == Location::CellY && bc == Bc::Neumann && a == 0.0;
  const double l2 = f.l * f.l;
  // j outer, modes inner: the pivot recurrence is serial in j but independent across modes, so
  // the inner loop vectorises.
#pragma omp parallel
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    const std::size_t chunk = (nm + nt - 1) / nt;
    const std::size_t m0 = std::min(nm, chunk * t), m1 = std::min(nm, m0 + chunk);
    for (int j = 0; j < n; ++j) {
      // End rows carry the ghost rule (both ends at once when n = 1).
      const double shift = (j == 0 ? end_shift : 0.0) + (j == n - 1 ? end_shift : 0.0);
      double* __restrict ip = f.ip.data() + static_cast<std::size_t>(j) * nm;
      const double* __restrict prev = j == 0 ? ip : ip - nm;
      for (std::size_t m = m0; m < m1; ++m) {
        const double d = (a - b * lam[m] + 2.0 * cy + shift) * N;
        const double piv = j == 0 ? d : d - l2 * prev[m];
        ip[m] = 1.0 / piv;
      }
    }
  }
  // The singular (0,0) mode: pin x_{n−1} = 0; its compatible last equation is then implied.
  if (f.singular) f.ip[static_cast<std::size_t>(n - 1) * nm] = 0.0;
  if (!std::all_of(f.ip.begin(), f.ip.end(), [](double v) { return std::isfinite(v); }))
    throw std::runtime_error("fft_solver: zero pivot in the y sweep (a, b not definite?)");
  f.a = a;
  f.b = b;
  return f;
}

namespace {
const Grid& checked(const Grid& g, Location loc, Bc bc) {
  check_kind(loc, bc);
  if (g.nx < 1 || g.ny < 1 || g.nz < 1 || !(g.Lx > 0) || !(g.Ly > 0) || !(g.Lz > 0))
    throw std::invalid_argument("FftSolver: bad grid");
  return g;
}
}  // namespace

FftSolver::FftSolver(const Grid& g, Location loc, Bc bc, Planning planning)
    : impl_(std::make_unique<Impl>(checked(g, loc, bc), loc, bc, planning)) {
  Impl& s = *impl_;
  s.real_align = fftw_alignment_of(s.scratch.p);
  {
    std::lock_guard lock(planner_mutex());
    s.r2c.p = fftw_plan_dft_r2c_2d(g.nz, g.nx, s.scratch.p, s.spec.p, s.flags);
    s.c2r.p = fftw_plan_dft_c2r_2d(g.nz, g.nx, s.spec.p, s.scratch.p, s.flags);
  }
  if (!s.r2c.p || !s.c2r.p) throw std::runtime_error("FftSolver: FFTW planning failed");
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
Location FftSolver::location() const { return impl_->loc; }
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

  // FFTW's new-array execute needs the arrays aligned like the planning arrays; a std::vector
  // usually is, but fall back to FFTW_UNALIGNED plans rather than assume it.
  const double* F = f.data.data();
  double* P = phi.data.data();
  bool in_ok = true, out_ok = true;
  for (int p = 0; p < s.n; ++p) {
    const std::size_t off = static_cast<std::size_t>(s.j0 + p) * pl;
    in_ok = in_ok && fftw_alignment_of(const_cast<double*>(F + off)) == s.real_align;
    out_ok = out_ok && fftw_alignment_of(P + off) == s.real_align;
  }
  if (!in_ok || !out_ok) s.make_unaligned(s.r2c_u, s.c2r_u);
  const fftw_plan pr = in_ok ? s.r2c.p : s.r2c_u.p;
  const fftw_plan pc = out_ok ? s.c2r.p : s.c2r_u.p;

  const int n = s.n;
  const std::size_t nm = s.nm, ps = s.ps;
  double* X = reinterpret_cast<double*>(s.spec.p);  // re/im interleaved, plane stride 2·ps
  const std::size_t xs = 2 * ps;
  const double l = fac.l;
  const double* IP = fac.ip.data();
  const double N = static_cast<double>(g.nx) * g.nz;
  const double wall = 2.0 * b / (g.dy() * g.dy()) * N;  // ghost term moved to the rhs
  const bool dirichlet_cell = s.loc == Location::CellY && s.bc == Bc::Dirichlet;

#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (int p = 0; p < n; ++p)
      fftw_execute_dft_r2c(pr, const_cast<double*>(F + static_cast<std::size_t>(s.j0 + p) * pl),
                           s.spec.p + p * ps);

    // Contiguous block of modes per thread, a multiple of 8 so blocks do not share cache lines.
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    const std::size_t chunk = ((nm + nt - 1) / nt + 7) / 8 * 8;
    const std::size_t m0 = std::min(nm, chunk * t), m1 = std::min(nm, m0 + chunk);

    if (m0 == 0 && m1 > 0) {
      // Only the (0,0) mode sees the uniform wall values and the mean projection.
      if (dirichlet_cell) {
        X[0] += wall * g_bottom;
        X[(n - 1) * xs] += wall * g_top;
      }
      if (fac.singular) {
        double sum = 0.0;
        for (int j = 0; j < n; ++j) sum += X[j * xs];
        const double mean = sum / n;
        for (int j = 0; j < n; ++j) X[j * xs] -= mean;
      }
    }
    if (m0 < m1) {
      // Forward elimination: x_j ← (rhs_j − l x_{j−1}) / pivot_j.
      {
        double* x = X;
        const double* ip = IP;
        for (std::size_t m = m0; m < m1; ++m) {
          x[2 * m] *= ip[m];
          x[2 * m + 1] *= ip[m];
        }
      }
      for (int j = 1; j < n; ++j) {
        double* __restrict x = X + j * xs;
        const double* __restrict xp = x - xs;
        const double* __restrict ip = IP + j * nm;
        for (std::size_t m = m0; m < m1; ++m) {
          x[2 * m] = (x[2 * m] - l * xp[2 * m]) * ip[m];
          x[2 * m + 1] = (x[2 * m + 1] - l * xp[2 * m + 1]) * ip[m];
        }
      }
      // Back substitution: x_j ← x_j − (l / pivot_j) x_{j+1}.
      for (int j = n - 2; j >= 0; --j) {
        double* __restrict x = X + j * xs;
        const double* __restrict xn = x + xs;
        const double* __restrict ip = IP + j * nm;
        for (std::size_t m = m0; m < m1; ++m) {
          const double c = l * ip[m];
          x[2 * m] -= c * xn[2 * m];
          x[2 * m + 1] -= c * xn[2 * m + 1];
        }
      }
    }
    if (m0 == 0 && m1 > 0 && fac.singular) {
      double sum = 0.0;
      for (int j = 0; j < n; ++j) sum += X[j * xs];
      const double mean = sum / n;
      for (int j = 0; j < n; ++j) X[j * xs] -= mean;
    }
#pragma omp barrier
#pragma omp for schedule(static)
    for (int p = 0; p < n; ++p)
      fftw_execute_dft_c2r(pc, s.spec.p + p * ps, P + static_cast<std::size_t>(s.j0 + p) * pl);
  }
  if (s.loc == Location::FaceY) {
    std::fill(P, P + pl, 0.0);
    std::fill(P + pl * g.ny, P + pl * (g.ny + 1), 0.0);
  }
}

}  // namespace caps::ft
