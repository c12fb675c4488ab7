#pragma once
// The time step of a boundary-element run, from one output time to the next (landing on it):
//   - bem.dt > 0: fixed Heun steps of plan_steps (bem.dt shortened to a whole number of steps
//     per output interval), two evaluations per step;
//   - bem.dt = 0 (default): adaptive Runge–Kutta–Chebyshev steps (rkc.hpp) at
//     bem.tolerance × a per step; the stage count follows the measured stiffness, so stiff
//     membranes need no hand-set step. The run's edge guard (guards.hpp) is the step's
//     stability check: a step it would stop is retried shorter (Rkc::set_accept).
#include <functional>
#include <memory>
#include <string>

#include "dynamics.hpp"
#include "guards.hpp"
#include "rkc.hpp"

namespace caps::bem {

class TimeStepper {
 public:
  // on_step(e, x_next, t, dt): every accepted step from the evaluation e at time t to x_next;
  // false stops the run (advance returns false).
  using OnStep = std::function<bool(const Evaluation& e, const Points& x_next, double t, double dt)>;

  TimeStepper(const Dynamics& d, bool hold_height);
  // e: the evaluation at t0 on entry, at t1 on return (unless on_step stopped it).
  bool advance(Evaluation& e, double t0, double t1, const OnStep& on_step);
  // Steps and evaluations so far (the adaptive ones include the rejected steps and ρ estimates).
  long steps() const;
  long evaluations() const;
  // Output intervals to t_end (the rows after the first).
  long samples() const;
  std::string plan() const;     // the step plan, for the log
  std::string summary() const;  // what was done, for the log
  bool adaptive() const { return rkc_ != nullptr; }

 private:
  const Dynamics& d_;
  bool hold_;
  StepPlan plan_{};
  std::unique_ptr<StepGuard> guard_;  // the adaptive step's stability check
  std::unique_ptr<Rkc> rkc_;
  long fixed_steps_ = 0;
};

}  // namespace caps::bem
