// "runs": what caps_analyze reports per run.
#include <algorithm>
#include <limits>

#include "finite_size.hpp"
#include "sections.hpp"
#include "theory/point_theory.hpp"
#include "theory/theory.hpp"

namespace caps::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void write_params(Json& j, const Run& r) {
  const CaseParams& p = r.p;
  const ParticleParams& q = p.c.particle;
  j.key("params").begin_object();
  j.field("solver", p.solver).field("version", p.version).field("type", q.type);
  j.field("law", q.law);
  for (const LawParameter& lp : all_law_parameters())
    j.field(std::string(lp.name), q.law_parameters.at(std::string(lp.name)));
  j.field("law_label", q.type == "drop" ? std::string("drop") : law_label(q.law, q.law_parameters));
  j.field("capillary", q.capillary);
  j.field("lambda", q.viscosity_ratio).field("h0", q.h0).field("reynolds", p.c.flow.reynolds);
  j.field("wall", p.c.flow.wall).field("mode", p.c.run.mode).field("turns", p.c.run.turns);
  j.field("mesh_level", q.mesh_level).field("cells", case_text(p.c, "fronttrack.cells"));
  j.field("domain", case_text(p.c, "fronttrack.domain"));
  j.field("physics", p.physics_key()).field("resolution", r.resolution);
  j.field("group", r.group());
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

// One point with the theory at its height (theory::point_theory, as caps_summary prints it).
void write_point(Json& j, const Point& pt, const ParticleParams& p) {
  const double h = pt.h, S22 = pt.S22_mem + pt.S22_vrat;
  const theory::PointTheory th = theory::point_theory(p, h, pt.D, S22);
  j.begin_object();
  j.field("h", h).field("v_lat", pt.v_lat).field("v_slip", pt.v_slip).field("D", pt.D);
  j.field("phi", pt.phi).field("S22_mem", pt.S22_mem).field("S22_vrat", pt.S22_vrat);
  j.field("S22", S22).field("tank_treading_period", pt.tank_treading_period);
  j.field("v_lat_isolated", pt.v_lat_isolated).field("v_slip_isolated", pt.v_slip_isolated);
  j.field("converged", pt.converged).field("t", pt.t).field("samples", pt.samples);
  j.field("source", pt.source);
  j.field("v_stresslet", th.v_stresslet).field("v_lat_over_stresslet", pt.v_lat / th.v_stresslet);
  j.field("S22_a_over_h2", S22 / (h * h));
  j.field("L", pt.L).field("B", pt.B).field("W", pt.W);
  // (4.17) at finite size: the image flow averaged over the equivalent ellipsoid (finite_size.hpp).
  const FiniteSizeDrift fs = image_drift_over_volume(pt.S, h, pt.L, pt.B, pt.W, pt.phi);
  j.field("v_image_centre", fs.centre).field("v_image_volume", fs.volume);
  if (p.type == "drop") {
    j.field("D_taylor", th.D_taylor).field("D_shapira_haber", th.D_shapira_haber);
    j.field("v_chan_leal", th.v_chan_leal).field("v_chan_leal_own_D", th.v_chan_leal_own_D);
    j.field("v_slip_shapira_haber", th.v_slip_shapira_haber);
  } else {
    j.field("D_small_deformation", th.D_small_deformation);
    j.field("v_correlation_stokes", th.v_correlation_stokes);
    j.field("v_correlation_paper", th.v_correlation_paper);
    // (4.18) at the lower limit ε_cr = 0.125, the a-priori choice of the paper's §4.5.
    j.field("v_correlation_lower", theory::capsule_lateral_velocity(p.capillary, h, 0.125));
  }
  j.end_object();
}

}  // namespace

void write_runs(Json& j, const std::vector<Run>& runs) {
  j.key("runs").begin_array();
  for (const Run& r : runs) {
    j.begin_object();
    for (const auto& [k, v] : r.row) j.field(k, v);
    j.field("has_data", r.has_data).field("error", r.error);
    if (r.has_data) {
      write_params(j, r);
      j.key("summary");
      write_summary(j, r.d);
      j.key("series");
      write_series(j, r.d);
      j.key("points").begin_array();
      for (const Point& pt : r.points) write_point(j, pt, r.p.c.particle);
      j.end_array();
    }
    j.end_object();
  }
  j.end_array();
}

}  // namespace caps::analysis
