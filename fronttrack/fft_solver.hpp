#pragma once
// Direct fast solver of the constant-coefficient problem  (a − b ∇²_h) φ = f  on the MAC grid of
// grid.hpp, exact to round-off for the standard 7-point second-order Laplacian ∇²_h.
//
// Method: real 2-D FFT (FFTW r2c / c2r, nz × nx) of every y plane diagonalises the periodic x and
// z second differences, with eigenvalues −(4/dx²) sin²(π kx/nx) − (4/dz²) sin²(π kz/nz); each
// Fourier mode then leaves one tridiagonal system in y, solved by a two-ended Thomas elimination
// (from both walls to the middle plane) whose pivots are precomputed per mode and cached by (a, b).
//
// The three y-boundary kinds (the ghost rule of walls.hpp):
//   cell-centred (Loc::Centre, or XFace / ZFace), Bc::Neumann — pressure / projection. ny planes,
//       ghost φ_{−1} = φ_0, φ_ny = φ_{ny−1}. For a = 0 the (0,0) mode is singular: the mean of f
//       is projected out (the solve is then of f − mean f) and the returned φ has zero mean.
//   cell-centred, Bc::Dirichlet — u and w. ny planes, wall values g_bottom (y = 0) and g_top
//       (y = Ly) through ghosts φ_{−1} = 2 g_bottom − φ_0, φ_ny = 2 g_top − φ_{ny−1}.
//   Loc::YFace, Bc::Dirichlet — v. ny + 1 planes, φ = 0 at j = 0 and j = ny; the unknowns
//       are j = 1..ny−1, planes 0 and ny of f are ignored and are set to zero in φ.
// The x position of the field (u sits on x-faces) does not matter: x and z are periodic with the
// same spacing for every component.
//
// The y systems are definite, and the Thomas algorithm stable, when a·b ≥ 0 (a ≥ 0, b > 0 is SPD;
// a = 0, b = −1 is the plain Laplacian ∇²φ = f).
//
// Threads (OpenMP): with one or two threads each half of the y planes (below / above the middle
// plane) is transformed, eliminated, back-substituted and transformed back by one thread, plane
// by plane while the plane is in that core's cache; with more threads the FFTs are split by plane
// and the sweeps by blocks of modes. One FFTW plan is executed on different arrays, which FFTW
// allows. Every schedule does the same arithmetic per mode (explicit FMAs), so the result is
// bitwise independent of the thread count for a given solver object. FFTW's planner is not
// thread-safe: construction and destruction are serialised by a mutex here, but must not race
// with FFTW planning done elsewhere without that mutex.
#include <memory>
#include <mutex>

#include "grid.hpp"
#include "walls.hpp"

namespace caps::ft {

// FFTW planner effort of the plane transforms (plane_fft.hpp: 1-D row and column plans).
// Measure times candidate plans at construction (once per process: FFTW keeps the result as
// wisdom); the timed choice can differ between processes, so two runs (e.g. an uninterrupted run
// and a restarted one) may differ at round-off level. Estimate plans are chosen without timing,
// the same in every process unless Measure wisdom already exists in it; the solvers of a run use
// Estimate.
enum class Planning { Estimate, Measure };

// out = (a − b ∇²_h) phi with the boundary conditions of (loc, bc) and the given wall values
// (cell-centred Dirichlet only; y-face walls are zero). For YFace, out is zero on planes 0 and ny.
// Only the y position of loc matters (YFace or not).
// phi and out must be distinct fields of the right plane count.
void apply_operator(Loc loc, Bc bc, double a, double b, const Field& phi, Field& out,
                    double g_bottom = 0.0, double g_top = 0.0);

// Serialises FFTW planning (plan creation and destruction) across the solvers of this library.
std::mutex& planner_mutex();

class FftSolver {
 public:
  FftSolver(const Grid& g, Loc loc, Bc bc, Planning planning = Planning::Measure);
  ~FftSolver();
  FftSolver(FftSolver&&) noexcept;
  FftSolver& operator=(FftSolver&&) noexcept;
  FftSolver(const FftSolver&) = delete;
  FftSolver& operator=(const FftSolver&) = delete;

  // Solves (a − b ∇²_h) phi = f. phi may be the same object as f. Uses internal work arrays, so
  // one object must not be used by two threads at once. Throws std::invalid_argument on a
  // field of the wrong shape or a = b = 0, std::runtime_error on a zero pivot (indefinite a, b).
  void solve(double a, double b, const Field& f, Field& phi, double g_bottom = 0.0,
             double g_top = 0.0);

  // apply_operator with this solver's location and boundary condition.
  void apply(double a, double b, const Field& phi, Field& out, double g_bottom = 0.0,
             double g_top = 0.0) const;

  const Grid& grid() const;
  Loc location() const;
  Bc bc() const;
  int planes() const;  // y planes of f and phi

  // How many (a, b) factorisations are kept (least recently used dropped first); default 2,
  // enough for one object alternating between two time-step sizes.
  void set_cache_capacity(int n);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace caps::ft
