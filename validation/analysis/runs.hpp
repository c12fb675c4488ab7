#pragma once
// The runs of a manifest and what caps_analyze reads from each: the diagnostics series, the
// case, the resolution and the quasi-steady points.
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/diagnostics_read.hpp"
#include "points.hpp"

namespace caps::analysis {

// Bad command line or manifest: exit status 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Which points the fits take and how many (fits.cpp). The defaults are the report's rules; the
// smoke suite, whose runs are too short to be steady, passes --fit-points all.
struct FitRules {
  bool steady_only = true;      // only held rows that met the steadiness test, of runs ended ok
  std::size_t min_heights = 4;  // distinct heights of a power law or of the all-heights ε_cr
  double min_span = 2.0;        // h_max / h_min of those heights
  std::size_t min_lambdas = 5;  // distinct λ of a β fit
};

struct Options {
  std::filesystem::path manifest, out = "analysis.json";
  CrossingOptions crossing;
  std::vector<double> heights{1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0, 3.5};
  std::set<std::string> exclude;  // manifest figures kept out of the differences and the fits
  FitRules fit;
};

struct Run {
  std::map<std::string, std::string> row;  // manifest columns
  std::filesystem::path dir, file;
  bool has_data = false;
  std::string error;
  DiagnosticsSeries d;
  CaseParams p;
  std::vector<Point> points;
  std::string resolution;
  std::string kind() const { return p.front_tracking() ? "ft" : "bem"; }
  std::string group() const { return kind() + " | " + p.physics_key() + " | " + resolution; }
  bool pooled = true;  // takes part in the differences and the fits
};

// Tab-separated, a header line naming the columns; id and dir are required, file is optional
// (default DIR/diagnostics.h5); relative paths are taken from the manifest's folder.
std::vector<Run> read_manifest(const std::filesystem::path& file);

// Reads every run that has a diagnostics file (and a BEM run's /quasi_steady points). A missing
// or unreadable file is the run's error, or fatal for a run marked ok.
void load_runs(std::vector<Run>& runs, const Options& o);

// Transient runs: window means at the default heights and at every quasi-steady height of a run
// with the same physics, so that the two methods meet at the same h.
void add_crossing_points(std::vector<Run>& runs, const Options& o);

// The text case_attributes gives a case key (e.g. "fronttrack.cells" -> "[96, 96, 48]").
std::string case_text(const Case& c, const std::string& key);

}  // namespace caps::analysis
