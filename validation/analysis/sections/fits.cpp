// "fits": GSL least squares (fit.hpp) over the pooled steady held points (converged = 1; release
// crossings, unsteady rows and failed runs are left out): V_lat, V_slip ∝ (a/h)ⁿ, D ∝ (a/h)ᵐ and
// D − D∞ ∝ (a/h)ᵐ with D∞ from the unbounded run of the same physics, each from at least
// FitRules::min_heights heights spanning a factor min_span in h; ε_cr of (4.18); β of (4.19) from
// at least min_lambdas viscosity ratios (runs.hpp). The velocities are front tracking's
// box-corrected v_lat_isolated, v_slip_isolated where the rows have them.
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "fit.hpp"
#include "sections.hpp"
#include "theory/theory.hpp"

namespace caps::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

FitRules rules_;  // set by write_fits for the one analysis of a process

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

// A point a fit may use: a held row that met the steadiness test, of a run that ended ok.
bool steady(const Run& r, const Point& pt) {
  const auto st = r.row.find("status");
  if (!rules_.steady_only) return true;
  return pt.converged == 1 && (st == r.row.end() || st->second == "ok");
}

// The velocities a fit takes: front tracking's box-corrected ones where the row has them.
double lateral(const Point& pt) { return std::isfinite(pt.v_lat_isolated) ? pt.v_lat_isolated : pt.v_lat; }
double slip(const Point& pt) { return std::isfinite(pt.v_slip_isolated) ? pt.v_slip_isolated : pt.v_slip; }

bool spans(const std::set<double>& hs) {
  return hs.size() >= rules_.min_heights && *hs.rbegin() >= rules_.min_span * *hs.begin() - 1e-9;
}

// D∞: the steady point of the unbounded run (flow.wall = false) with the same solver, physics
// and resolution; NaN when there is none.
double unbounded_D(const std::vector<Run>& runs, const Run& like) {
  for (const Run& u : runs)
    if (u.has_data && !u.p.c.flow.wall && u.kind() == like.kind() &&
        u.p.physics_key() == like.p.physics_key() && u.resolution == like.resolution)
      for (const Point& pt : u.points)
        if (pt.converged == 1 || !rules_.steady_only) return pt.D;
  return kNaN;
}

std::string g4(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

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

// V_lat, V_slip, D, D − D∞ = c(a/h)ⁿ per group (one solver, physics and resolution), where the
// group's steady points span enough heights.
void write_power_laws(Json& j, const std::vector<Run>& runs) {
  std::map<std::string, std::vector<std::pair<const Run*, const Point*>>> groups;
  for (const Run& r : runs)
    if (r.pooled)
      for (const Point& pt : r.points)
        if (steady(r, pt)) groups[r.group()].emplace_back(&r, &pt);
  j.key("power_laws").begin_array();
  for (const auto& [g, pts] : groups) {
    const double D_inf = unbounded_D(runs, *pts.front().first);
    for (const std::string what : {"v_lat", "v_slip", "D", "D_minus_D_inf"}) {
      std::vector<double> x, y;
      std::set<double> hs;
      for (const auto& [r, pt] : pts) {
        const double v = what == "D" ? pt->D : what == "v_slip" ? slip(*pt)
                         : what == "D_minus_D_inf" ? pt->D - D_inf : lateral(*pt);
        if (!finite_positive(v)) continue;
        x.push_back(1.0 / pt->h);
        y.push_back(v);
        hs.insert(pt->h);
      }
      if (!spans(hs)) continue;
      const Run& r0 = *pts.front().first;
      const ParticleParams& q = r0.p.c.particle;
      const FitResult f = fit_power_law(x, y);
      j.begin_object().field("group", g).field("quantity", what);
      j.field("solver", r0.kind()).field("physics", r0.p.physics_key());
      j.field("type", q.type).field("law", q.law).field("capillary", q.capillary);
      j.field("lambda", q.viscosity_ratio).field("resolution", r0.resolution);
      j.field("points", x.size()).field("h_min", *hs.begin()).field("h_max", *hs.rbegin());
      j.field("h", std::vector<double>(hs.begin(), hs.end())).field("x", x).field("y", y);
      if (what == "D_minus_D_inf") j.field("D_inf", D_inf);
      bool corrected = false;
      for (const auto& [r, pt] : pts) corrected = corrected || std::isfinite(pt->v_lat_isolated);
      j.field("box_corrected", r0.kind() == "ft" && corrected && (what == "v_lat" || what == "v_slip"));
      j.key("fit");
      write_fit(j, f, {"prefactor", "exponent"});
      j.end_object();
    }
  }
  j.end_array();
}

// ε_cr of (4.18): NH capsules at λ = 1, per solver and resolution, all heights together and per
// height; intercept 0 (Stokes) and fitted. Each fit with its curve at the set's heights.
void write_critical_capillary(Json& j, const std::vector<Run>& runs) {
  std::map<std::string, std::vector<const Point*>> corr;
  std::map<std::string, std::vector<double>> corr_eps;
  for (const Run& r : runs) {
    const ParticleParams& q = r.p.c.particle;
    if (r.has_data && r.pooled && q.type == "capsule" && q.law == "neo-hookean" &&
        q.viscosity_ratio == 1.0)
      for (const Point& pt : r.points)
        if (std::isfinite(lateral(pt)) && steady(r, pt)) {
          const std::string key = r.kind() + " | " + r.resolution;
          corr[key].push_back(&pt);
          corr_eps[key].push_back(q.capillary);
        }
  }
  j.key("critical_capillary").begin_array();
  for (const auto& [key, pts] : corr) {
    std::map<double, std::vector<std::size_t>> by_h;
    for (std::size_t i = 0; i < pts.size(); ++i) by_h[std::round(pts[i]->h * 1e6) / 1e6].push_back(i);
    std::vector<std::pair<std::string, std::vector<std::size_t>>> sets;
    std::vector<std::size_t> all(pts.size());
    std::set<double> all_h;
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i, all_h.insert(std::round(pts[i]->h * 1e6) / 1e6);
    if (spans(all_h)) sets.emplace_back("all", all);
    for (const auto& [h, idx] : by_h) sets.emplace_back(g4(h), idx);
    for (const auto& [hname, idx] : sets) {
      std::vector<double> e, h, v;
      std::set<double> distinct;
      for (std::size_t i : idx) {
        e.push_back(corr_eps.at(key)[i]);
        h.push_back(pts[i]->h);
        v.push_back(lateral(*pts[i]));
        distinct.insert(corr_eps.at(key)[i]);
      }
      // A height's own fit needs points on both sides of ε_cr: at least 5 capillary numbers.
      const std::size_t need = hname == "all" ? 3u : 5u;
      for (bool free_b : {false, true}) {
        if (distinct.size() < need || v.size() < (free_b ? 4u : 3u)) continue;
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
            c.push_back(f.converged ? theory::capsule_lateral_velocity(x, hh, f.p[0], free_b ? f.p[1] : 0.0)
                                    : kNaN);
          j.field("h=" + g4(hh), c);
        }
        j.end_object();
        j.end_object();
      }
    }
  }
  j.end_array();
}

// β of (4.19): same solver, resolution, type, law, capillary and h, steady points at at least
// min_lambdas values of λ.
void write_viscosity_ratio(Json& j, const std::vector<Run>& runs) {
  std::map<std::string, std::vector<std::pair<double, double>>> beta_sets;
  std::map<std::string, std::pair<const Run*, double>> beta_info;
  for (const Run& r : runs)
    for (const Point& pt : r.points) {
      if (!r.pooled || !finite_positive(lateral(pt)) || !steady(r, pt)) continue;
      CaseParams q = r.p;
      q.c.particle.viscosity_ratio = 1.0;
      const std::string key =
          r.kind() + " | " + q.physics_key() + " | h=" + g4(pt.h) + " | " + r.resolution;
      beta_sets[key].emplace_back(r.p.c.particle.viscosity_ratio, lateral(pt));
      beta_info[key] = {&r, pt.h};
    }
  j.key("viscosity_ratio").begin_array();
  for (const auto& [key, lv] : beta_sets) {
    std::set<double> ls;
    std::vector<double> l, v;
    for (const auto& [a, b] : lv) l.push_back(a), v.push_back(b), ls.insert(a);
    if (ls.size() < rules_.min_lambdas) continue;
    const Run& r0 = *beta_info[key].first;
    const ParticleParams& q = r0.p.c.particle;
    const FitResult f = fit_viscosity_ratio(l, v);
    j.begin_object().field("set", key).field("solver", r0.kind()).field("type", q.type);
    j.field("law", q.law).field("capillary", q.capillary).field("h", beta_info[key].second);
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
}

}  // namespace

void write_fits(Json& j, const std::vector<Run>& runs, const FitRules& rules) {
  rules_ = rules;
  j.key("fits").begin_object();
  write_power_laws(j, runs);
  write_critical_capillary(j, runs);
  write_viscosity_ratio(j, runs);
  j.end_object();
}

}  // namespace caps::analysis
