#pragma once
// Quasi-steady points of a run: the rows of a boundary-element /quasi_steady table, or, for a
// transient run (front tracking or BEM), window means taken where the centroid passes a height.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "io/diagnostics_read.hpp"

namespace caps::analysis {

// A run's case, read back from the diagnostics file (case_from_attributes), and its solver.
struct CaseParams {
  std::string solver, version;  // root attributes beside the case keys
  Case c;
  // The solver attribute is "ftcapsule" or, for held heights, "ftcapsule quasi-steady".
  bool front_tracking() const { return solver.rfind("ftcapsule", 0) == 0; }
  // (type, law, C or A, capillary, λ) as one string: equal keys are matched runs.
  std::string physics_key() const;
};
// source names the file in a CaseError.
CaseParams case_params(const DiagnosticsSeries& d, const std::string& source);

struct Point {
  double h = 0, v_lat = 0, v_slip = 0, D = 0, phi = 0;
  double S22_mem = 0, S22_vrat = 0;
  Mat3 S = Mat3::Zero();        // S_mem + S_vrat (units μγ̇a³)
  double L = 1, B = 1, W = 1;   // semi-axes of the equivalent ellipsoid (4.2)–(4.4)
  double tank_treading_period;  // NaN when unknown
  // Front tracking held rows: the box's share removed (theory::box_correction); NaN otherwise.
  double v_lat_isolated = std::numeric_limits<double>::quiet_NaN();
  double v_slip_isolated = std::numeric_limits<double>::quiet_NaN();
  int converged = -1;           // BEM steadiness test: 1 / 0; −1 for a window mean
  double t = 0;                 // held time of the height (table) or time of the crossing (window)
  int samples = 0;              // samples averaged (window mean); 1 for a table row
  std::string source;           // "quasi-steady" or "crossing"
};

struct CrossingOptions {
  double t_min = 5.0;   // ignore the release transient before this time
  double window = 2.5;  // averaging window centred on the crossing (the membrane-pattern period)
};

// The first passage of yc through h at t ≥ t_min (upwards or downwards), with every quantity
// averaged over the samples within window/2 of the crossing time. false when the run does not
// cross h there or the window does not fit within [t_min, t_end].
bool crossing_point(const DiagnosticsSeries& d, double h, const CrossingOptions& o, Point& out);

// Every row of /quasi_steady; S22_vrat from the matching DIR/h_<h>/diagnostics.h5 (nearest
// final height), 0 at λ = 1.
std::vector<Point> quasi_steady_points(const DiagnosticsSeries& d, const std::filesystem::path& dir);

}  // namespace caps::analysis
