#pragma once
// Guards of a front-tracking run that keep wrong rows out of the diagnostics:
//   - at load time (CaseError, exit 2): the particle fits the box, clear of its periodic image
//     by the delta kernel's reach and of both walls by the band the wall fold needs;
//   - at the start (exit 2): a user-set fronttrack.dt above the stability limit;
//   - every step, before a row is written (SolverError, exit 3): the user step against the
//     limit (the flow may speed up), the volume drift, and the largest node displacement.
// Checkpoints carry the run identity (io/run_directory.hpp).
#include <filesystem>
#include <string>

#include "front_solver.hpp"
#include "io/case_file.hpp"
#include "io/run_directory.hpp"

namespace caps::ft {

// Front nodes must stay this many Δy from a wall (the band of DeltaStencils, WallMode::Mirror).
inline constexpr double kWallGapCells = 0.25;
// Most cells a node may move in one step in each direction; the kernels reach 1.5 to 3.
inline constexpr double kMaxCellsPerStep = 1.0;

// Throws CaseError("SOURCE: key: reason") when the particle does not fit the box.
void check_geometry(const Case& c, const std::string& source);

class StepGuard {
 public:
  explicit StepGuard(const FrontSolver& s);
  // The stability limit: FrontSolver::automatic_dt's two limits at cfl = safety = 1, i.e.
  // min(Δ/|u|max, kMembraneStability ε min(1, (1+λ)/2) max(Δ, ℓ_min)/γ̇). Measured: D is
  // unchanged to 1e-4 up to the membrane limit and 20% off at twice it; beyond Δ/|u|max the
  // front moves more than a cell per step.
  double stable_dt(const FrontSolver& s) const;
  // CaseError (exit 2) when fronttrack.dt exceeds stable_dt at the current state.
  void check_start(const FrontSolver& s) const;
  // SolverError (exit 3) when a user step dt exceeds stable_dt (automatic steps never do).
  void before_step(const FrontSolver& s, double dt) const;
  // SolverError (exit 3) on a volume drift beyond kMaxVolumeDrift or a node that moved more
  // than kMaxCellsPerStep cells since X_before.
  void after_step(const FrontSolver& s, const Points& X_before) const;

 private:
  double V0_;        // volume of the reference (initial) mesh
};

// write_checkpoint with the run identity and the case text, staged in FILE.partial and renamed.
void save_checkpoint(const std::filesystem::path& file, const FrontSolver& s, double next_sample,
                     double next_snapshot, const RunIdentity& id);

}  // namespace caps::ft
