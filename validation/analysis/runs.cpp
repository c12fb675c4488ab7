#include "runs.hpp"

#include <algorithm>
#include <cmath>

namespace caps::analysis {

namespace {

namespace fs = std::filesystem;

std::string resolution_of(const CaseParams& p) {
  const int level = p.c.particle.mesh_level;
  std::string r = "mesh_level " + std::to_string(level) + " (" +
                  std::to_string(10 * (1 << (2 * level)) + 2) + " nodes)";
  if (p.front_tracking())
    r = "grid " + case_text(p.c, "fronttrack.cells") + " on " +
        case_text(p.c, "fronttrack.domain") + ", " + r;
  return r;
}

}  // namespace

std::string case_text(const Case& c, const std::string& key) {
  for (const auto& [k, text] : case_attributes(c))
    if (k == key) return text;
  return {};
}

void load_runs(std::vector<Run>& runs, const Options& o) {
  for (Run& r : runs) {
    const fs::path& file = r.file;
    const bool ok = r.row.count("status") && r.row["status"] == "ok";
    if (!fs::exists(file)) {
      r.error = "no " + file.filename().string();
      if (ok) throw std::runtime_error(file.string() + ": missing for a run marked ok");
      continue;
    }
    try {
      r.d = read_diagnostics(file);
      r.p = case_params(r.d, file.string());
      if (r.d.quasi_steady) r.points = quasi_steady_points(r.d, r.dir);
    } catch (const std::runtime_error& e) {
      // A run that ended badly may have left a partial file: report it, keep going.
      if (ok) throw;
      r.error = e.what();
      continue;
    }
    r.resolution = resolution_of(r.p);
    r.has_data = true;
    // An unbounded run (flow.wall = false) is the D∞ of its physics, no point of a wall law.
    r.pooled = !o.exclude.count(r.row.count("figure") ? r.row["figure"] : "") && r.p.c.flow.wall;
  }
}

void add_crossing_points(std::vector<Run>& runs, const Options& o) {
  for (Run& r : runs) {
    if (!r.has_data || r.d.quasi_steady) continue;
    std::vector<double> targets;
    for (const Run& q : runs)
      if (q.has_data && q.d.quasi_steady && q.p.c.flow.wall && q.p.physics_key() == r.p.physics_key())
        for (const Point& pt : q.points) targets.push_back(pt.h);
    // A default height within 0.02 of a held one would repeat it.
    for (double h : o.heights)
      if (std::none_of(targets.begin(), targets.end(),
                       [&](double x) { return std::abs(x - h) < 0.02; }))
        targets.push_back(h);
    std::sort(targets.begin(), targets.end());
    targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
    for (double h : targets) {
      Point pt;
      if (crossing_point(r.d, h, o.crossing, pt)) r.points.push_back(pt);
    }
  }
}

}  // namespace caps::analysis
