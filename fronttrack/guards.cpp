#include "guards.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "checkpoint.hpp"
#include "diagnostics/shape.hpp"
#include "diagnostics/volume_guard.hpp"
#include "io/h5.hpp"
#include "io/diagnostics_h5.hpp"
#include "operators.hpp"
#include "run.hpp"

namespace caps::ft {

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[320];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

}  // namespace

void check_geometry(const Case& c, const std::string& source) {
  const Grid g = grid_of(c);
  const double a = c.particle.radius, h0 = c.particle.h0;
  auto fail = [&](const std::string& what) { throw CaseError(source + ": " + what); };
  const double lambda = c.particle.viscosity_ratio;
  if (c.fronttrack.base_advection == "implicit" &&
      std::max(lambda, 1.0 / lambda) > kSemiImplicitMaxContrast)
    fail(fmt("fronttrack.base_advection: \"implicit\" is built for the semi-implicit viscous "
             "step, viscosity contrast up to %g (λ = %g); set \"explicit\"",
             kSemiImplicitMaxContrast, lambda));
  // The kernel spreads W/2 cells to each side (W = 3, 4, 6 points): the supports of the
  // particle and of its periodic image must not overlap, L ≥ 2a + WΔ.
  const char* axis[] = {"x", "y", "z"};
  const double L[] = {g.Lx, g.Ly, g.Lz}, D[] = {g.dx(), g.dy(), g.dz()};
  const int W = support(kernel_of(c.fronttrack.kernel));
  for (int i : {0, 2}) {
    if (L[i] >= 2 * a + W * D[i]) continue;
    char buf[320];
    std::snprintf(buf, sizeof buf, "particle.radius, fronttrack.domain: the particle (diameter "
                  "%.4g) overlaps its periodic image within the kernel's reach: L_%s = %.4g must "
                  "be >= 2 radius + %d cells = %.4g", 2 * a, axis[i], L[i], W, 2 * a + W * D[i]);
    fail(buf);
  }
  // The transfer points X − rΔ n must stay well outside the centre (and keep their order).
  const double rD = c.fronttrack.retraction * std::min({D[0], D[1], D[2]});
  if (rD > 0.25 * a)
    fail(fmt("fronttrack.retraction: r = %.3g cells is %.4g, more than a quarter of "
             "particle.radius (%.4g)", c.fronttrack.retraction, rD, a));
  const double band = kWallGapCells * g.dy();
  if (h0 - a < band)
    fail(fmt("particle.h0, particle.radius: the lowest node, h0 - radius = %.4g, is within "
             "%.2g cells (%.4g) of the wall y = 0, inside the band the wall fold of the kernel "
             "excludes (fronttrack.cells)", h0 - a, kWallGapCells, band));
  if (h0 + a > g.Ly - band)
    fail(fmt("particle.h0, particle.radius, fronttrack.domain: the highest node, h0 + radius = "
             "%.4g, is above or within %.2g cells of the top wall y = L_y = %.4g",
             h0 + a, kWallGapCells, g.Ly));
}

StepGuard::StepGuard(const FrontSolver& s) {
  const SurfaceMesh& m = s.mesh();
  V0_ = volume(m.x, m.tri);
}

double StepGuard::stable_dt(const FrontSolver& s) const {
  const Grid& g = s.flow().grid();
  const double h = std::min({g.dx(), g.dy(), g.dz()});
  const double umax = s.advective_speed();
  // The same limits as FrontSolver::automatic_dt at cfl = safety = 1.
  return std::min(h / umax, s.membrane_dt_limit());
}

void StepGuard::check_start(const FrontSolver& s) const {
  const double dt = s.case_params().fronttrack.dt, limit = stable_dt(s);
  if (dt > limit)
    throw CaseError(fmt("fronttrack.dt: %.4g is above the stability limit %.4g at t = %.4g "
                        "(min of one cell per step and the membrane limit); use a smaller step or "
                        "0 for the automatic one", dt, limit, s.t));
}

void StepGuard::before_step(const FrontSolver& s, double dt) const {
  if (s.case_params().fronttrack.dt <= 0) return;
  const double limit = stable_dt(s);
  if (dt > limit)
    throw SolverError(fmt("t = %.4g: fronttrack.dt = %.4g is now above the stability limit %.4g "
                          "(the flow sped up); reduce fronttrack.dt or use 0 (automatic)",
                          s.t, dt, limit));
}

void StepGuard::after_step(const FrontSolver& s, const Points& X_before) const {
  if (auto e = volume_drift_error(volume(s.X, s.mesh().tri), V0_, s.t); !e.empty())
    throw SolverError(e);
  const Grid& g = s.flow().grid();
  const Vec3 inv(1 / g.dx(), 1 / g.dy(), 1 / g.dz());
  double worst = 0;
  std::size_t node = 0;
  for (std::size_t n = 0; n < s.X.size(); ++n) {
    const double cells = ((s.X[n] - X_before[n]).cwiseAbs().cwiseProduct(inv)).maxCoeff();
    if (cells > worst) worst = cells, node = n;
  }
  if (!(worst <= kMaxCellsPerStep))
    throw SolverError(fmt("t = %.4g: a front node (%.0f) moved %.3g cells in one step (bound %.0f; "
                          "the kernel reaches 1.5 to 3 cells); reduce fronttrack.dt or safety",
                          s.t, static_cast<double>(node), worst, kMaxCellsPerStep));
}

void save_checkpoint(const std::filesystem::path& file, const FrontSolver& s, double next_sample,
                     double next_snapshot, const RunIdentity& id) {
  const std::filesystem::path staging = file.string() + ".partial";
  write_checkpoint(staging, s, next_sample, next_snapshot);
  {
    h5::Id f(h5::open_file(staging), H5Fclose);
    write_identity(f, id, staging, to_toml(s.case_params()));
  }
  std::filesystem::rename(staging, file);
}

}  // namespace caps::ft
