// Front tracking at held heights (run.mode = "quasi-steady"), the counterpart of
// bem/run_quasi_steady.cpp: the same hold (centroid wall-normal velocity removed from the
// front's motion), the same steadiness test and the same /quasi_steady table, so that FT and
// BEM points are compared at the same height with no release transient.
#include <cmath>
#include <cstdio>

#include "diagnostics/sample.hpp"
#include "diagnostics/stresslet.hpp"
#include "diagnostics/sample_times.hpp"
#include "mesh/geometry.hpp"
#include "diagnostics/steadiness.hpp"
#include "diagnostics/tank_treading.hpp"
#include "front_solver.hpp"
#include "guards.hpp"
#include "io/diagnostics_h5.hpp"
#include "io/progress.hpp"
#include "operators.hpp"
#include "run.hpp"
#include "theory/box_correction.hpp"

namespace caps::ft {

namespace {

// One held height; returns false when stopped by a signal (the row is then not kept).
bool one_height(const Case& base, double h, const std::filesystem::path& dir, bool quiet,
                QuasiSteadyRow& row) {
  Case c = base;
  c.particle.h0 = h;
  FrontSolver s(c);
  s.hold_height(true);
  const StepGuard guard(s);
  guard.check_start(s);
  DiagnosticsWriter out(dir, c, "ftcapsule quasi-steady");
  out.add_extra_scalar("dt");
  out.add_extra_scalar("max_divergence");
  HeldPeriod tt(c.run.turns, !c.is_drop(), s.X, centroid(s.X, s.mesh().tri));
  SteadinessMonitor monitor(c.run.tolerance);
  row = QuasiSteadyRow{};
  row.tank_treading_period = NAN;
  Progress progress(0.0, c.run.t_end, quiet);
  const double umax_allowed = 100.0 * s.flow().properties().U_top;
  const double eps_t = 1e-9 * c.run.t_end;
  double next_sample = 0.0, dt = 0.0;
  const SampleTimes sample_time(c.run.output_interval);  // k·Δt from a counter
  long sample_k = 0;
  Points F, U;
  while (true) {
    if (s.t >= next_sample - eps_t) {
      // The step that reached t_k (to eps_t) is at t_k: exactly, not t_k − 2e-15.
      if (std::abs(s.t - next_sample) <= eps_t) s.t = next_sample;
      try {
        s.sample_state(F, U);
      } catch (const std::runtime_error& e) {
        throw SolverError("h = " + std::to_string(h) + ", t = " + std::to_string(s.t) + ": " + e.what());
      }
      DiagnosticsSample d = make_sample(s.t, s.mesh(), s.X, F, U, s.particle().viscosity_ratio(),
                                        c.flow.shear_rate);
      if (s.retraction_length() > 0)  // the stresslet of the force where the fluid receives it
        d.S_mem = stresslet_membrane(s.transfer_points(s.X), F, Vec3(d.xc, d.yc, d.zc));
      d.extras["dt"] = dt;
      d.extras["max_divergence"] = max_abs_divergence(s.flow().u);
      out.append(d);
      row.h = d.yc, row.v_lat = d.vy, row.v_slip = d.v_slip, row.D = d.D, row.phi = d.phi;
      row.S_mem = d.S_mem, row.S_vrat = d.S_vrat;
      const bool steady = !tt.steady() && monitor.add(s.t, d.D, d.phi, d.vy, d.v_slip);
      if (tt.sample(s.t, s.X, Vec3(d.xc, d.yc, d.zc), steady)) break;
      next_sample = sample_time(++sample_k);
    }
    if (s.t >= c.run.t_end - eps_t) break;
    if (signal_received() != 0) return false;
    const double limit = c.fronttrack.dt > 0 ? c.fronttrack.dt : s.automatic_dt();
    dt = landing_step(limit, s.t, std::min(next_sample, c.run.t_end));
    guard.before_step(s, dt);
    const Points X_before = s.X;
    try {
      s.step(dt);
    } catch (const std::runtime_error& e) {
      throw SolverError("h = " + std::to_string(h) + ", t = " + std::to_string(s.t) + ": " + e.what());
    }
    check_health(s, umax_allowed);
    guard.after_step(s, X_before);
    progress.update(s.t, s.steps);
  }
  progress.finish();
  row.converged = tt.steady();
  row.tank_treading_period = tt.period();  // run.turns: see HeldPeriod
  // The isolated capsule: the box's share from the measured stresslet removed.
  const auto& L = c.fronttrack.domain;
  const theory::BoxCorrection bc =
      theory::box_correction(row.S_mem + row.S_vrat, row.h, theory::BoxSize{L[0], L[1], L[2]});
  row.v_lat_isolated = row.v_lat - bc.dV_lat;
  row.v_slip_isolated = row.v_slip - bc.dV_slip;
  if (!quiet)
    std::fprintf(stderr, "ftcapsule: h = %.3f: %s at t = %.2f, D = %.4f, V_lat = %.5f, V_slip = %.5f "
                 "(isolated: %.5f, %.5f)\n", h, row.converged ? "steady" : "NOT steady",
                 monitor.last_time(), row.D, row.v_lat, row.v_slip, row.v_lat_isolated,
                 row.v_slip_isolated);
  return true;
}

}  // namespace

int run_quasi_steady(const Case& c, const RunOptions& o) {
  if (!start_resolved(c)) return run_quasi_steady(resolve_box_start(c), o);
  // Every height's case passes the load-time checks before the folder is touched.
  for (double h : c.run.heights) {
    Case ch = c;
    ch.particle.h0 = h;
    check_geometry(ch, "run.heights");
  }
  prepare_fresh_output(o.out_dir, o.force, false);
  std::filesystem::create_directories(o.out_dir);
  install_signal_handlers();
  std::vector<QuasiSteadyRow> rows;
  std::vector<std::string> written{"diagnostics.h5", "case.toml"};
  int status = kExitOk;
  std::string error;
  for (double h : c.run.heights) {
    char name[32];
    std::snprintf(name, sizeof name, "h_%.4g", h);
    written.push_back(name);
    QuasiSteadyRow row;
    try {
      if (!one_height(c, h, o.out_dir / name, o.quiet, row)) {
        status = kExitSignal;
        break;
      }
    } catch (const SolverError& e) {
      error = e.what();
      break;
    }
    rows.push_back(row);
  }
  // The rows of the finished heights, also when a later height failed or a signal came.
  DiagnosticsWriter out(o.out_dir, c, "ftcapsule quasi-steady");
  out.write_quasi_steady(rows);
  if (!error.empty()) throw SolverError(error);
  report_written("ftcapsule", o.out_dir, written, o.quiet);
  if (status == kExitSignal)
    std::fprintf(stderr, "ftcapsule: stopped by signal %d; /quasi_steady holds the %zu finished "
                 "heights of %zu\n", signal_received(), rows.size(), c.run.heights.size());
  return status;
}

}  // namespace caps::ft
