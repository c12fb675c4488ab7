#pragma once
// The case file (TOML) shared by both solvers. Every key is optional and takes the default
// below; unknown tables/keys, wrong types and impossible values throw CaseError (exit status 2, io/solver_error.hpp) with a one-line
// message "SOURCE: table.key: reason". Units follow the physics notes (a = γ̇ = μ_m = 1).
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "laws/law.hpp"

namespace caps {

class CaseError : public std::runtime_error {
 public:
  explicit CaseError(const std::string& what);  // newlines are folded so what() is one line
};

// Every registered law parameter at its default.
LawValues default_law_parameters();

// The default of particle.x0 and z0: "the centre", which each solver resolves (resolve_start):
// the middle of the periodic box for ftcapsule, 0 for bemcapsule.
inline constexpr double kCentre = std::numeric_limits<double>::quiet_NaN();

struct ParticleParams {
  std::string type = "capsule";      // "capsule" | "drop"
  std::string law = "neo-hookean";   // a name of laws/registry.cpp (capsules)
  // Every law's parameters (Skalak C, Evans–Skalak A, Mooney–Rivlin psi …) by name, each a
  // [particle] key of its own, defaults and bounds from the law's file; only the chosen law's
  // are used.
  LawValues law_parameters = default_law_parameters();
  double capillary = 0.6;            // ε (capsule) or Ca (drop), > 0
  double viscosity_ratio = 1.0;      // λ, > 0
  int mesh_level = 5;                // icosahedral subdivision level, 0..kMaxMeshLevel
  double radius = 1.0;               // a, > 0
  double h0 = 1.2;                   // initial centre height above the wall y = 0
  double x0 = kCentre, z0 = kCentre;  // initial centre x and z; NaN (kCentre): see resolve_start
};

struct FlowParams {
  bool wall = true;          // false: unbounded shear
  double shear_rate = 1.0;   // γ̇, > 0
  double reynolds = 0.05;    // front tracking only, >= 0
};

struct FrontTrackParams {
  std::array<double, 3> domain{10.0, 10.0, 5.0};  // box lengths, > 0
  std::array<int, 3> cells{96, 96, 48};           // grid cells, > 0
  double dt = 0.0;                                // 0: automatic
  double cfl = 0.3, safety = 0.5;                 // > 0
  double viscous_tolerance = 1e-9;                // λ ≠ 1: relative residual of the viscous solve, > 0
  // Delta kernel: "peskin4" | "cosine4" (the seed's). Held points at h + kΔy/4 (NH, ε = 0.1,
  // Δ = a/6.4): V_lat·h² scatters by 9% over one cell with cosine4 and is smooth with peskin4
  // (validation/ft/grid_phase.sh).
  std::string kernel = "peskin4";  // also "roma3" (3-point), "bao6" (6-point)
  // Spreading and interpolation at X − rΔ n (n the outward node normal, Δ the smallest
  // spacing) instead of at the nodes X: the fluid then sees a capsule of radius about
  // a + (c − r)Δ instead of a + cΔ (validation/ft/retraction_calibration.sh measures c per kernel).
  double retraction = 0.0;  // r, in cells, >= 0
  // "both": spread from and interpolate at X − rΔn (the nodes move with the velocity there);
  // "spread": spread from X − rΔn, interpolate at the nodes X (not adjoint).
  std::string retraction_mode = "both";
  // Advection by the Couette profile U(y) = γ̇y: "implicit" (Crank–Nicolson inside the direct
  // solve; the CFL limit then follows the disturbance |u − U| and the front) or "explicit"
  // (Adams–Bashforth with the rest; the limit is set by the top wall's U = γ̇L_y).
  std::string base_advection = "implicit";
};

struct BemParams {
  double dt = 0.0;  // > 0: fixed Heun steps of this size; 0: adaptive (bem/time_stepper.hpp)
  // Adaptive step: local error per step, RMS over the nodes, in units of the radius, > 0.
  double tolerance = 1e-4;
  // Quasi-steady: each height after the first starts from the previous height's steady shape,
  // translated to the new height (heights then run one after another on all threads).
  bool continuation = false;
};

// Read by both solvers, so that one case file drives both.
struct RunParams {
  std::string mode = "transient";             // "transient" | "quasi-steady" (held heights)
  std::vector<double> heights{1.5, 2.0, 3.0};  // quasi-steady centre heights
  double tolerance = 1e-3;                    // quasi-steady steadiness tolerance, > 0
  int turns = 0;  // quasi-steady capsule: full tank-treading turns to time after steadiness (0: stop)
  double t_end = 50.0;             // > 0
  double output_interval = 0.05;   // diagnostics sampling interval, > 0
  double snapshot_interval = 1.0;  // 0: no snapshots
  int threads = 0;                 // 0: all cores
  double checkpoint_interval = 600.0;  // ftcapsule: wall seconds between checkpoints, > 0
};

struct Case {
  ParticleParams particle;
  FlowParams flow;
  FrontTrackParams fronttrack;
  BemParams bem;
  RunParams run;

  bool is_drop() const { return particle.type == "drop"; }
  bool quasi_steady() const { return run.mode == "quasi-steady"; }
};

// Each override is "table.key=value", value in TOML syntax (a bare word is taken as a string).
// Overrides are applied before validation and validated exactly like file entries.
Case load_case(const std::string& path, const std::vector<std::string>& overrides = {});
Case parse_case(std::string_view toml_text, const std::string& source_name,
                const std::vector<std::string>& overrides = {});

// Every parameter as ("table.key", text), in case-file order; numbers round-trip exactly.
std::vector<std::pair<std::string, std::string>> case_attributes(const Case& c);

// A complete case file; parse_case(to_toml(c), ...) reproduces c exactly.
std::string to_toml(const Case& c);

// c with a particle.x0 or z0 left at kCentre (NaN) replaced by x_centre or z_centre: each
// solver calls it first, ftcapsule with (L_x/2, L_z/2), bemcapsule with (0, 0), so that every
// output holds the start position actually used.
inline Case resolve_start(const Case& c, double x_centre, double z_centre) {
  Case r = c;
  if (std::isnan(r.particle.x0)) r.particle.x0 = x_centre;
  if (std::isnan(r.particle.z0)) r.particle.z0 = z_centre;
  return r;
}
inline bool start_resolved(const Case& c) {  // neither x0 nor z0 is NaN
  return !std::isnan(c.particle.x0) && !std::isnan(c.particle.z0);
}

}  // namespace caps
