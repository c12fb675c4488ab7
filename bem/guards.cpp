#include "guards.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "diagnostics/shape.hpp"
#include "diagnostics/volume_guard.hpp"
#include "mesh/geometry.hpp"
#include "run.hpp"

namespace caps::bem {

void check_steps(const Case& c) {
  const double automatic = Dynamics(c).automatic_dt();
  char buf[320];
  if (c.bem.dt > kMaxDtOverAutomatic * automatic) {
    std::snprintf(buf, sizeof buf, "bem.dt: %.4g is above %.2g x the automatic step %.4g, the "
                  "measured stability margin; use a smaller step or 0 for the automatic one",
                  c.bem.dt, kMaxDtOverAutomatic, automatic);
    throw CaseError(buf);
  }
  // The same count as plan_steps, in floating point so that it cannot overflow.
  const double dt_req = c.bem.dt > 0 ? c.bem.dt : automatic;
  const double per_sample = std::max(1.0, std::ceil(c.run.output_interval / dt_req - 1e-9));
  const double steps = c.run.t_end / c.run.output_interval * per_sample;
  if (!(steps <= kMaxSteps)) {
    std::snprintf(buf, sizeof buf, "run.t_end: the run needs %.3g steps of %.4g (more than %.0e); "
                  "shorten run.t_end or raise bem.dt", steps, c.run.output_interval / per_sample,
                  kMaxSteps);
    throw CaseError(buf);
  }
}

StepGuard::StepGuard(const Dynamics& d) : d_(d), V0_(volume(d.mesh().x, d.mesh().tri)) {}

void StepGuard::check(const Evaluation& e, const Points& x_next, double t, double dt) const {
  const SurfaceMesh& m = d_.mesh();
  if (auto err = volume_drift_error(volume(e.x, m.tri), V0_, t); !err.empty())
    throw SolverError(err);
  const double worst = edge_change(e, x_next, dt);
  if (!(worst <= kMaxEdgeChange)) {
    char buf[300];
    if (d_.case_params().bem.dt > 0)
      std::snprintf(buf, sizeof buf, "t = %.4g: an edge changed by %.3g shortest edges in one step "
                    "beyond the shear and its start velocity's (bound %.2g): the step went unstable; "
                    "reduce bem.dt", t, worst, kMaxEdgeChange);
    else
      std::snprintf(buf, sizeof buf, "t = %.4g: an edge changed by %.3g shortest edges in one step "
                    "beyond the shear and its start velocity's (bound %.2g): the adaptive step went "
                    "unstable also at 1/16 of its length; lower bem.tolerance (now %.3g)", t, worst,
                    kMaxEdgeChange, d_.case_params().bem.tolerance);
    throw SolverError(buf);
  }
}

double StepGuard::edge_change(const Evaluation& e, const Points& x_next, double dt) const {
  const SurfaceMesh& m = d_.mesh();
  const double l_min = d_.particle().shortest_edge();
  const double strain = kMaxEdgeStrain * d_.case_params().flow.shear_rate * dt;
  double worst = 0;  // the largest change beyond the shear's share, in shortest edges
  for (const auto& ed : m.edges()) {
    const Vec3 change = (x_next[ed[0]] - e.x[ed[0]]) - (x_next[ed[1]] - e.x[ed[1]]);
    // Against the nearer of two references (guards.hpp): no motion, and the change that the
    // start velocities foresee.
    const Vec3 unforeseen = change - dt * (e.w[ed[0]] - e.w[ed[1]]);
    const double c = std::fmin(change.norm(), unforeseen.norm());  // NaN only if the change is
    const double beyond = (c - strain * (e.x[ed[0]] - e.x[ed[1]]).norm()) / l_min;
    if (!(beyond <= worst)) worst = beyond;  // a NaN stays
  }
  return worst;
}

}  // namespace caps::bem
