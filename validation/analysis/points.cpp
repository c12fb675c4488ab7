#include "points.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace caps::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

std::string CaseParams::physics_key() const {
  const ParticleParams& p = c.particle;
  std::string k = p.type;
  if (p.type == "capsule") {
    k += " " + p.law;
    for (const LawParameter& lp : law_info(p.law).parameters)  // the law's own parameters
      k.append(" ").append(lp.name).append("=").append(fmt(p.law_parameters.at(std::string(lp.name))));
  }
  return k + " capillary=" + fmt(p.capillary) + " lambda=" + fmt(p.viscosity_ratio);
}

CaseParams case_params(const DiagnosticsSeries& d, const std::string& source) {
  auto text = [&](const char* key) {
    const auto it = d.attributes.find(key);
    return it == d.attributes.end() ? std::string() : it->second;
  };
  CaseParams p;
  p.solver = text("solver");
  p.version = text("version");
  p.c = case_from_attributes(d.attributes, source);
  return p;
}

bool crossing_point(const DiagnosticsSeries& d, double h, const CrossingOptions& o, Point& out) {
  const std::size_t n = d.samples();
  if (n < 2) return false;
  const auto& t = d.at("t");
  const auto& y = d.at("yc");
  std::size_t k = 0;
  while (k + 1 < n && t[k] < o.t_min) ++k;
  for (; k + 1 < n; ++k)
    if ((y[k] - h) * (y[k + 1] - h) <= 0.0 && y[k] != y[k + 1]) break;
  if (k + 1 >= n) return false;
  const double s = (h - y[k]) / (y[k + 1] - y[k]);
  const double tc = t[k] + s * (t[k + 1] - t[k]);
  const double slack = 1e-9 * o.window;  // sampling times carry rounding
  const double lo = tc - 0.5 * o.window - slack, hi = tc + 0.5 * o.window + slack;
  if (lo + 2 * slack < std::max(o.t_min, t.front()) || hi - 2 * slack > t.back()) return false;

  Point p;
  p.h = h;
  p.t = tc;
  p.source = "crossing";
  p.tank_treading_period = kNaN;
  const auto& vy = d.at("vy");
  const auto& vs = d.at("v_slip");
  const auto& D = d.at("D");
  const auto& phi = d.at("phi");
  const bool axes = d.series.count("L") && d.series.count("B") && d.series.count("W");
  double Lsum = 0, Bsum = 0, Wsum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (t[i] < lo || t[i] > hi) continue;
    p.v_lat += vy[i];
    p.v_slip += vs[i];
    p.D += D[i];
    p.phi += phi[i];
    p.S22_mem += d.S_mem[i](1, 1);
    p.S22_vrat += d.S_vrat[i](1, 1);
    p.S += d.S_mem[i] + d.S_vrat[i];
    if (axes) Lsum += d.at("L")[i], Bsum += d.at("B")[i], Wsum += d.at("W")[i];
    ++p.samples;
  }
  if (p.samples == 0) return false;
  const double m = 1.0 / p.samples;
  p.v_lat *= m;
  p.v_slip *= m;
  p.D *= m;
  p.phi *= m;
  p.S22_mem *= m;
  p.S22_vrat *= m;
  p.S *= m;
  if (axes) p.L = Lsum * m, p.B = Bsum * m, p.W = Wsum * m;
  out = p;
  return true;
}

std::vector<Point> quasi_steady_points(const DiagnosticsSeries& d, const std::filesystem::path& dir) {
  std::vector<Point> out;
  if (!d.quasi_steady) return out;
  // Final (yc, S22_vrat) of every per-height history.
  struct Height {
    double yc, t_end;
    Mat3 S_vrat;
    double L, B, W;
  };
  std::vector<Height> vrat;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const auto name = e.path().filename().string();
    if (!e.is_directory() || name.rfind("h_", 0) != 0) continue;
    const auto file = e.path() / "diagnostics.h5";
    if (!std::filesystem::exists(file)) continue;
    const DiagnosticsSeries hd = read_diagnostics(file);
    if (hd.samples() == 0) continue;
    vrat.push_back({hd.at("yc").back(), hd.at("t").back(), hd.S_vrat.back(), hd.at("L").back(),
                    hd.at("B").back(), hd.at("W").back()});
  }
  const QuasiSteadyTable& q = *d.quasi_steady;
  for (std::size_t i = 0; i < q.size(); ++i) {
    Point p;
    p.h = q.h[i];
    p.v_lat = q.v_lat[i];
    p.v_slip = q.v_slip[i];
    p.D = q.D[i];
    p.phi = q.phi[i];
    p.S22_mem = q.S_mem[i](1, 1);
    p.tank_treading_period = q.tank_treading_period[i];
    if (i < q.v_lat_isolated.size()) p.v_lat_isolated = q.v_lat_isolated[i];
    if (i < q.v_slip_isolated.size()) p.v_slip_isolated = q.v_slip_isolated[i];
    p.converged = q.converged[i] != 0 ? 1 : 0;
    p.samples = 1;
    p.source = "quasi-steady";
    double best = 0.05;  // the held height drifts by far less than this
    Mat3 S_vrat = Mat3::Zero();
    for (const Height& x : vrat)
      if (std::abs(x.yc - p.h) < best) {
        best = std::abs(x.yc - p.h);
        S_vrat = x.S_vrat, p.t = x.t_end, p.L = x.L, p.B = x.B, p.W = x.W;
      }
    p.S22_vrat = S_vrat(1, 1);
    p.S = q.S_mem[i] + S_vrat;
    out.push_back(p);
  }
  return out;
}

}  // namespace caps::analysis
