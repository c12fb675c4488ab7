// caps_analyze MANIFEST.tsv [--out FILE.json] [--t-min T] [--window W] [--heights h1,h2,...]
//              [--exclude-from-fits FIGURE]...
// Reads the runs a suite produced (validation/Snakefile writes the manifest) and writes one
// JSON file with everything the validation report shows: each run's summary, decimated series
// and quasi-steady points with the §4 theory at each point, front-tracking vs boundary-element
// differences at matched (type, law, ε or Ca, λ, h), power-law fits in a/h, ε_cr of (4.18) and
// β of (4.19), and theory curves (4.5)–(4.7), (4.17), (4.18). The parts are in sections/.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "json.hpp"
#include "runs.hpp"
#include "sections/sections.hpp"
#include "theory/theory.hpp"
#include "version.hpp"

using namespace caps;
using namespace caps::analysis;
namespace fs = std::filesystem;

namespace {

double parse_number(const std::string& s, const std::string& what) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !std::isfinite(v))
    throw BadInput(what + ": not a number: '" + s + "'");
  return v;
}

Options parse_args(int argc, char** argv) {
  Options o;
  bool have_manifest = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw BadInput(a + " needs a value");
      return argv[++i];
    };
    if (a == "--out") {
      o.out = next();
    } else if (a == "--t-min") {
      o.crossing.t_min = parse_number(next(), a);
    } else if (a == "--window") {
      o.crossing.window = parse_number(next(), a);
      if (!(o.crossing.window > 0)) throw BadInput("--window must be > 0");
    } else if (a == "--heights") {
      o.heights.clear();
      std::stringstream ss(next());
      for (std::string item; std::getline(ss, item, ',');) {
        const double h = parse_number(item, a);
        if (!(h > 0)) throw BadInput("--heights: each height must be > 0");
        o.heights.push_back(h);
      }
    } else if (a == "--exclude-from-fits") {
      o.exclude.insert(next());
    } else if (a == "--fit-points") {
      const std::string v = next();
      if (v != "steady" && v != "all") throw BadInput("--fit-points: steady or all");
      o.fit.steady_only = v == "steady";
    } else if (a == "--fit-min-heights" || a == "--fit-min-lambdas") {
      const double n = parse_number(next(), a);
      if (!(n >= 2 && n == std::floor(n))) throw BadInput(a + ": an integer >= 2");
      (a == "--fit-min-heights" ? o.fit.min_heights : o.fit.min_lambdas) = static_cast<std::size_t>(n);
    } else if (a == "--fit-min-span") {
      o.fit.min_span = parse_number(next(), a);
      if (!(o.fit.min_span >= 1)) throw BadInput("--fit-min-span: >= 1");
    } else if (!a.empty() && a[0] == '-') {
      throw BadInput("unknown option " + a);
    } else if (!have_manifest) {
      o.manifest = a;
      have_manifest = true;
    } else {
      throw BadInput("unexpected argument " + a);
    }
  }
  if (!have_manifest) throw BadInput("no manifest given");
  return o;
}

void write_options(Json& j, const Options& o) {
  j.key("options").begin_object();
  j.field("manifest", o.manifest.string()).field("t_min", o.crossing.t_min);
  j.field("window", o.crossing.window).field("heights", o.heights);
  std::string ex;
  for (const auto& f : o.exclude) ex += (ex.empty() ? "" : " ") + f;
  j.field("excluded_figures", ex);
  j.key("fit_rules").begin_object();
  j.field("steady_only", o.fit.steady_only).field("min_heights", o.fit.min_heights);
  j.field("min_span", o.fit.min_span).field("min_lambdas", o.fit.min_lambdas);
  j.end_object();
  j.field("stresslet_coefficient", theory::kStressletCoefficient);
  j.end_object();
}

// Through a temporary file, so that a failed run leaves no half-written analysis.
void write_file(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error(file.string() + ": cannot write");
    out << text << "\n";
    if (!out) throw std::runtime_error(file.string() + ": write failed");
  }
  fs::rename(tmp, file);
}

int analyze(const Options& o) {
  std::vector<Run> runs = read_manifest(o.manifest);
  load_runs(runs, o);
  add_crossing_points(runs, o);

  Json j;
  j.begin_object();
  j.field("tool", "caps_analyze").field("version", kVersion);
  write_options(j, o);
  write_runs(j, runs);
  write_differences(j, runs);
  write_fits(j, runs, o.fit);
  write_theory_curves(j, runs);
  j.end_object();
  write_file(o.out, j.str());

  std::size_t np = 0;
  for (const Run& r : runs) np += r.points.size();
  std::printf("caps_analyze: %zu runs, %zu points -> %s\n", runs.size(), np, o.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return analyze(parse_args(argc, argv));
  } catch (const BadInput& e) {
    std::fprintf(stderr, "caps_analyze: %s (usage: caps_analyze MANIFEST.tsv [--out FILE.json] "
                         "[--t-min T] [--window W] [--heights h1,h2,...] [--exclude-from-fits FIGURE]... [--fit-points steady|all] [--fit-min-heights N] "
                         "[--fit-min-span S] [--fit-min-lambdas N])\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "caps_analyze: %s\n", e.what());
    return 1;
  }
}
