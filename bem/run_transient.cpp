#include <cmath>
#include <cstdio>

#include "diagnostics/sample.hpp"
#include "diagnostics/sample_times.hpp"
#include "diagnostics/tank_treading.hpp"
#include "dynamics.hpp"
#include "guards.hpp"
#include "io/diagnostics_h5.hpp"
#include "io/progress.hpp"
#include "io/run_directory.hpp"
#include "io/xdmf_snapshots.hpp"
#include "membrane/surface_fields.hpp"
#include "mesh/geometry.hpp"
#include "run.hpp"
#include "state_check.hpp"
#include "time_stepper.hpp"

namespace caps::bem {

void run_transient(const Case& c, const RunOptions& o) {
  if (!start_resolved(c)) return run_transient(resolve_start(c, 0.0, 0.0), o);
  const Dynamics d(c);
  TimeStepper stepper(d, false);
  const long samples = stepper.samples();
  const long per_snapshot = c.run.snapshot_interval > 0
      ? std::max(1L, std::lround(c.run.snapshot_interval / c.run.output_interval)) : 0;
  if (!o.quiet)
    std::fprintf(stderr, "bemcapsule: %d nodes, %s\n", d.mesh().num_nodes(), stepper.plan().c_str());

  DiagnosticsWriter out(o.out_dir, c, "bemcapsule");
  write_identity(out, new_run_identity(c));
  const StepGuard guard(d);
  out.add_extra_scalar("tank_treading_revolutions");
  std::unique_ptr<SnapshotWriter> snaps;
  if (per_snapshot > 0) snaps = std::make_unique<SnapshotWriter>(o.out_dir);
  Evaluation e;
  d.evaluate(d.mesh().x, e);
  TankTreadingTracker tt(TankTreadingTracker::pick_marker(e.x, centroid(e.x, d.mesh().tri)));
  Progress progress(0.0, c.run.t_end, o.quiet);
  const SampleTimes sample_time(c.run.output_interval);  // k·Δt from a counter
  long k = 0;
  bool row_due = true;
  // The row of sample k, written once the step from it has passed the guards.
  auto write_row = [&](const Evaluation& ev, double t) {
    DiagnosticsSample s = make_sample(t, d.mesh(), ev.x, ev.F, ev.u, d.particle().viscosity_ratio(),
                                      c.flow.shear_rate);
    if (!c.is_drop()) tt.sample(t, ev.x, Vec3(s.xc, s.yc, s.zc));
    s.extras["tank_treading_revolutions"] = c.is_drop() ? NAN : tt.revolutions();
    out.append(s);
    if (snaps && k % per_snapshot == 0) {
      const SurfaceFields f = surface_fields(d.particle(), ev.x, ev.F, ev.u);
      snaps->write(t, ev.x, d.mesh().tri, f.node, f.cell);
    }
    row_due = false;
  };
  const auto on_step = [&](const Evaluation& ev, const Points& x_next, double t, double dt) {
    // ev holds x, F, u at time t (before the step); x_next is the state at t + dt.
    check_state(c, d, ev, t);
    guard.check(ev, x_next, t, dt);
    if (row_due) write_row(ev, t);
    progress.update(t, stepper.steps());
    return true;
  };
  for (; k < samples; ++k) {
    row_due = true;
    stepper.advance(e, sample_time(k), sample_time(k + 1), on_step);
  }
  const double t_last = sample_time(samples);  // the final state: its own checks and row
  check_state(c, d, e, t_last);
  guard.check(e, e.x, t_last, 0.0);
  write_row(e, t_last);
  progress.update(t_last, stepper.steps());
  progress.finish();
  if (!o.quiet) std::fprintf(stderr, "bemcapsule: %s\n", stepper.summary().c_str());
  if (!o.quiet && !tt.periods().empty()) {
    std::fprintf(stderr, "tank-treading periods:");
    for (double T : tt.periods()) std::fprintf(stderr, " %.3f", T);
    std::fprintf(stderr, "\n");
  }
  std::vector<std::string> files{"diagnostics.h5", "case.toml"};
  if (snaps) files.insert(files.end(), {"snapshots.h5", "snapshots.xdmf"});
  report_written("bemcapsule", o.out_dir, files, o.quiet);
}

}  // namespace caps::bem
