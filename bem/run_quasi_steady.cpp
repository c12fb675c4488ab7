#include <cmath>
#include <cstdio>
#include <omp.h>

#include "diagnostics/sample.hpp"
#include "diagnostics/sample_times.hpp"
#include "diagnostics/steadiness.hpp"
#include "diagnostics/tank_treading.hpp"
#include "dynamics.hpp"
#include "guards.hpp"
#include "io/diagnostics_h5.hpp"
#include "io/run_directory.hpp"
#include "io/progress.hpp"
#include "mesh/geometry.hpp"
#include "run.hpp"
#include "state_check.hpp"
#include "time_stepper.hpp"

namespace caps::bem {

namespace {

// Lock for the serial HDF5 library: heights run on several threads.
template <class F>
void hdf5_locked(F&& f) {
#pragma omp critical(caps_hdf5)
  f();
}

// One held height from the positions `start` (the sphere, or a neighbour's steady shape moved to
// this height); on return `start` holds the last state.
QuasiSteadyRow one_height(const Case& base, double h, const std::filesystem::path& dir, bool quiet,
                          const RunIdentity& id, Points& start) {
  Case c = base;
  c.particle.h0 = h;
  const Dynamics d(c);
  TimeStepper stepper(d, true);
  if (start.empty()) start = d.mesh().x;
  else {  // translate: the centroid to the mesh's, (x0, h, z0)
    const Vec3 shift = centroid(d.mesh().x, d.mesh().tri) - centroid(start, d.mesh().tri);
    for (auto& p : start) p += shift;
  }
  // Closing the file is an HDF5 call too, also when an exception unwinds this height.
  struct LockedDelete {
    void operator()(DiagnosticsWriter* w) const { hdf5_locked([w] { delete w; }); }
  };
  std::unique_ptr<DiagnosticsWriter, LockedDelete> out;
  hdf5_locked([&] {
    out.reset(new DiagnosticsWriter(dir, c, "bemcapsule quasi-steady"));
    write_identity(*out, id);
  });
  const StepGuard guard(d);
  Evaluation e;
  d.evaluate(start, e, true);
  HeldPeriod tt(c.run.turns, !c.is_drop(), e.x, centroid(e.x, d.mesh().tri));
  SteadinessMonitor monitor(c.run.tolerance);
  QuasiSteadyRow row;
  row.tank_treading_period = NAN;
  bool row_due = true;
  // The row of an output time, written once the step from it has passed the guards; false
  // once the height is steady.
  auto write_row = [&](const Evaluation& ev, double t) {
    row_due = false;
    const DiagnosticsSample s = make_sample(t, d.mesh(), ev.x, ev.F, ev.u, d.particle().viscosity_ratio(),
                                            c.flow.shear_rate);
    hdf5_locked([&] { out->append(s); });
    row.h = s.yc, row.v_lat = s.vy, row.v_slip = s.v_slip, row.D = s.D, row.phi = s.phi;
    row.S_mem = s.S_mem;
    row.S_vrat = s.S_vrat;
    row.v_lat_isolated = s.vy, row.v_slip_isolated = s.v_slip;  // the BEM's problem is isolated
    // run.turns: a steady capsule may go on for its tank-treading turns (HeldPeriod).
    const bool steady = !tt.steady() && monitor.add(t, s.D, s.phi, s.vy, s.v_slip);
    return !tt.sample(t, ev.x, Vec3(s.xc, s.yc, s.zc), steady);
  };
  const auto on_step = [&](const Evaluation& ev, const Points& x_next, double t, double dt) {
    check_state(c, d, ev, t);
    guard.check(ev, x_next, t, dt);
    return row_due ? write_row(ev, t) : true;
  };
  const SampleTimes sample_time(c.run.output_interval);  // k·Δt from a counter
  const long samples = stepper.samples();
  bool going = true;
  for (long k = 0; k < samples && going; ++k) {
    row_due = true;
    going = stepper.advance(e, sample_time(k), sample_time(k + 1), on_step);
  }
  if (going) {  // t_end reached: the final state's own checks and row
    const double t_last = sample_time(samples);
    check_state(c, d, e, t_last);
    guard.check(e, e.x, t_last, 0.0);
    write_row(e, t_last);
  }
  start = e.x;
  row.converged = tt.steady();
  row.tank_treading_period = tt.period();  // run.turns: see HeldPeriod
  if (!quiet)
    std::fprintf(stderr, "h = %.3f: %s at t = %.2f, D = %.4f, V_lat = %.5f, V_slip = %.5f; %s\n", h,
                 row.converged ? "steady" : "NOT steady", monitor.last_time(), row.D,
                 row.v_lat, row.v_slip, stepper.summary().c_str());
  return row;
}

}  // namespace

void run_quasi_steady(const Case& c, const RunOptions& o) {
  if (!start_resolved(c)) return run_quasi_steady(resolve_start(c, 0.0, 0.0), o);
  const auto& hs = c.run.heights;
  std::vector<QuasiSteadyRow> rows(hs.size());
  std::vector<std::string> errors(hs.size());
  std::filesystem::create_directories(o.out_dir);
  const RunIdentity id = new_run_identity(c);  // one run: the same id in every file
  auto height = [&](std::size_t i, Points& start) {
    char name[32];
    std::snprintf(name, sizeof name, "h_%.4g", hs[i]);
    try {
      rows[i] = one_height(c, hs[i], o.out_dir / name, o.quiet, id, start);
    } catch (const std::exception& ex) {
      errors[i] = ex.what();
      start.clear();  // the next height starts from the sphere
    }
  };
  if (c.bem.continuation && hs.size() > 1) {
    // One after another, each from the last one's final shape; the inner loops use every thread.
    Points start;
    for (std::size_t i = 0; i < hs.size(); ++i) height(i, start);
  } else {
    // One height per thread (the inner loops then run serially); a single height uses all threads.
    const int nthreads = std::min<int>(omp_get_max_threads(), static_cast<int>(hs.size()));
#pragma omp parallel for schedule(dynamic, 1) num_threads(nthreads) if (hs.size() > 1)
    for (std::size_t i = 0; i < hs.size(); ++i) {
      Points start;
      height(i, start);
    }
  }
  DiagnosticsWriter out(o.out_dir, c, "bemcapsule quasi-steady");
  write_identity(out, id);
  out.write_quasi_steady(rows);
  for (std::size_t i = 0; i < hs.size(); ++i)
    if (!errors[i].empty()) throw SolverError("height " + std::to_string(hs[i]) + ": " + errors[i]);
  std::vector<std::string> written{"diagnostics.h5", "case.toml"};
  for (double h : hs) {
    char name[32];
    std::snprintf(name, sizeof name, "h_%.4g", h);
    written.push_back(name);
  }
  report_written("bemcapsule", o.out_dir, written, o.quiet);
}

}  // namespace caps::bem
