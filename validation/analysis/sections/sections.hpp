#pragma once
// The parts of caps_analyze's JSON, one function per top-level key, in the order written.
#include <vector>

#include "json.hpp"
#include "runs.hpp"

namespace caps::analysis {

// "runs": each run's manifest row, case, summary, decimated series and points with the §4
// theory at each point (run_entries.cpp).
void write_runs(Json& j, const std::vector<Run>& runs);

// "differences": front tracking − boundary elements at matched physics and h (differences.cpp).
void write_differences(Json& j, const std::vector<Run>& runs);

// "fits": power laws in a/h, ε_cr of (4.18) and β of (4.19), by the rules (fits.cpp).
void write_fits(Json& j, const std::vector<Run>& runs, const FitRules& rules);

// "theory": (4.5)–(4.7), (4.18) against h for each physics and against ε or Ca (theory_curves.cpp).
void write_theory_curves(Json& j, const std::vector<Run>& runs);

}  // namespace caps::analysis
