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

namespace caps::bem {

namespace {

// Lock for the serial HDF5 library: heights run on several threads.
template <class F>
void hdf5_locked(F&& f) {
#pragma omp critical(caps_hdf5)
  f();
}

QuasiSteadyRow one_height(const Case& base, double h, const std::filesystem::path& dir, bool quiet,
                          const RunIdentity& id) {
  Case c = base;
  c.particle.h0 = h;
  const Dynamics d(c);
  Points x = d.mesh().x;
  const auto [dt, per_sample, steps] = plan_steps(c, d);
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
  HeldPeriod tt(c.run.turns, !c.is_drop(), x, centroid(x, d.mesh().tri));
  SteadinessMonitor monitor(c.run.tolerance);
  QuasiSteadyRow row;
  row.tank_treading_period = NAN;
  Evaluation e;
  const SampleTimes sample_time(c.run.output_interval);  // k·Δt from a counter
  for (long k = 0; k <= steps; ++k) {
    const double t = sample_time(k / per_sample) + static_cast<double>(k % per_sample) * dt;
    if (k == steps) d.evaluate(x, e, true);
    else heun_step(d, x, dt, e, true);  // e: the evaluation at time t, before the step
    check_state(c, d, e, t);
    guard.check(e, x, t);
    if (k % per_sample != 0) continue;
    const DiagnosticsSample s = make_sample(t, d.mesh(), e.x, e.F, e.u, d.particle().viscosity_ratio(),
                                            c.flow.shear_rate);
    hdf5_locked([&] { out->append(s); });
    row.h = s.yc, row.v_lat = s.vy, row.v_slip = s.v_slip, row.D = s.D, row.phi = s.phi;
    row.S_mem = s.S_mem;
    row.S_vrat = s.S_vrat;
    row.v_lat_isolated = s.vy, row.v_slip_isolated = s.v_slip;  // the BEM's problem is isolated
    const bool steady = !tt.steady() && monitor.add(t, s.D, s.phi, s.vy, s.v_slip);
    if (tt.sample(t, e.x, Vec3(s.xc, s.yc, s.zc), steady)) break;
  }
  row.converged = tt.steady();
  row.tank_treading_period = tt.period();  // run.turns: see HeldPeriod
  if (!quiet)
    std::fprintf(stderr, "h = %.3f: %s at t = %.2f, D = %.4f, V_lat = %.5f, V_slip = %.5f\n", h,
                 row.converged ? "steady" : "NOT steady", monitor.last_time(), row.D,
                 row.v_lat, row.v_slip);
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
  // One height per thread (the inner loops then run serially); a single height uses all threads.
  const int nthreads = std::min<int>(omp_get_max_threads(), static_cast<int>(hs.size()));
#pragma omp parallel for schedule(dynamic, 1) num_threads(nthreads) if (hs.size() > 1)
  for (std::size_t i = 0; i < hs.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "h_%.4g", hs[i]);
    try {
      rows[i] = one_height(c, hs[i], o.out_dir / name, o.quiet, id);
    } catch (const std::exception& ex) {
      errors[i] = ex.what();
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
