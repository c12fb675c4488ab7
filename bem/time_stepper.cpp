#include "time_stepper.hpp"

#include <cmath>
#include <cstdio>

namespace caps::bem {

TimeStepper::TimeStepper(const Dynamics& d, bool hold_height) : d_(d), hold_(hold_height) {
  const Case& c = d.case_params();
  if (c.bem.dt > 0) {
    plan_ = plan_steps(c, d);
  } else {
    auto eval = [&d, hold_height](const Points& x, Evaluation& e) { d.evaluate(x, e, hold_height); };
    // The first trial step is the explicit limit of a Heun step; the controller grows it.
    rkc_ = std::make_unique<Rkc>(eval, c.bem.tolerance, c.particle.radius, d.automatic_dt());
    // The run's edge guard as the step's stability check: a step it would stop is retried.
    guard_ = std::make_unique<StepGuard>(d);
    rkc_->set_accept([g = guard_.get()](const Evaluation& from, const Evaluation& to, double h) {
      return g->edge_change(from, to.x, h) <= kMaxEdgeChange;
    });
  }
}

bool TimeStepper::advance(Evaluation& e, double t0, double t1, const OnStep& on_step) {
  if (!rkc_) {
    // Heun as heun_step, from the evaluation at hand; the warm starts as before (the last
    // evaluation at a step's start), so that λ ≠ 1 runs repeat too.
    const double dt = plan_.dt;
    const std::size_t n = e.x.size();
    Evaluation e1, next;
    Points x1(n);
    for (long j = 0; j < plan_.per_sample; ++j) {
      for (std::size_t k = 0; k < n; ++k) x1[k] = e.x[k] + dt * e.w[k];
      e1.u = e.u;
      d_.evaluate(x1, e1, hold_);
      Points xn(n);
      for (std::size_t k = 0; k < n; ++k) xn[k] = e.x[k] + 0.5 * dt * (e.w[k] + e1.w[k]);
      ++fixed_steps_;
      if (!on_step(e, xn, t0 + static_cast<double>(j) * dt, dt)) return false;
      next.u = e.u;
      d_.evaluate(xn, next, hold_);
      std::swap(e, next);
    }
    return true;
  }
  double t = t0;
  while (t < t1) {
    const double left = t1 - t;
    // Two near-equal steps rather than one full step and a sliver to land on t1.
    const double hn = rkc_->next_step();
    const double h_max = (hn < left && hn > 0.5 * left) ? 0.5 * left : left;
    const Evaluation before = e;
    const double h = rkc_->step(e, h_max);
    if (!on_step(before, e.x, t, h)) return false;
    t = (h >= left || left - h <= 1e-12 * std::max(1.0, t1)) ? t1 : t + h;
  }
  return true;
}

long TimeStepper::samples() const {
  const RunParams& r = d_.case_params().run;
  if (!rkc_) return plan_.steps / plan_.per_sample;  // as the fixed step always did
  return static_cast<long>(std::floor(r.t_end / r.output_interval + 1e-9));
}

std::string TimeStepper::plan() const {
  char buf[160];
  if (rkc_)
    std::snprintf(buf, sizeof buf, "adaptive step (RKC), tolerance %.3g a per step",
                  d_.case_params().bem.tolerance);
  else
    std::snprintf(buf, sizeof buf, "dt = %.4g (case file), %ld steps", plan_.dt, plan_.steps);
  return buf;
}

long TimeStepper::steps() const { return rkc_ ? rkc_->stats().steps : fixed_steps_; }

long TimeStepper::evaluations() const {
  // Fixed: two per step and the one at the start.
  return rkc_ ? rkc_->stats().evaluations + 1 : 2 * fixed_steps_ + 1;
}

std::string TimeStepper::summary() const {
  char buf[260];
  if (rkc_) {
    const RkcStats& s = rkc_->stats();
    std::snprintf(buf, sizeof buf, "%ld adaptive steps (%ld rejected, %ld refused as unstable, at "
                  "most %d stages, rho = %.3g from %ld estimates of %ld evaluations), %ld "
                  "evaluations", s.steps, s.rejected, s.refused, s.max_stages, s.rho,
                  s.rho_estimates, s.rho_evaluations, evaluations());
  } else {
    std::snprintf(buf, sizeof buf, "%ld steps of %.4g, %ld evaluations", fixed_steps_, plan_.dt,
                  evaluations());
  }
  return buf;
}

}  // namespace caps::bem
