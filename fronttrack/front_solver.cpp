#include "front_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "diagnostics/sample.hpp"
#include "laws/law.hpp"
#include "mesh/geometry.hpp"
#include "operators.hpp"
#include "spread_interp.hpp"
#include "step_timers.hpp"

namespace caps::ft {

Grid grid_of(const Case& c) {
  const auto& d = c.fronttrack.domain;
  const auto& n = c.fronttrack.cells;
  return Grid{n[0], n[1], n[2], d[0], d[1], d[2]};
}

Kernel kernel_of(const std::string& name) {
  if (name == "cosine4") return Kernel::Cosine4;
  if (name == "roma3") return Kernel::Roma3;
  if (name == "bao6") return Kernel::Bao6;
  return Kernel::Peskin4;
}

FluidProperties fluid_of(const Case& c) {
  // Units of the notes: a = γ̇ = μ_m = 1 ⇒ ρ = Re (Re = ρ γ̇ a²/μ_m).
  const double a = c.particle.radius, g = c.flow.shear_rate;
  return FluidProperties{c.flow.reynolds / (g * a * a), 1.0, g * c.fronttrack.domain[1],
                         c.fronttrack.base_advection == "explicit" ? BaseAdvection::Explicit
                                                                   : BaseAdvection::Implicit};
}

Case resolve_box_start(const Case& c) {
  return resolve_start(c, 0.5 * c.fronttrack.domain[0], 0.5 * c.fronttrack.domain[2]);
}

FrontSolver::FrontSolver(const Case& c)
    : case_(resolve_box_start(c)),
      particle_(case_),
      flow_(grid_of(c), fluid_of(c)),
      f_(grid_of(c)),
      kernel_(kernel_of(c.fronttrack.kernel)) {
  const Grid& g0 = flow_.grid();
  retraction_ = c.fronttrack.retraction * std::min({g0.dx(), g0.dy(), g0.dz()});
  interp_retracted_ = c.fronttrack.retraction_mode != "spread";
  X = particle_.mesh().x;
  U_pred_.assign(X.size(), Vec3::Zero());
  flow_.set_couette();
  if (particle_.variable_viscosity()) {
    const Grid& g = flow_.grid();
    indicator_ = std::make_unique<IndicatorFunction>(g);
    I_ = std::make_unique<Field>(g, g.ny);
    mu_n_ = std::make_unique<Viscosity>(g);
    mu_np1_ = std::make_unique<Viscosity>(g);
    X_mu_ = X;
    const double lambda = particle_.viscosity_ratio();
    const bool semi = std::max(lambda, 1.0 / lambda) <= kSemiImplicitMaxContrast;
    // check_geometry refuses the implicit base-flow advection with the conjugate-gradient scheme.
    flow_.set_viscosity(mu_n_.get(), mu_np1_.get(), c.fronttrack.viscous_tolerance,
                        semi ? ViscousScheme::SemiImplicit : ViscousScheme::ConjugateGradient);
  }
  restore_step_state();
}

std::string slip_correction_refusal(const Case& c) {
  if (c.is_drop()) return "the slip correction is for elastic membranes (capsules), not drops";
  const Grid g = grid_of(c);
  if (std::abs(g.dx() - g.dy()) > 1e-12 * g.dx() || std::abs(g.dx() - g.dz()) > 1e-12 * g.dx())
    return "the slip correction needs cubic cells (fronttrack.domain / cells)";
  if (c.fronttrack.retraction != 0.0) return "the slip correction needs fronttrack.retraction = 0";
  return "";
}

void FrontSolver::set_slip_correction(bool on) {
  if (!on) {
    slip_.reset();
    return;
  }
  if (const std::string why = slip_correction_refusal(case_); !why.empty())
    throw std::invalid_argument(why);
  const Grid& g = flow_.grid();
  const double mu = flow_.properties().mu;
  slip_ = std::make_unique<SlipCorrection>(particle_.mesh(), g.dx(), mu, kernel_);
  const double M = (1.0 + area_modulus_ratio(case_.particle.law, case_.particle.law_parameters)) *
                   particle_.modulus();
  slip_dt_limit_ = kSlipStability * g.dx() * g.dx() / (slip_->coefficient() * M);
}

void FrontSolver::update_viscosity(const Points& Xs, Viscosity& mu) {
  Stopwatch sw(flow_.timers.indicator);
  indicator_->compute(particle_.mesh(), Xs, *I_);
  mu.set_from_indicator(*I_, flow_.properties().mu, particle_.viscosity_ratio());
}

void FrontSolver::restore_step_state() {
  if (mu_np1_) update_viscosity(X_mu_, *mu_np1_);
  X_after_ = X;
}

Points FrontSolver::transfer_points(const Points& Xs) const {
  if (retraction_ == 0.0) return Xs;
  Points Y = node_normals(particle_.mesh(), Xs);
  for (std::size_t n = 0; n < Xs.size(); ++n) Y[n] = Xs[n] - retraction_ * Y[n];
  return Y;
}

const Points& FrontSolver::at_transfer(const Points& Xs) {
  if (retraction_ == 0.0) return Xs;
  Xt_ = transfer_points(Xs);
  return Xt_;
}

void FrontSolver::step(double dt) {
  const Grid& g = flow_.grid();
  StepTimers& tm = flow_.timers;
  const double U = flow_.properties().U_top;
  Points Uh, U1, F, Xh(X.size());
  // The predictor velocity (header): the last step's I[uⁿ](X^{n−½}) while X is the front that
  // step left; otherwise (the first step, X set from outside) I[uⁿ](Xⁿ).
  const bool continued = have_predictor_ && X == X_after_;
  if (!continued) {
    Stopwatch sw(tm.spread_interp);
    stencils_.assign(g, interp_retracted_ ? at_transfer(X) : X, kernel_);
    interpolate(stencils_, flow_.u, U_pred_, U);
  }
  Points U0_slip;  // the predictor with the slip correction: Uᵖ + W(Xⁿ)
  if (slip_) {
    // W at Xⁿ of the load at Xⁿ, not the last step's W: the slip part is then the plain
    // midpoint rule, stable for rate·dt ≤ 2 (kSlipStability); a lagged W would halve that.
    Stopwatch sw(tm.membrane);
    particle_.force().forces(X, F);
    U0_slip = slip_->velocity(X, F);
    for (std::size_t n = 0; n < X.size(); ++n) U0_slip[n] += U_pred_[n];
  }
  const Points& U0 = slip_ ? U0_slip : U_pred_;
  for (std::size_t n = 0; n < X.size(); ++n) Xh[n] = X[n] + 0.5 * dt * U0[n];
  {
    Stopwatch sw(tm.membrane);
    particle_.force().forces(Xh, F);
  }
  Points Ws;  // the slip correction c⟨f_t⟩_Δ at X^{n+½}, of the load the step spreads
  if (slip_) {
    Stopwatch sw(tm.membrane);
    Ws = slip_->velocity(Xh, F);
  }
  {
    Stopwatch sw(tm.spread_interp);
    // Only the planes the last spread wrote are nonzero (the buffer starts zero).
    clear_planes(f_, f_planes_);
    if (interp_retracted_ || retraction_ == 0.0) {  // one set of stencils serves both transfers
      stencils_.assign(g, at_transfer(Xh), kernel_);
      spread(stencils_, F, f_);
      f_planes_ = touched_planes(stencils_);
    } else {
      spread_stencils_.assign(g, at_transfer(Xh), kernel_);
      spread(spread_stencils_, F, f_);
      f_planes_ = touched_planes(spread_stencils_);
      stencils_.assign(g, Xh, kernel_);
    }
    interpolate(stencils_, flow_.u, Uh, U);  // uⁿ at the midpoint positions
  }
  if (mu_n_) {
    if (X == X_after_) {
      std::swap(*mu_n_, *mu_np1_);  // μⁿ = the last step's μⁿ⁺¹ (header)
    } else {
      update_viscosity(X, *mu_n_);
    }
    for (std::size_t n = 0; n < X.size(); ++n) X_mu_[n] = X[n] + dt * U0[n];  // X̃ⁿ⁺¹
    update_viscosity(X_mu_, *mu_np1_);
  }
  flow_.step(dt, f_, f_planes_);
  {
    Stopwatch sw(tm.spread_interp);
    interpolate(stencils_, flow_.u, U1, U);
  }
  Stopwatch sw(tm.front);
  for (std::size_t n = 0; n < X.size(); ++n) Uh[n] = 0.5 * (Uh[n] + U1[n]);
  if (slip_)
    for (std::size_t n = 0; n < X.size(); ++n) Uh[n] += Ws[n];
  U_pred_.swap(U1);  // I[uⁿ⁺¹](X^{n+½}): the next step's predictor velocity (the fluid's)
  // Held mode: the centroid velocity of the node velocity at the midpoint front (the fluid's,
  // plus the slip correction's when it is on).
  const double vy_hold = hold_height_ ? centroid_velocity(Xh, mesh().tri, Uh).y() : 0.0;
  {
    Points W;  // drop mesh relaxation, volume conservation
    particle_.node_velocity(Xh, Uh, W);
    Uh.swap(W);
  }
  for (std::size_t n = 0; n < X.size(); ++n) {
    X[n] += dt * Uh[n];
    X[n].y() -= dt * vy_hold;
  }
  X_after_ = X;
  have_predictor_ = true;
  ++tm.steps;
  t += dt;
  ++steps;
}

void FrontSolver::sample_state(Points& F, Points& U) const {
  particle_.force().forces(X, F);
  interpolate(DeltaStencils(flow_.grid(), interp_retracted_ ? transfer_points(X) : X, kernel_),
              flow_.u, U, flow_.properties().U_top);
}

double FrontSolver::advective_speed() const {
  const FluidProperties& fp = flow_.properties();
  if (fp.base == BaseAdvection::Explicit) return std::max(max_speed(flow_.u), fp.U_top);
  // The explicit terms move with the disturbance; the front with U(y) + the disturbance.
  double ymax = 0.0;
  for (const Vec3& x : X) ymax = std::max(ymax, x.y());
  const double du = max_disturbance_speed(flow_.u, fp.U_top);
  return std::max(fp.U_top * ymax / flow_.grid().Ly + du, 1e-12);
}

double FrontSolver::membrane_dt_limit() const {
  const Grid& g = flow_.grid();
  const double h = std::min({g.dx(), g.dy(), g.dz()});
  // Membrane limit on the grid scale: the front cannot resolve finer than the kernel width.
  const double mem = kMembraneStability * particle_.damping_factor() *
                     particle_.relaxation_time(std::max(h, particle_.shortest_edge()));
  return slip_ ? std::min(mem, slip_dt_limit_) : mem;
}

double FrontSolver::automatic_dt() const {
  const Grid& g = flow_.grid();
  const double h = std::min({g.dx(), g.dy(), g.dz()});
  const double adv = case_.fronttrack.cfl * h / advective_speed();
  return std::min(adv, case_.fronttrack.safety * membrane_dt_limit());
}

}  // namespace caps::ft
