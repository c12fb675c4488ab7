#pragma once
// Wall-clock seconds spent in each part of a front-tracking step, accumulated over steps
// (the benchmark and the end-of-run report divide by the step count).
#include <chrono>

namespace caps::ft {

// advection: at λ = 1 also the predictor's right-hand side, built in the same pass
// (predictor_rhs.hpp); viscous: the predictor's solves (and at λ ≠ 1 its right-hand side).
struct StepTimers {
  double advection = 0, viscous = 0, poisson = 0, membrane = 0, spread_interp = 0, front = 0;
  double indicator = 0;  // λ ≠ 1: indicator function and viscosity fields
  long steps = 0;
  double total() const { return advection + viscous + poisson + membrane + spread_interp + front + indicator; }
};

class Stopwatch {
 public:
  explicit Stopwatch(double& acc) : acc_(acc), t0_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { acc_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& acc_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace caps::ft
