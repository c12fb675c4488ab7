#include "flow_solver.hpp"

#include <optional>
#include <stdexcept>

#include "operators.hpp"

namespace caps::ft {

FlowSolver::FlowSolver(const Grid& g, FluidProperties props)
    : u(g),
      p(g, g.ny),
      N_prev(g),
      p_prev(g, g.ny),
      g_(g),
      props_(props),
      // Estimate plans are deterministic: a resumed run then repeats an uninterrupted one bitwise.
      solve_u_(g, Location::CellY, Bc::Dirichlet, Planning::Estimate),
      solve_v_(g, Location::FaceY, Bc::Dirichlet, Planning::Estimate),
      solve_p_(g, Location::CellY, Bc::Neumann, Planning::Estimate),
      N_(g),
      rhs_(g),
      lap_(g),
      div_(g, g.ny),
      phi_(g, g.ny),
      rhs_p_(g, g.ny),
      adv_work_(g) {}

void FlowSolver::set_couette() {
  for (int j = 0; j < g_.ny; ++j)
    for (int k = 0; k < g_.nz; ++k)
      for (int i = 0; i < g_.nx; ++i) {
        u.u(i, j, k) = props_.U_top * (j + 0.5) / g_.ny;
        u.w(i, j, k) = 0.0;
        p(i, j, k) = 0.0;
      }
  std::fill(u.v.data.begin(), u.v.data.end(), 0.0);
  have_history = false;
}

void FlowSolver::set_viscosity(const Viscosity* mu_n, const Viscosity* mu_np1, double tolerance) {
  if ((mu_n == nullptr) != (mu_np1 == nullptr))
    throw std::invalid_argument("FlowSolver::set_viscosity: give both μⁿ and μⁿ⁺¹ or neither");
  mu_n_ = mu_n;
  mu_ = mu_np1;
  viscous_tol_ = tolerance;
  if (mu_ && !viscous_solve_) {
    viscous_solve_ = std::make_unique<ViscousSolve>(g_);
    stress_div_ = std::make_unique<StressDivergence>(g_);
    wall_term_ = std::make_unique<Velocity>(g_);
    zero_ = std::make_unique<Velocity>(g_);
  }
}

void FlowSolver::step(double dt, const Velocity& f) {
  if (mu_) {
    step_variable(dt, f);
    return;
  }
  const double rho = props_.rho, mu = props_.mu;
  const double a = rho / dt, b = 0.5 * mu;
  {
    Stopwatch sw(timers.advection);
    advection(u, N_, adv_work_);
  }
  if (!have_history) {  // first step: forward Euler advection (AB2 with Nⁿ⁻¹ = Nⁿ)
    N_prev = N_;
    dt_prev = dt;
  }
  const double r = dt / dt_prev, c1 = 1.0 + 0.5 * r, c0 = -0.5 * r;

  // Right-hand sides, component by component; the explicit half of the viscous term uses the
  // same discrete operator and wall values as the implicit solve: (μ/2)∇²uⁿ = −apply(0, −μ/2).
  struct Comp {
    Field *q, *N, *Np, *rhs, *lap;
    const Field* f;
    FftSolver* solver;
    double g_top;
  };
  Comp comps[3] = {{&u.u, &N_.u, &N_prev.u, &rhs_.u, &lap_.u, &f.u, &solve_u_, props_.U_top},
                   {&u.v, &N_.v, &N_prev.v, &rhs_.v, &lap_.v, &f.v, &solve_v_, 0.0},
                   {&u.w, &N_.w, &N_prev.w, &rhs_.w, &lap_.w, &f.w, &solve_u_, 0.0}};
  std::optional<Stopwatch> sw;
  sw.emplace(timers.viscous);
  for (Comp& c : comps) {
    Field& lap = *c.lap;
    c.solver->apply(0.0, -b, *c.q, lap, 0.0, c.g_top);  // (μ/2) ∇²uⁿ
    const std::size_t n = c.q->data.size();
#pragma omp parallel for schedule(static)
    for (std::size_t m = 0; m < n; ++m)
      c.rhs->data[m] = a * c.q->data[m] - rho * (c1 * c.N->data[m] + c0 * c.Np->data[m]) +
                       lap.data[m] + c.f->data[m];
  }
  add_gradient(p, -1.0, rhs_);  // − ∇pⁿ
  for (Comp& c : comps) c.solver->solve(a, b, *c.rhs, *c.q, 0.0, c.g_top);
  sw.emplace(timers.poisson);

  // Projection.
  divergence(u, div_);
  for (std::size_t m = 0; m < div_.data.size(); ++m) rhs_p_.data[m] = a * div_.data[m];
  solve_p_.solve(0.0, -1.0, rhs_p_, phi_);
  add_gradient(phi_, -1.0 / a, u);
  for (std::size_t m = 0; m < p.data.size(); ++m) p.data[m] += phi_.data[m] - b * div_.data[m];
  sw.reset();

  std::swap(N_prev, N_);
  dt_prev = dt;
  have_history = true;
}

void FlowSolver::step_variable(double dt, const Velocity& f) {
  const double rho = props_.rho, a = rho / dt;
  const double U = props_.U_top;
  {
    Stopwatch sw(timers.advection);
    advection(u, N_, adv_work_);
  }
  if (!have_history) {
    N_prev = N_;
    dt_prev = dt;
  }
  const double r = dt / dt_prev, c1 = 1.0 + 0.5 * r, c0 = -0.5 * r;
  std::optional<Stopwatch> sw;
  sw.emplace(timers.viscous);
  // rhs = a uⁿ − ρ AB2(N) + ½ ∇·τ(μⁿ, uⁿ; U) + ½ (wall part of ∇·τ(μⁿ⁺¹, u*; U)) + f − ∇pⁿ,
  // the wall part being ∇·τ of the zero field with the top wall moving.
  stress_div_->apply(*mu_n_, u, lap_, U);
  Velocity& wall = *wall_term_;
  stress_div_->apply(*mu_, *zero_, wall, U);
  struct Comp {
    Field *q, *N, *Np, *rhs, *lap, *wall;
    const Field* f;
  };
  Comp comps[3] = {{&u.u, &N_.u, &N_prev.u, &rhs_.u, &lap_.u, &wall.u, &f.u},
                   {&u.v, &N_.v, &N_prev.v, &rhs_.v, &lap_.v, &wall.v, &f.v},
                   {&u.w, &N_.w, &N_prev.w, &rhs_.w, &lap_.w, &wall.w, &f.w}};
  for (Comp& c : comps) {
    const std::size_t n = c.q->data.size();
#pragma omp parallel for schedule(static)
    for (std::size_t m = 0; m < n; ++m)
      c.rhs->data[m] = a * c.q->data[m] - rho * (c1 * c.N->data[m] + c0 * c.Np->data[m]) +
                       0.5 * (c.lap->data[m] + c.wall->data[m]) + c.f->data[m];
  }
  // Pressure predictor extrapolated in time, pⁿ + r(pⁿ − pⁿ⁻¹), so that the increment φ is
  // O(Δt²): the splitting error of a variable μ, Δt ∇·(μ ∇∇φ)/ρ − μ∇(Δt ∇²φ/ρ), is not a
  // gradient and acts on the interface where the Laplace pressure moves with the particle.
  if (!have_history) p_prev = p;
  for (std::size_t m = 0; m < p.data.size(); ++m) {
    const double pn = p.data[m];
    p.data[m] = pn + r * (pn - p_prev.data[m]);
    p_prev.data[m] = pn;
  }
  add_gradient(p, -1.0, rhs_);
  // u* starts from uⁿ (stored in u).
  last_viscous_iterations = viscous_solve_->solve(a, 0.5, *mu_, rhs_, u, viscous_tol_);
  sw.emplace(timers.poisson);

  divergence(u, div_);
  for (std::size_t m = 0; m < div_.data.size(); ++m) rhs_p_.data[m] = a * div_.data[m];
  solve_p_.solve(0.0, -1.0, rhs_p_, phi_);
  add_gradient(phi_, -1.0 / a, u);
  for (std::size_t m = 0; m < p.data.size(); ++m)
    p.data[m] += phi_.data[m] - 0.5 * mu_->centre.data[m] * div_.data[m];
  sw.reset();

  std::swap(N_prev, N_);
  dt_prev = dt;
  have_history = true;
}

}  // namespace caps::ft
