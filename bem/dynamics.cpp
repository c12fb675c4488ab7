#include "dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "diagnostics/sample.hpp"
#include "membrane/make_interface.hpp"
#include "mesh/mesh_upkeep.hpp"
#include "run.hpp"
#include "viscous_velocity.hpp"

namespace caps::bem {

namespace {
double shortest_edge(const SurfaceMesh& m) {
  double l = INFINITY;
  for (const auto& e : m.edges()) l = std::min(l, (m.x[e[0]] - m.x[e[1]]).norm());
  return l;
}
double average_edge(const SurfaceMesh& m) {
  double l = 0.0;
  for (const auto& e : m.edges()) l += (m.x[e[0]] - m.x[e[1]]).norm();
  return l / m.num_edges();
}
}  // namespace

Dynamics::Dynamics(const Case& c)
    : case_(c),
      mesh_(initial_mesh(c)),
      force_(make_interface_force(c, mesh_)),
      single_layer_(mesh_, SingleLayerOptions{c.flow.wall, c.flow.shear_rate, 1.0, 6}),
      min_edge_(shortest_edge(mesh_)),
      mean_edge_(average_edge(mesh_)) {}

void Dynamics::evaluate(const Points& x, Evaluation& e, bool hold_height) const {
  e.x = x;
  force_->forces(x, e.F);
  const double lambda = case_.particle.viscosity_ratio;
  if (lambda != 1.0) {
    // Second-kind equation (viscous_velocity.hpp), warm-started from e.u when it holds the
    // previous evaluation's velocity.
    ViscousVelocityOptions o;
    o.wall = case_.flow.wall, o.shear_rate = case_.flow.shear_rate, o.viscosity_ratio = lambda;
    const GmresResult r = ViscousVelocity(mesh_, o).velocity(x, e.F, e.u);
    if (!r.converged) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "GMRES did not converge (λ = %g, %d iterations, residual %.2e)",
                    lambda, r.iterations, r.residual);
      throw SolverError(buf);
    }
  } else {
    single_layer_.velocity(x, e.F, e.u);
  }
  if (case_.is_drop()) {
    drop_mesh_velocity(mesh_, x, e.u, kDropMeshRelaxation * case_.flow.shear_rate, e.w);
  } else {
    e.w = e.u;
  }
  if (hold_height) {
    const double vy = centroid_velocity(x, mesh_.tri, e.u).y();
    for (auto& v : e.w) v.y() -= vy;
  }
}

void heun_step(const Dynamics& d, Points& x, double dt, Evaluation& e, bool hold_height) {
  d.evaluate(x, e, hold_height);
  Points x1(x.size());
  for (std::size_t n = 0; n < x.size(); ++n) x1[n] = x[n] + dt * e.w[n];
  Evaluation e1;
  if (d.case_params().particle.viscosity_ratio != 1.0) e1.u = e.u;  // GMRES warm start
  d.evaluate(x1, e1, hold_height);
  for (std::size_t n = 0; n < x.size(); ++n) x[n] += 0.5 * dt * (e.w[n] + e1.w[n]);
}

double automatic_dt(const Case& c, double min_edge) {
  const double shear = c.flow.shear_rate;
  const double mem = kStabilityCoefficient * c.particle.capillary * min_edge / c.particle.radius / shear;
  return std::min(mem, 0.02 / shear);
}

StepPlan plan_steps(const Case& c, const Dynamics& d) {
  const double dt_req = c.bem.dt > 0 ? c.bem.dt : automatic_dt(c, d.min_edge());
  const long per_sample =
      std::max(1L, static_cast<long>(std::ceil(c.run.output_interval / dt_req - 1e-9)));
  const double dt = c.run.output_interval / per_sample;
  return {dt, per_sample, static_cast<long>(std::llround(c.run.t_end / dt))};
}

}  // namespace caps::bem
