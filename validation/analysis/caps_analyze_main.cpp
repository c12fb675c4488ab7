// caps_analyze MANIFEST.tsv [--out FILE.json] [--t-min T] [--window W] [--heights h1,h2,...]
//              [--exclude-from-fits FIGURE]...
// Reads the runs a suite produced (validation/run_suite.py writes the manifest) and writes one
// JSON file with everything the validation report shows: each run's summary, decimated series
// and quasi-steady points with the §4 theory at each point, front-tracking vs boundary-element
// differences at matched (type, law, ε or Ca, λ, h), power-law fits in a/h, ε_cr of (4.18) and
// β of (4.19), and theory curves (4.5)–(4.7), (4.17), (4.18).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fit.hpp"
#include "io/diagnostics_read.hpp"
#include "json.hpp"
#include "points.hpp"
#include "theory/theory.hpp"
#include "version.hpp"

using namespace caps;
using namespace caps::analysis;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kEpsCrLow = 0.125, kEpsCrMid = 0.15, kEpsCrHigh = 0.175;  // the paper's range

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  fs::path manifest, out = "analysis.json";
  CrossingOptions crossing;
  std::vector<double> heights{1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0, 3.5};
  std::set<std::string> exclude;  // manifest figures kept out of the differences and the fits
};

struct Run {
  std::map<std::string, std::string> row;  // manifest columns
  fs::path dir, file;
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

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string item; std::getline(ss, item, '\t');) out.push_back(item);
  if (!line.empty() && line.back() == '\t') out.emplace_back();
  return out;
}

// Tab-separated, a header line naming the columns; id and dir are required, file is optional
// (default DIR/diagnostics.h5); relative paths are taken from the manifest's folder.
std::vector<Run> read_manifest(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw BadInput(file.string() + ": cannot open");
  std::vector<std::string> head;
  std::vector<Run> runs;
  int lineno = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    const auto cols = split_tabs(line);
    if (head.empty()) {
      head = cols;
      if (std::find(head.begin(), head.end(), "id") == head.end() ||
          std::find(head.begin(), head.end(), "dir") == head.end())
        throw BadInput(file.string() + ":1: header must name the columns id and dir");
      continue;
    }
    if (cols.size() != head.size())
      throw BadInput(file.string() + ":" + std::to_string(lineno) + ": " +
                     std::to_string(cols.size()) + " columns, header has " +
                     std::to_string(head.size()));
    Run r;
    for (std::size_t k = 0; k < cols.size(); ++k) r.row[head[k]] = cols[k];
    r.dir = r.row["dir"];
    if (r.dir.is_relative()) r.dir = file.parent_path() / r.dir;
    // Optional column "file": a diagnostics file other than DIR/diagnostics.h5.
    r.file = r.row.count("file") && !r.row["file"].empty() ? fs::path(r.row["file"])
                                                           : r.dir / "diagnostics.h5";
    if (r.file.is_relative()) r.file = file.parent_path() / r.file;
    runs.push_back(std::move(r));
  }
  if (head.empty()) throw BadInput(file.string() + ": empty manifest");
  return runs;
}

std::string resolution_of(const CaseParams& p) {
  std::string r = "mesh_level " + std::to_string(p.mesh_level) + " (" +
                  std::to_string(10 * (1 << (2 * p.mesh_level)) + 2) + " nodes)";
  if (p.front_tracking()) r = "grid " + p.cells + " on " + p.domain + ", " + r;
  return r;
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

// ---- output pieces -------------------------------------------------------------------------

void write_fit(Json& j, const FitResult& f, const std::vector<std::string>& names) {
  j.begin_object();
  for (std::size_t k = 0; k < names.size() && k < f.p.size(); ++k) {
    j.key(names[k]).begin_object();
    j.field("value", f.p[k]).field("std_error", f.std_error[k]).field("ci95", f.ci95[k]);
    j.end_object();
  }
  j.field("dof", f.dof).field("sigma", f.sigma).field("chi2", f.chi2);
  j.field("converged", f.converged).field("iterations", f.iterations).field("message", f.message);
  j.end_object();
}

// Theory at one point (the same formulas as caps_summary).
void write_point(Json& j, const Point& pt, const CaseParams& p) {
  const double h = pt.h, S22 = pt.S22_mem + pt.S22_vrat;
  auto safe = [](const std::function<double()>& f) {
    try {
      return f();
    } catch (const std::invalid_argument&) {
      return kNaN;
    }
  };
  j.begin_object();
  j.field("h", h).field("v_lat", pt.v_lat).field("v_slip", pt.v_slip).field("D", pt.D);
  j.field("phi", pt.phi).field("S22_mem", pt.S22_mem).field("S22_vrat", pt.S22_vrat);
  j.field("S22", S22).field("tank_treading_period", pt.tank_treading_period);
  j.field("converged", pt.converged).field("t", pt.t).field("samples", pt.samples);
  j.field("source", pt.source);
  const double vs = safe([&] { return theory::stresslet_lateral_velocity(S22, h); });
  j.field("v_stresslet", vs).field("v_lat_over_stresslet", pt.v_lat / vs);
  j.field("S22_a_over_h2", S22 / (h * h));
  if (p.type == "drop") {
    const double Ca = p.capillary, l = p.lambda;
    j.field("D_taylor", safe([&] { return theory::taylor_deformation(Ca, l); }));
    j.field("D_shapira_haber", safe([&] { return theory::shapira_haber_deformation(Ca, l, h); }));
    j.field("v_chan_leal", safe([&] { return theory::chan_leal_lateral_velocity(Ca, l, h); }));
    j.field("v_chan_leal_own_D",
            safe([&] { return theory::chan_leal_lateral_velocity_from_D(pt.D, l, h); }));
    j.field("v_slip_shapira_haber", safe([&] { return theory::shapira_haber_slip(l, h); }));
  } else {
    j.field("D_small_deformation",
            safe([&] { return theory::capsule_small_deformation(p.capillary, p.law, p.C, p.A); }));
    j.field("v_correlation_stokes",
            safe([&] { return theory::capsule_lateral_velocity(p.capillary, h, kEpsCrMid, 0.0); }));
    j.field("v_correlation_paper",
            safe([&] { return theory::capsule_lateral_velocity(p.capillary, h, kEpsCrMid); }));
  }
  j.end_object();
}

void write_summary(Json& j, const DiagnosticsSeries& d) {
  const std::size_t n = d.samples();
  j.begin_object().field("samples", n);
  if (n > 0) {
    const auto& t = d.at("t");
    const auto& vy = d.at("vy");
    const auto& yc = d.at("yc");
    std::size_t peak = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (vy[i] > vy[peak]) peak = i;
    j.field("t_end", t.back()).field("h_start", yc.front()).field("h_end", yc.back());
    j.field("v_lat_peak", vy[peak]).field("t_peak", t[peak]).field("h_peak", yc[peak]);
    j.key("final").begin_object();
    for (const char* s : {"xc", "yc", "vy", "v_slip", "D", "phi", "L", "B", "W"})
      if (d.series.count(s)) j.field(s, d.at(s).back());
    j.end_object();
    const auto& vol = d.at("volume");
    j.field("volume_drift", (vol.back() - vol.front()) / vol.front());
    // Mean V_slip / V_lat after the release transient (the paper: "almost twice").
    double sv = 0, sl = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (t[i] >= 10.0) sv += d.at("v_slip")[i], sl += vy[i];
    j.field("slip_over_lateral_after_t10", sl != 0 ? sv / sl : kNaN);
  }
  j.end_object();
}

// At most ~400 rows of the main series, for plotting.
void write_series(Json& j, const DiagnosticsSeries& d) {
  const std::size_t n = d.samples(), stride = std::max<std::size_t>(1, (n + 399) / 400);
  j.begin_object();
  for (const char* s : {"t", "xc", "yc", "vy", "v_slip", "D", "phi"}) {
    if (!d.series.count(s)) continue;
    std::vector<double> v;
    for (std::size_t i = 0; i < n; i += stride) v.push_back(d.at(s)[i]);
    j.field(s, v);
  }
  std::vector<double> s22;
  for (std::size_t i = 0; i < n; i += stride) s22.push_back(d.S_mem[i](1, 1) + d.S_vrat[i](1, 1));
  j.field("S22", s22);
  j.end_object();
}

int analyze(const Options& o) {
  std::vector<Run> runs = read_manifest(o.manifest);
  // 1. Read every run that has a diagnostics file.
  for (Run& r : runs) {
    const fs::path& file = r.file;
    if (!fs::exists(file)) {
      r.error = "no " + file.filename().string();
      const auto st = r.row.count("status") ? r.row["status"] : "";
      if (st == "ok") throw std::runtime_error(file.string() + ": missing for a run marked ok");
      continue;
    }
    try {
      r.d = read_diagnostics(file);
      if (r.d.quasi_steady) r.points = quasi_steady_points(r.d, r.dir);
    } catch (const std::runtime_error& e) {
      // A run that ended badly may have left a partial file: report it, keep going.
      if (r.row.count("status") && r.row["status"] == "ok") throw;
      r.error = e.what();
      continue;
    }
    r.p = case_params(r.d);
    r.resolution = resolution_of(r.p);
    r.has_data = true;
    r.pooled = !o.exclude.count(r.row.count("figure") ? r.row["figure"] : "");
  }
  // 2. Transient runs: window means at the default heights and at every quasi-steady height of
  //    a run with the same physics, so that the two methods meet at the same h.
  for (Run& r : runs) {
    if (!r.has_data || r.d.quasi_steady) continue;
    std::vector<double> targets;
    for (const Run& q : runs)
      if (q.has_data && q.d.quasi_steady && q.p.physics_key() == r.p.physics_key())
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

  Json j;
  j.begin_object();
  j.field("tool", "caps_analyze").field("version", kVersion);
  j.key("options").begin_object();
  j.field("manifest", o.manifest.string()).field("t_min", o.crossing.t_min);
  j.field("window", o.crossing.window).field("heights", o.heights);
  {
    std::string ex;
    for (const auto& f : o.exclude) ex += (ex.empty() ? "" : " ") + f;
    j.field("excluded_figures", ex);
  }
  j.field("stresslet_coefficient", theory::kStressletCoefficient);
  j.end_object();

  // 3. Runs.
  j.key("runs").begin_array();
  for (const Run& r : runs) {
    j.begin_object();
    for (const auto& [k, v] : r.row) j.field(k, v);
    j.field("has_data", r.has_data).field("error", r.error);
    if (r.has_data) {
      const CaseParams& p = r.p;
      j.key("params").begin_object();
      j.field("solver", p.solver).field("version", p.version).field("type", p.type);
      j.field("law", p.law).field("C", p.C).field("A", p.A).field("capillary", p.capillary);
      j.field("lambda", p.lambda).field("h0", p.h0).field("reynolds", p.reynolds);
      j.field("mesh_level", p.mesh_level).field("cells", p.cells).field("domain", p.domain);
      j.field("physics", p.physics_key()).field("resolution", r.resolution);
      j.field("group", r.group());
      j.end_object();
      j.key("summary");
      write_summary(j, r.d);
      j.key("series");
      write_series(j, r.d);
      j.key("points").begin_array();
      for (const Point& pt : r.points) write_point(j, pt, p);
      j.end_array();
    }
    j.end_object();
  }
  j.end_array();

  // 4. Front tracking vs boundary elements at matched physics and h.
  j.key("differences").begin_array();
  for (const Run& b : runs) {
    if (!b.has_data || !b.pooled || b.p.front_tracking()) continue;
    for (const Run& f : runs) {
      if (!f.has_data || !f.pooled || !f.p.front_tracking() ||
          f.p.physics_key() != b.p.physics_key())
        continue;
      for (const Point& pb : b.points)
        for (const Point& pf : f.points) {
          if (std::abs(pf.h - pb.h) > 1e-9) continue;
          auto rel = [](double ft, double bem) { return (ft - bem) / std::abs(bem); };
          j.begin_object();
          j.field("physics", b.p.physics_key()).field("h", pb.h);
          j.field("bem_run", b.row.at("id")).field("ft_run", f.row.at("id"));
          j.field("bem_resolution", b.resolution).field("ft_resolution", f.resolution);
          j.field("bem_converged", pb.converged);
          for (const auto& [name, vb, vf] :
               {std::tuple<const char*, double, double>{"D", pb.D, pf.D},
                {"phi", pb.phi, pf.phi},
                {"v_lat", pb.v_lat, pf.v_lat},
                {"v_slip", pb.v_slip, pf.v_slip},
                {"S22", pb.S22_mem + pb.S22_vrat, pf.S22_mem + pf.S22_vrat}}) {
            j.key(name).begin_object();
            j.field("bem", vb).field("ft", vf).field("ft_minus_bem", vf - vb);
            j.field("relative", rel(vf, vb)).end_object();
          }
          j.end_object();
        }
    }
  }
  j.end_array();

  // 5. Fits.
  std::map<std::string, std::vector<std::pair<const Run*, const Point*>>> groups;
  for (const Run& r : runs)
    if (r.pooled)
      for (const Point& pt : r.points) groups[r.group()].emplace_back(&r, &pt);

  j.key("fits").begin_object();
  // V_lat ∝ (a/h)^n and D ∝ (a/h)^m per group (one solver, physics and resolution).
  j.key("power_laws").begin_array();
  for (const auto& [g, pts] : groups) {
    for (const char* what : {"v_lat", "D"}) {
      std::vector<double> x, y;
      std::set<double> hs;
      for (const auto& [r, pt] : pts) {
        const double v = std::string(what) == "D" ? pt->D : pt->v_lat;
        if (!finite_positive(v)) continue;
        x.push_back(1.0 / pt->h);
        y.push_back(v);
        hs.insert(pt->h);
      }
      if (hs.size() < 3 || x.size() < 3) continue;
      const Run& r0 = *pts.front().first;
      const FitResult f = fit_power_law(x, y);
      j.begin_object().field("group", g).field("quantity", what);
      j.field("solver", r0.kind()).field("physics", r0.p.physics_key());
      j.field("type", r0.p.type).field("law", r0.p.law).field("capillary", r0.p.capillary);
      j.field("lambda", r0.p.lambda).field("resolution", r0.resolution);
      j.field("points", x.size()).field("h_min", *hs.begin()).field("h_max", *hs.rbegin());
      j.key("fit");
      write_fit(j, f, {"prefactor", "exponent"});
      j.end_object();
    }
  }
  j.end_array();

  // ε_cr of (4.18): NH capsules at λ = 1, per solver and resolution, all heights together and
  // per height; intercept 0 (Stokes) and fitted.
  std::map<std::string, std::vector<const Point*>> corr;
  std::map<std::string, std::vector<double>> corr_eps;
  for (const Run& r : runs)
    if (r.has_data && r.pooled && r.p.type == "capsule" && r.p.law == "neo-hookean" &&
        r.p.lambda == 1.0)
      for (const Point& pt : r.points)
        if (std::isfinite(pt.v_lat)) {
          const std::string key = r.kind() + " | " + r.resolution;
          corr[key].push_back(&pt);
          corr_eps[key].push_back(r.p.capillary);
        }
  j.key("critical_capillary").begin_array();
  for (const auto& [key, pts] : corr) {
    std::map<double, std::vector<std::size_t>> by_h;
    for (std::size_t i = 0; i < pts.size(); ++i) by_h[std::round(pts[i]->h * 1e6) / 1e6].push_back(i);
    std::vector<std::pair<std::string, std::vector<std::size_t>>> sets;
    std::vector<std::size_t> all(pts.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    sets.emplace_back("all", all);
    for (const auto& [h, idx] : by_h) {
      char b[32];
      std::snprintf(b, sizeof b, "%.4g", h);
      sets.emplace_back(b, idx);
    }
    for (const auto& [hname, idx] : sets) {
      std::vector<double> e, h, v;
      std::set<double> distinct;
      for (std::size_t i : idx) {
        e.push_back(corr_eps[key][i]);
        h.push_back(pts[i]->h);
        v.push_back(pts[i]->v_lat);
        distinct.insert(corr_eps[key][i]);
      }
      for (bool free_b : {false, true}) {
        if (distinct.size() < 3 || v.size() < (free_b ? 4u : 3u)) continue;
        const FitResult f = fit_critical_capillary(e, h, v, free_b, 0.0);
        j.begin_object().field("set", key).field("heights", hname).field("points", v.size());
        j.field("capillaries", std::vector<double>(distinct.begin(), distinct.end()));
        j.field("intercept_fitted", free_b);
        j.key("fit");
        write_fit(j, f, free_b ? std::vector<std::string>{"eps_cr", "intercept"}
                               : std::vector<std::string>{"eps_cr"});
        // (4.18) with the fitted parameters at the heights of the set, for plotting.
        j.key("curve").begin_object();
        std::vector<double> eg;
        for (double x = 0.01; x <= 0.8 + 1e-9; x += 0.01) eg.push_back(x);
        j.field("capillary", eg);
        for (double hh : std::set<double>(h.begin(), h.end())) {
          std::vector<double> c;
          for (double x : eg)
            c.push_back(f.converged ? theory::capsule_lateral_velocity(x, hh, f.p[0], free_b ? f.p[1] : 0.0) : kNaN);
          char hb[32];
          std::snprintf(hb, sizeof hb, "%.4g", hh);
          j.field(std::string("h=") + hb, c);
        }
        j.end_object();
        j.end_object();
      }
    }
  }
  j.end_array();

  // β of (4.19): same solver, resolution, type, law, capillary and h, several λ.
  std::map<std::string, std::vector<std::pair<double, double>>> beta_sets;
  std::map<std::string, std::pair<const Run*, double>> beta_info;
  for (const Run& r : runs)
    for (const Point& pt : r.points) {
      if (!r.pooled || !finite_positive(pt.v_lat)) continue;
      CaseParams q = r.p;
      q.lambda = 1.0;
      char b[32];
      std::snprintf(b, sizeof b, "%.4g", pt.h);
      const std::string key = r.kind() + " | " + q.physics_key() + " | h=" + b + " | " + r.resolution;
      beta_sets[key].emplace_back(r.p.lambda, pt.v_lat);
      beta_info[key] = {&r, pt.h};
    }
  j.key("viscosity_ratio").begin_array();
  for (const auto& [key, lv] : beta_sets) {
    std::set<double> ls;
    std::vector<double> l, v;
    for (const auto& [a, b] : lv) l.push_back(a), v.push_back(b), ls.insert(a);
    if (ls.size() < 3) continue;
    const Run& r0 = *beta_info[key].first;
    const FitResult f = fit_viscosity_ratio(l, v);
    j.begin_object().field("set", key).field("solver", r0.kind()).field("type", r0.p.type);
    j.field("law", r0.p.law).field("capillary", r0.p.capillary).field("h", beta_info[key].second);
    j.field("resolution", r0.resolution).field("lambda", l).field("v_lat", v);
    j.key("fit");
    write_fit(j, f, {"v_lat_lambda1", "beta"});
    std::vector<double> lg, vg;  // (4.19) with the fitted V₁ and β
    for (double x = 0.1; x <= *ls.rbegin() + 1e-9; x += 0.05) {
      lg.push_back(x);
      vg.push_back(theory::viscosity_ratio_correction(f.p[0], f.p[1], x));
    }
    j.key("curve").begin_object().field("lambda", lg).field("v_lat", vg).end_object();
    j.end_object();
  }
  j.end_array();
  j.end_object();  // fits

  // 6. Theory curves.
  j.key("theory").begin_object();
  std::vector<double> hg;
  for (double h = 1.2; h <= 4.0 + 1e-9; h += 0.05) hg.push_back(h);
  j.field("h", hg);
  j.key("vs_h").begin_array();
  std::set<std::string> seen;
  for (const Run& r : runs) {
    if (!r.has_data || !seen.insert(r.p.physics_key()).second) continue;
    const CaseParams& p = r.p;
    auto curve = [&](const std::function<double(double)>& f) {
      std::vector<double> v;
      for (double h : hg) v.push_back(f(h));
      return v;
    };
    j.begin_object().field("physics", p.physics_key()).field("type", p.type).field("law", p.law);
    j.field("capillary", p.capillary).field("lambda", p.lambda);
    if (p.type == "drop") {
      j.field("D_shapira_haber",
              curve([&](double h) { return theory::shapira_haber_deformation(p.capillary, p.lambda, h); }));
      j.field("v_chan_leal",
              curve([&](double h) { return theory::chan_leal_lateral_velocity(p.capillary, p.lambda, h); }));
    } else {
      for (const auto& [name, ec] : {std::pair<const char*, double>{"v_correlation_0.125", kEpsCrLow},
                                     {"v_correlation_0.15", kEpsCrMid},
                                     {"v_correlation_0.175", kEpsCrHigh}})
        j.field(name, curve([&](double h) {
                  return theory::capsule_lateral_velocity(p.capillary, h, ec, 0.0);
                }));
    }
    j.field("v_slip_shapira_haber",
            curve([&](double h) { return theory::shapira_haber_slip(p.lambda, h); }));
    j.end_object();
  }
  j.end_array();
  std::vector<double> eg;
  for (double e = 0.01; e <= 0.8 + 1e-9; e += 0.01) eg.push_back(e);
  j.key("vs_capillary").begin_object().field("capillary", eg);
  for (double h : {1.5, 2.0, 3.0}) {
    char b[16];
    std::snprintf(b, sizeof b, "%.2g", h);
    j.key(std::string("h=") + b).begin_object();
    auto curve = [&](const std::function<double(double)>& f) {
      std::vector<double> v;
      for (double e : eg) v.push_back(f(e));
      return v;
    };
    j.field("drop_D_shapira_haber", curve([&](double e) { return theory::shapira_haber_deformation(e, 1.0, h); }));
    j.field("drop_v_chan_leal", curve([&](double e) { return theory::chan_leal_lateral_velocity(e, 1.0, h); }));
    j.field("capsule_D_small_deformation",
            curve([&](double e) { return theory::capsule_small_deformation(e, "neo-hookean"); }));
    for (const auto& [name, ec] : {std::pair<const char*, double>{"capsule_v_correlation_0.125", kEpsCrLow},
                                   {"capsule_v_correlation_0.15", kEpsCrMid},
                                   {"capsule_v_correlation_0.175", kEpsCrHigh}})
      j.field(name, curve([&](double e) { return theory::capsule_lateral_velocity(e, h, ec, 0.0); }));
    j.field("drop_v_slip_shapira_haber", theory::shapira_haber_slip(1.0, h));
    j.end_object();
  }
  j.end_object();
  j.end_object();  // theory
  j.end_object();

  const fs::path tmp = o.out.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error(o.out.string() + ": cannot write");
    out << j.str() << "\n";
    if (!out) throw std::runtime_error(o.out.string() + ": write failed");
  }
  fs::rename(tmp, o.out);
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
                         "[--t-min T] [--window W] [--heights h1,h2,...] [--exclude-from-fits FIGURE]...)\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "caps_analyze: %s\n", e.what());
    return 1;
  }
}
