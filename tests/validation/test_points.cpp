// Quasi-steady points from a transient series (validation/analysis/points.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "io/diagnostics_h5.hpp"
#include "points.hpp"

using namespace caps;
using namespace caps::analysis;

namespace {

// yc = 1.2 + 0.05 t; every velocity carries an oscillation of period 2.5 on top of its mean.
DiagnosticsSeries rising(double t_end = 40.0, double dt = 0.05) {
  DiagnosticsSeries d;
  const double w = 2 * std::numbers::pi / 2.5;
  for (int k = 0; k * dt <= t_end + 1e-9; ++k) {
    const double t = k * dt;
    d.series["t"].push_back(t);
    d.series["yc"].push_back(1.2 + 0.05 * t);
    d.series["vy"].push_back(0.05 + 0.01 * std::sin(w * t));
    d.series["v_slip"].push_back(0.1 + 0.02 * std::cos(w * t));
    d.series["D"].push_back(0.5);
    d.series["phi"].push_back(0.3);
    Mat3 s = Mat3::Zero();
    s(1, 1) = -2.0;
    d.S_mem.push_back(s);
    d.S_vrat.push_back(Mat3::Zero());
  }
  return d;
}

}  // namespace

TEST(CrossingPoint, WindowMeanRemovesThePatternOscillation) {
  const DiagnosticsSeries d = rising();
  Point p;
  ASSERT_TRUE(crossing_point(d, 2.0, {}, p));
  EXPECT_NEAR(p.t, 16.0, 1e-9);  // 1.2 + 0.05 · 16 = 2
  EXPECT_DOUBLE_EQ(p.h, 2.0);
  // One full period of samples (51 with both ends): the mean is off by at most one sample's
  // share of the amplitude, 0.01/51.
  EXPECT_NEAR(p.v_lat, 0.05, 0.01 / 40);
  EXPECT_NEAR(p.v_slip, 0.1, 0.02 / 40);
  EXPECT_DOUBLE_EQ(p.S22_mem, -2.0);
  EXPECT_EQ(p.samples, 51);
  EXPECT_EQ(p.source, "crossing");
}

TEST(CrossingPoint, SkipsTheTransientAndTheEnds) {
  const DiagnosticsSeries d = rising();
  Point p;
  EXPECT_FALSE(crossing_point(d, 1.3, {}, p));   // crossed at t = 2 < t_min = 5
  EXPECT_FALSE(crossing_point(d, 3.15, {}, p));  // crossed at t = 39: window runs past t_end
  EXPECT_FALSE(crossing_point(d, 5.0, {}, p));   // never reached
  EXPECT_TRUE(crossing_point(d, 1.3, {.t_min = 0.0, .window = 2.5}, p));
}

// A quasi-steady run as bemcapsule writes it: the table in DIR/diagnostics.h5 and each height's
// history in DIR/h_<h>/, where the viscosity-ratio stresslet S22_vrat comes from.
TEST(QuasiSteadyPoints, TableRowsWithTheirHeightsViscousStresslet) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(testing::TempDir()) / "caps_qs_points";
  fs::remove_all(dir);
  Case c;
  c.particle.viscosity_ratio = 3.0;
  c.particle.capillary = 0.1;
  const double heights[] = {1.5, 2.0}, vrat[] = {0.7, 1.1};
  std::vector<QuasiSteadyRow> rows;
  for (int k = 0; k < 2; ++k) {
    DiagnosticsWriter hw(dir / (k == 0 ? "h_1.5" : "h_2"), c, "bemcapsule");
    DiagnosticsSample s;
    s.yc = heights[k] + 1e-4;  // the held centre drifts a little
    s.S_vrat(1, 1) = vrat[k];
    hw.append(s);
    QuasiSteadyRow r;
    r.h = s.yc;
    r.v_lat = 0.03 / (k + 1);
    r.converged = k == 0;
    r.S_mem(1, 1) = -3.0 - k;
    r.tank_treading_period = std::nan("");
    rows.push_back(r);
  }
  {
    DiagnosticsWriter w(dir, c, "bemcapsule quasi-steady");
    w.write_quasi_steady(rows);
  }
  const DiagnosticsSeries d = read_diagnostics(dir / "diagnostics.h5");
  const CaseParams p = case_params(d, "diagnostics.h5");
  EXPECT_EQ(p.c.particle.viscosity_ratio, 3.0);
  EXPECT_EQ(p.solver, "bemcapsule quasi-steady");
  EXPECT_EQ(p.physics_key(), "capsule neo-hookean capillary=0.1 lambda=3");
  const auto pts = quasi_steady_points(d, dir);
  ASSERT_EQ(pts.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_DOUBLE_EQ(pts[k].S22_vrat, vrat[k]);
    EXPECT_DOUBLE_EQ(pts[k].S22_mem, -3.0 - k);
    EXPECT_EQ(pts[k].converged, k == 0 ? 1 : 0);
    EXPECT_EQ(pts[k].source, "quasi-steady");
  }
}

TEST(CaseParams, HeldFrontTrackingIsFrontTracking) {
  // ftcapsule writes "ftcapsule quasi-steady" for held heights: still the front tracking.
  CaseParams p;
  for (const char* s : {"ftcapsule", "ftcapsule quasi-steady"}) {
    p.solver = s;
    EXPECT_TRUE(p.front_tracking()) << s;
  }
  for (const char* s : {"bemcapsule", "bemcapsule quasi-steady"}) {
    p.solver = s;
    EXPECT_FALSE(p.front_tracking()) << s;
  }
}
