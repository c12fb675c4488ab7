#include "io/case_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace caps {

namespace {

std::string num(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
std::string count(double v) {  // a derived number, to 3 digits
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

struct Checker {
  std::optional<CaseIssue> issue;

  void fail(const std::string& key, const std::string& reason,
            std::vector<std::string> related = {}) {
    if (!issue) issue = CaseIssue{key, reason, std::move(related)};
  }
  // lo ≤ |v| ≤ hi (lo = 0: only the upper bound), in units of `unit` named by unit_name.
  void window(const std::string& key, double v, double lo, double hi, double unit = 1.0,
              const std::string& unit_name = "", std::vector<std::string> related = {}) {
    const double m = std::abs(v) / unit;
    if (m <= hi && m >= lo) return;
    const std::string u = unit_name.empty() ? "" : " " + unit_name;
    fail(key, (lo > 0 ? "must be within " + count(lo) + u + " and " + count(hi) + u
                      : "must be at most " + count(hi) + u + " in magnitude") +
                  " (got " + num(v) + "); values this far from the case's scale are input errors",
         std::move(related));
  }
  void at_most(const std::string& key, double v, double hi, const std::string& why) {
    if (!(v <= hi)) fail(key, "must be <= " + num(hi) + " (got " + num(v) + "): " + why);
  }
};

}  // namespace

std::optional<CaseIssue> find_bound_violation(const Case& c) {
  Checker k;
  const double W = kScaleWindow, a = c.particle.radius;
  const auto& p = c.particle;
  k.window("particle.radius", a, 1 / W, W);
  k.window("flow.shear_rate", c.flow.shear_rate, 1 / W, W);
  k.window("particle.capillary", p.capillary, 1 / W, W);
  k.window("particle.viscosity_ratio", p.viscosity_ratio, 1 / W, W);
  // Unbounded law parameters (laws/registry.cpp): an open lower bound gets the scale window.
  for (const LawParameter& lp : all_law_parameters())
    if (lp.hi == kNoBound)
      k.window("particle." + std::string(lp.name), p.law_parameters.at(std::string(lp.name)),
               lp.lo_open ? 1 / W : lp.lo, W);
  k.window("flow.reynolds", c.flow.reynolds, 0, W);
  // Positions and boxes in units of the radius.
  const std::vector<std::string> rel{"particle.radius"};
  k.window("particle.h0", p.h0, 0, W, a, "radii", rel);
  // x0, z0 = nan is "the centre" (resolve_start); only numbers have a scale.
  if (!std::isnan(p.x0)) k.window("particle.x0", p.x0, 0, W, a, "radii", rel);
  if (!std::isnan(p.z0)) k.window("particle.z0", p.z0, 0, W, a, "radii", rel);
  for (double L : c.fronttrack.domain) k.window("fronttrack.domain", L, 1 / W, W, a, "radii", rel);
  for (double h : c.run.heights) k.window("run.heights", h, 0, W, a, "radii", rel);
  // Run length and output counts.
  const double strain = c.flow.shear_rate * c.run.t_end;
  if (!(strain <= kMaxShearTimes))
    k.fail("run.t_end",
           "must be at most " + count(kMaxShearTimes) + " shear times (got γ̇ t_end = " +
               count(strain) + ")",
           {"flow.shear_rate"});
  const double samples = c.run.t_end / c.run.output_interval;
  if (!(samples <= kMaxSamples))
    k.fail("run.output_interval",
           "gives t_end/output_interval = " + count(samples) + " samples, more than " +
               count(kMaxSamples) + "; raise it or shorten run.t_end",
           {"run.t_end"});
  if (c.run.snapshot_interval > 0) {
    const double snaps = c.run.t_end / c.run.snapshot_interval;
    if (!(snaps <= kMaxSnapshots))
      k.fail("run.snapshot_interval",
             "gives t_end/snapshot_interval = " + count(snaps) + " snapshots, more than " +
                 count(kMaxSnapshots) + "; raise it, set 0 for none, or shorten run.t_end",
             {"run.t_end"});
  }
  // Factors of the automatic front-tracking step: above 1 it exceeds the stability limit.
  k.at_most("fronttrack.cfl", c.fronttrack.cfl, 1.0,
            "above 1 the fastest fluid crosses more than a cell per step");
  k.at_most("fronttrack.safety", c.fronttrack.safety, 1.0,
            "above 1 the automatic step exceeds the measured membrane stability limit");
  k.at_most("fronttrack.viscous_tolerance", c.fronttrack.viscous_tolerance, kMaxViscousTolerance,
            "the viscous solve would stop before it converged");
  k.at_most("bem.tolerance", c.bem.tolerance, 1e-2,
            "a step error of a hundredth of the radius is no longer a solution");
  k.at_most("run.tolerance", c.run.tolerance, kMaxSteadyTolerance,
            "a height would count as steady while it still changes");
  if (c.run.threads > kMaxThreads)
    k.fail("run.threads", "must be <= " + std::to_string(kMaxThreads) + " (got " +
                              std::to_string(c.run.threads) + ")");
  return k.issue;
}

}  // namespace caps
