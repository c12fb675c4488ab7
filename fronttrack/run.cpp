#include "run.hpp"

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "checkpoint.hpp"
#include "diagnostics/sample.hpp"
#include "diagnostics/stresslet.hpp"
#include "diagnostics/sample_times.hpp"
#include "diagnostics/tank_treading.hpp"
#include "front_solver.hpp"
#include "guards.hpp"
#include "io/diagnostics_h5.hpp"
#include "io/progress.hpp"
#include "io/run_directory.hpp"
#include "io/xdmf_snapshots.hpp"
#include "mesh/geometry.hpp"
#include "operators.hpp"
#include "snapshot_output.hpp"

namespace caps::ft {

namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int s) { g_signal = s; }

}  // namespace

void install_signal_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}
int signal_received() { return g_signal.load(); }

double landing_step(double limit, double t, double t_next) {
  const double span = t_next - t;
  if (span <= limit) return span;
  // 1e-9: a span that is a whole number of limits up to round-off takes that many steps.
  return span / std::ceil(span / limit - 1e-9);
}

void check_health(const FrontSolver& s, double umax_allowed) {
  const double umax = max_speed(s.flow().u);
  if (!std::isfinite(umax) || umax > umax_allowed) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "t = %.4g (step %ld): the run became unstable (max |u| = %.3g); "
                  "reduce [fronttrack] dt or safety", s.t, s.steps, umax);
    throw SolverError(buf);
  }
  for (const auto& x : s.X)
    if (!x.allFinite()) throw SolverError("t = " + std::to_string(s.t) + ": non-finite front position");
}

int run(const Case& c, const RunOptions& o) {
  if (c.quasi_steady()) {
    if (o.resume)
      throw CaseError("--resume: not available with run.mode = \"quasi-steady\" (held heights "
                      "keep no checkpoint; rerun the heights without a row)");
    return run_quasi_steady(c, o);
  }
  if (!start_resolved(c)) return run(resolve_box_start(c), o);  // x0, z0: the box centre
  FrontSolver s(c);
  const StepGuard guard(s);
  const auto ckpt = o.out_dir / "checkpoint.h5";
  double next_sample = 0.0, next_snapshot = 0.0;
  // Every input check comes before the folder is touched (io/run_directory.hpp).
  const ResumePlan plan =
      o.resume ? plan_resume(o.out_dir, c) : ResumePlan{false, new_run_identity(c)};
  const bool resumed = plan.from_checkpoint && read_checkpoint(ckpt, s, next_sample, next_snapshot);
  guard.check_start(s);
  if (!resumed) prepare_fresh_output(o.out_dir, o.force, true);
  // Sampling and snapshot times k·Δt from integer counters (diagnostics/sample_times.hpp).
  const SampleTimes sample_time(c.run.output_interval), snapshot_time(c.run.snapshot_interval);
  long sample_k = std::lround(next_sample / c.run.output_interval);
  long snapshot_k = c.run.snapshot_interval > 0 ? std::lround(next_snapshot / c.run.snapshot_interval) : 0;
  if (o.resume && !resumed)  // said even with --quiet: the run starts over
    std::fprintf(stderr, "ftcapsule: no checkpoint in %s, starting from t = 0\n", o.out_dir.c_str());
  DiagnosticsWriter out(o.out_dir, c, "ftcapsule", resumed);
  write_identity(out, plan.identity);
  out.add_extra_scalar("dt");
  out.add_extra_scalar("max_divergence");
  const bool variable = s.particle().variable_viscosity();
  if (variable) out.add_extra_scalar("viscous_iterations");  // CG iterations of the last step
  if (resumed) out.truncate_after(next_sample - 0.5 * c.run.output_interval);
  std::unique_ptr<FrontSnapshots> snaps;  // membrane, and flow slices through its centroid
  if (c.run.snapshot_interval > 0) {
    snaps = std::make_unique<FrontSnapshots>(o.out_dir, s.flow().grid(), resumed);
    if (resumed) snaps->truncate_after(next_snapshot - 0.5 * c.run.snapshot_interval);
  }
  const Grid& g = s.flow().grid();
  if (!o.quiet)
    std::fprintf(stderr, "ftcapsule: grid %d x %d x %d, %d front nodes, Re = %g%s\n", g.nx, g.ny, g.nz,
                 s.mesh().num_nodes(), c.flow.reynolds, resumed ? ", resumed" : "");
  install_signal_handlers();
  Progress progress(s.t, c.run.t_end, o.quiet, s.steps);
  const double umax_allowed = 100.0 * s.flow().properties().U_top;
  double last_ckpt = 0.0, dt = 0.0;
  const double eps_t = 1e-9 * c.run.t_end;
  Points F, U, X_before;
  while (true) {
    const bool sample_now = s.t >= next_sample - eps_t;
    if (sample_now) {
      // The step that reached t_k (to eps_t) is at t_k: exactly, not t_k − 2e-15.
      if (std::abs(s.t - next_sample) <= eps_t) s.t = next_sample;
      try {
        s.sample_state(F, U);
      } catch (const std::runtime_error& e) {  // the front left the kernel's allowed band
        throw SolverError("t = " + std::to_string(s.t) + ": " + e.what());
      }
      DiagnosticsSample d = make_sample(s.t, s.mesh(), s.X, F, U, s.particle().viscosity_ratio(),
                                        c.flow.shear_rate);
      if (s.retraction_length() > 0)  // the stresslet of the force where the fluid receives it
        d.S_mem = stresslet_membrane(s.transfer_points(s.X), F, Vec3(d.xc, d.yc, d.zc));
      d.extras["dt"] = dt;
      d.extras["max_divergence"] = max_abs_divergence(s.flow().u);
      if (variable) d.extras["viscous_iterations"] = s.flow().last_viscous_iterations;
      out.append(d);
      next_sample = sample_time(++sample_k);
    }
    if (snaps && s.t >= next_snapshot - eps_t) {
      if (!sample_now) {
        try {
          s.sample_state(F, U);
        } catch (const std::runtime_error& e) {  // the front left the kernel's allowed band
          throw SolverError("t = " + std::to_string(s.t) + ": " + e.what());
        }
      }
      snaps->write(s, F, U);
      next_snapshot = snapshot_time(++snapshot_k);
    }
    if (s.t >= c.run.t_end - eps_t) break;
    const int sig = g_signal.load();
    if (sig != 0 || progress.seconds() - last_ckpt > o.checkpoint_seconds) {
      save_checkpoint(ckpt, s, next_sample, next_snapshot, plan.identity);
      last_ckpt = progress.seconds();
      if (sig != 0) {
        progress.finish();
        std::fprintf(stderr, "ftcapsule: stopped by signal %d at t = %.4g; checkpoint written, "
                     "continue with --resume\n", sig, s.t);
        return 130;
      }
    }
    // Land exactly on the next sampling time or t_end.
    const double limit = c.fronttrack.dt > 0 ? c.fronttrack.dt : s.automatic_dt();
    dt = landing_step(limit, s.t, std::min(next_sample, c.run.t_end));
    guard.before_step(s, dt);
    X_before = s.X;
    try {
      s.step(dt);
    } catch (const std::runtime_error& e) {  // e.g. the front reached the wall's kernel band
      throw SolverError("t = " + std::to_string(s.t) + ": " + e.what());
    }
    check_health(s, umax_allowed);
    guard.after_step(s, X_before);
    progress.update(s.t, s.steps);
  }
  progress.finish();
  save_checkpoint(ckpt, s, next_sample, next_snapshot, plan.identity);
  const StepTimers& tm = s.flow().timers;
  if (!o.quiet && tm.steps > 0) {
    const double n = static_cast<double>(tm.steps);
    std::fprintf(stderr, "ftcapsule: %ld steps, %.4f s/step: advection %.4f, viscous %.4f, poisson %.4f, "
                 "membrane %.4f, spread/interp %.4f, front %.4f, indicator %.4f\n", tm.steps,
                 tm.total() / n, tm.advection / n, tm.viscous / n, tm.poisson / n, tm.membrane / n,
                 tm.spread_interp / n, tm.front / n, tm.indicator / n);
  }
  std::vector<std::string> files{"diagnostics.h5", "case.toml", "checkpoint.h5"};
  if (snaps) for (auto& f : FrontSnapshots::file_names()) files.push_back(f);
  report_written("ftcapsule", o.out_dir, files, o.quiet);
  return 0;
}

}  // namespace caps::ft
