#pragma once
// The front-tracking run loop: automatic steps that land exactly on the sampling times,
// diagnostics, membrane snapshots, checkpoints on a wall-time interval and on SIGINT/SIGTERM,
// and --resume from the latest checkpoint.
#include <filesystem>
#include <stdexcept>

#include "io/case_file.hpp"
#include "io/solver_error.hpp"

namespace caps::ft {

struct RunOptions {
  std::filesystem::path out_dir = "out";
  bool quiet = false;
  bool resume = false;
  double checkpoint_seconds = 600.0;  // wall time between checkpoints
  bool force = false;                 // a fresh run may replace the outputs in out_dir
};

class FrontSolver;

// Returns 0, or 130 when stopped by a signal after writing a checkpoint. Throws CaseError
// (exit 2) for a case or folder it refuses (guards.hpp, io/run_directory.hpp) before writing
// anything; run.mode = "quasi-steady" runs run_quasi_steady, SolverError (exit 3) when a guard stops the run before a bad row is written.
int run(const Case& c, const RunOptions& o);

// Held heights (run_quasi_steady.cpp): for each of run.heights the centroid is held
// (FrontSolver::hold_height) until the steadiness test of diagnostics/steadiness.hpp is met or
// run.t_end; each height's history in DIR/h_<h>/diagnostics.h5, one /quasi_steady row per
// height in DIR/diagnostics.h5, the same table as bemcapsule's. Heights run one after another
// (each uses all threads); no checkpoints: a stopped run keeps the rows of finished heights
// and returns 130.
int run_quasi_steady(const Case& c, const RunOptions& o);

// Shared by both loops: SIGINT/SIGTERM handlers, and the signal received (0: none).
void install_signal_handlers();
int signal_received();
// The next step: the time to t_next (the next sample or t_end) in equal steps of at most limit.
// Equal steps keep the step ratio r = Δtⁿ/Δtⁿ⁻¹ of the Adams–Bashforth term and of the λ ≠ 1
// extrapolation ũ = uⁿ + r(uⁿ − uⁿ⁻¹) near 1; a short landing step followed by a full one
// (r = 3 at Δt = 0.015 and samples 0.05 apart) made a λ = 4 run unstable (smoke suite).
double landing_step(double limit, double t, double t_next);
// Throws SolverError when the flow or the front is no longer finite or bounded.
void check_health(const FrontSolver& s, double umax_allowed);

}  // namespace caps::ft
