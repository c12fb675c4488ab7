#include "flow_solver.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "operators.hpp"
#include "predictor_rhs.hpp"

namespace caps::ft {

FlowSolver::FlowSolver(const Grid& g, FluidProperties props)
    : u(g),
      p(g, g.ny),
      N_prev(g),
      p_prev(g, g.ny),
      u_prev(g),
      g_(g),
      props_(props),
      // Estimate plans are deterministic: a resumed run then repeats an uninterrupted one bitwise.
      // solve_u_ serves u and w (both cell-centred in y, the only position the solver reads).
      solve_u_(g, Loc::Centre, Bc::Dirichlet, Planning::Estimate),
      solve_v_(g, Loc::YFace, Bc::Dirichlet, Planning::Estimate),
      solve_p_(g, Loc::Centre, Bc::Neumann, Planning::Estimate),
      N_(g),
      rhs_(g),
      lap_(g),
      div_(g, g.ny),
      phi_(g, g.ny),
      rhs_p_(g, g.ny),
      adv_work_(g),
      u_ext_(g),
      zero_plane_(g.plane(), 0.0) {
  if (implicit_base()) {
    shear_u_ = std::make_unique<ShearHelmholtz>(g, Loc::Centre, props.U_top);
    shear_v_ = std::make_unique<ShearHelmholtz>(g, Loc::YFace, props.U_top);
  }
}

void FlowSolver::solve_component(int c, double a, double b, const Field& rhs, Field& x,
                                 double g_top) {
  if (implicit_base())
    (c == 1 ? *shear_v_ : *shear_u_).solve(a, b, 0.5 * props_.rho, rhs, x, 0.0, g_top);
  else
    (c == 1 ? solve_v_ : solve_u_).solve(a, b, rhs, x, 0.0, g_top);
}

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

void FlowSolver::set_viscosity(const Viscosity* mu_n, const Viscosity* mu_np1, double tolerance,
                               ViscousScheme scheme) {
  if ((mu_n == nullptr) != (mu_np1 == nullptr))
    throw std::invalid_argument("FlowSolver::set_viscosity: give both μⁿ and μⁿ⁺¹ or neither");
  mu_n_ = mu_n;
  mu_ = mu_np1;
  viscous_tol_ = tolerance;
  scheme_ = scheme;
  if (mu_ && scheme_ == ViscousScheme::ConjugateGradient && implicit_base())
    throw std::invalid_argument(
        "FlowSolver: the implicit base-flow advection is built for the semi-implicit viscous "
        "scheme only");
  if (mu_ && !stress_div_) stress_div_ = std::make_unique<StressDivergence>(g_);
  if (mu_ && scheme_ == ViscousScheme::ConjugateGradient && !viscous_solve_)
    viscous_solve_ = std::make_unique<ViscousSolve>(g_);
}

void FlowSolver::step(double dt, const Velocity& f, PlaneRange f_planes) {
  const double a = props_.rho / dt;
  const bool first = !have_history;  // first step: forward Euler advection (AB2 with Nⁿ⁻¹ = Nⁿ)
  const double r = first ? 1.0 : dt / dt_prev;
  if (mu_) {
    {
      Stopwatch sw(timers.advection);
      advection(u, N_, adv_work_);
      if (implicit_base()) add_base_advection(u, props_.U_top, -1.0, N_);  // N − L_U u
    }
    if (first) N_prev = N_;
    Stopwatch sw(timers.viscous);
    predict_variable(a, r, f, f_planes);
  } else {
    {
      // Nⁿ and the predictor's right-hand side in one pass (timed as the advection).
      Stopwatch sw(timers.advection);
      const PredictorTerms t{2.0 * a, props_.rho, r, implicit_base() ? props_.U_top : 0.0, first,
                             f_planes};
      predictor_rhs(u, f, p, t, adv_work_, N_prev, rhs_);  // Nⁿ over Nⁿ⁻¹
    }
    Stopwatch sw(timers.viscous);
    predict_uniform(a);
  }
  Stopwatch sw(timers.poisson);
  // Projection; the rotational pressure update with the uniform μ or the cell's μⁿ⁺¹.
  divergence(u, div_);
  for (std::size_t m = 0; m < div_.data.size(); ++m) rhs_p_.data[m] = a * div_.data[m];
  solve_p_.solve(0.0, -1.0, rhs_p_, phi_);
  add_gradient(phi_, -1.0 / a, u);
  const std::size_t n = p.data.size();
  double* pc = p.data.data();
  const double *fc = phi_.data.data(), *dc = div_.data.data();
  if (mu_) {
    const double* mc = mu_->centre.data.data();
#pragma omp parallel for schedule(static)
    for (std::size_t m = 0; m < n; ++m) pc[m] += fc[m] - 0.5 * mc[m] * dc[m];
    std::swap(N_prev, N_);
  } else {
    const double b = 0.5 * props_.mu;
#pragma omp parallel for schedule(static)
    for (std::size_t m = 0; m < n; ++m) pc[m] += fc[m] - b * dc[m];
  }
  dt_prev = dt;
  have_history = true;
}

// rhs = a uⁿ − ρ[(1 + r/2)Nⁿ − (r/2)Nⁿ⁻¹] + visc + f, component by component; f is read only on
// the planes f_planes (zero elsewhere). The uniform-μ step builds its right-hand side in
// predictor_rhs instead.
void FlowSolver::assemble_rhs(double a, double r, const Velocity& visc, const Velocity& f,
                              PlaneRange f_planes) {
  const double rho = props_.rho, c1 = 1.0 + 0.5 * r, c0 = -0.5 * r;
  const Field* q[3] = {&u.u, &u.v, &u.w};
  const Field* N[3] = {&N_.u, &N_.v, &N_.w};
  const Field* Np[3] = {&N_prev.u, &N_prev.v, &N_prev.w};
  const Field* F[3] = {&f.u, &f.v, &f.w};
  const Field* V[3] = {&visc.u, &visc.v, &visc.w};
  Field* R[3] = {&rhs_.u, &rhs_.v, &rhs_.w};
  const std::size_t pl = g_.plane();
  for (int c = 0; c < 3; ++c) {
#pragma omp parallel for schedule(static)
    for (int j = 0; j < q[c]->planes; ++j) {
      const std::size_t o = pl * j;
      const double *x = &q[c]->data[o], *nn = &N[c]->data[o], *np = &Np[c]->data[o],
                   *vc = &V[c]->data[o];
      // Outside f_planes a plane of zeros stands in for f: the same sums, without reading f.
      const double* fc = f_planes.contains(j) ? &F[c]->data[o] : zero_plane_.data();
      double* rc = &R[c]->data[o];
      for (std::size_t m = 0; m < pl; ++m)
        rc[m] = a * x[m] - rho * (c1 * nn[m] + c0 * np[m]) + vc[m] + fc[m];
    }
  }
}

void FlowSolver::predict_uniform(double a) {
  // Crank–Nicolson (a − b∇²)u* = (a + b∇²)uⁿ + R without the explicit Laplacian: φ = u* + uⁿ
  // solves (a − b∇²)φ = 2a uⁿ + R with the wall values of u* + uⁿ (2U on the top wall for u),
  // then u* = φ − uⁿ. The same discrete operator and wall values as the two halves.
  // rhs_ = 2a uⁿ − ρ AB2(N) + f − ∇pⁿ, from predictor_rhs.
  const double b = 0.5 * props_.mu, U = props_.U_top;
  solve_component(0, a, b, rhs_.u, lap_.u, 2.0 * U);
  solve_component(1, a, b, rhs_.v, lap_.v);
  solve_component(2, a, b, rhs_.w, lap_.w);
  for (auto [phi, x] : {std::pair{&lap_.u, &u.u}, std::pair{&lap_.v, &u.v}, std::pair{&lap_.w, &u.w}}) {
    const std::size_t n = x->data.size();
    const double* pc = phi->data.data();
    double* xc = x->data.data();
#pragma omp parallel for schedule(static)
    for (std::size_t m = 0; m < n; ++m) xc[m] = pc[m] - xc[m];
  }
}

// Pressure predictor extrapolated in time, p̃ = pⁿ + r(pⁿ − pⁿ⁻¹), so that the increment φ is
// O(Δt²): the splitting error of a variable μ, Δt ∇·(μ ∇∇φ)/ρ − μ∇(Δt ∇²φ/ρ), is not a
// gradient and acts on the interface where the Laplace pressure moves with the particle.
void FlowSolver::pressure_extrapolation(double r) {
  if (!have_history) p_prev = p;
  for (std::size_t m = 0; m < p.data.size(); ++m) {
    const double pn = p.data[m];
    p.data[m] = pn + r * (pn - p_prev.data[m]);
    p_prev.data[m] = pn;
  }
}

void FlowSolver::predict_variable(double a, double r, const Velocity& f, PlaneRange f_planes) {
  const double U = props_.U_top;
  if (scheme_ == ViscousScheme::ConjugateGradient) {
    // rhs = a uⁿ − ρ AB2(N) + ½ V(μⁿ, uⁿ; U) + ½ (top-wall part of V(μⁿ⁺¹, u*; U)) + f − ∇p̃
    stress_div_->apply(*mu_n_, u, lap_, U);
    for (Field* fl : {&lap_.u, &lap_.v, &lap_.w})
      for (double& x : fl->data) x *= 0.5;
    assemble_rhs(a, r, lap_, f, f_planes);
    add_top_wall_term(*mu_, U, 0.5, rhs_.u);
    pressure_extrapolation(r);
    add_gradient(p, -1.0, rhs_);
    // u* starts from uⁿ (stored in u).
    last_viscous_iterations = viscous_solve_->solve(a, 0.5, *mu_, rhs_, u, viscous_tol_);
    return;
  }
  // SemiImplicit: (a − ½μ₀∇²)u* = a uⁿ − ρ AB2(N) + ½ V(μⁿ, uⁿ; U) + ½ V(μⁿ⁺¹, ũ; U) − ½ μ₀ ∇²ũ
  // + f − ∇p̃, solved for φ = u* − ũ, which has homogeneous walls and takes no explicit ∇²:
  //   (a − ½μ₀∇²)φ = a(uⁿ − ũ) − ρ AB2(N) + ½ V(μⁿ, uⁿ; U) + ½ V(μⁿ⁺¹, ũ; U) + f − ∇p̃.
  const double b0 = 0.5 * std::max(mu_->bound, mu_->max);  // ½ μ₀
  if (!have_history) u_prev = u;
  const Field* un[3] = {&u.u, &u.v, &u.w};
  Field* up[3] = {&u_prev.u, &u_prev.v, &u_prev.w};
  Field* ue[3] = {&u_ext_.u, &u_ext_.v, &u_ext_.w};
  for (int c = 0; c < 3; ++c) {
    const std::size_t n = un[c]->data.size();
    const double* x = un[c]->data.data();
    double* xp = up[c]->data.data();
    double* xe = ue[c]->data.data();
#pragma omp parallel for schedule(static)
    for (std::size_t m = 0; m < n; ++m) {
      xe[m] = x[m] + r * (x[m] - xp[m]);
      xp[m] = x[m];
    }
  }
  stress_div_->apply(*mu_n_, u, lap_, U);
  stress_div_->apply(*mu_, u_ext_, rhs_, U);
  // lap = ½ V(μⁿ, uⁿ) + ½ V(μⁿ⁺¹, ũ) − a ũ (assemble_rhs adds a uⁿ).
  Field* L[3] = {&lap_.u, &lap_.v, &lap_.w};
  const Field* S[3] = {&rhs_.u, &rhs_.v, &rhs_.w};
  for (int c = 0; c < 3; ++c) {
    const std::size_t n = L[c]->data.size();
    double* l = L[c]->data.data();
    const double *sc = S[c]->data.data(), *xe = ue[c]->data.data();
#pragma omp parallel for schedule(static)
    for (std::size_t m = 0; m < n; ++m) l[m] = 0.5 * l[m] + 0.5 * sc[m] - a * xe[m];
  }
  if (implicit_base()) {  // − (ρ/2) L_U (ũ + uⁿ): the Crank–Nicolson half of L_U, with φ = u* − ũ
    add_base_advection(u_ext_, U, -0.5 * props_.rho, lap_);
    add_base_advection(u, U, -0.5 * props_.rho, lap_);
  }
  assemble_rhs(a, r, lap_, f, f_planes);
  pressure_extrapolation(r);
  add_gradient(p, -1.0, rhs_);
  solve_component(0, a, b0, rhs_.u, u.u);
  solve_component(1, a, b0, rhs_.v, u.v);
  solve_component(2, a, b0, rhs_.w, u.w);
  Field* uo[3] = {&u.u, &u.v, &u.w};
  for (int c = 0; c < 3; ++c) {
    const std::size_t n = uo[c]->data.size();
    double* x = uo[c]->data.data();
    const double* xe = ue[c]->data.data();
#pragma omp parallel for schedule(static)
    for (std::size_t m = 0; m < n; ++m) x[m] += xe[m];
  }
  last_viscous_iterations = 1;
}

}  // namespace caps::ft
