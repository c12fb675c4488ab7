// Held heights (run.mode = "quasi-steady") in the front-tracking solver: one case file drives
// both solvers; the hold keeps the centroid at h; the /quasi_steady table has the BEM's layout;
// the held shape agrees with the boundary-element solver's at the same height.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/case_file.hpp"
#include "io/diagnostics_read.hpp"
#include "run.hpp"
#include "theory/box_correction.hpp"
#include "../../bem/run.hpp"

using namespace caps;

namespace {
const char* kCase = R"(
[particle]
capillary = 0.3
mesh_level = 2
[flow]
reynolds = 0.05
[fronttrack]
domain = [8.0, 6.0, 4.0]
cells = [32, 24, 16]
[run]
mode = "quasi-steady"
heights = [1.75]
tolerance = 0.01
t_end = 4.0
output_interval = 0.1
snapshot_interval = 0.0
)";
}  // namespace

TEST(FrontQuasiSteady, HoldsTheHeightAndMatchesTheBoundaryElementShape) {
  const Case c = parse_case(kCase, "held");
  const auto dir = std::filesystem::temp_directory_path() / "caps_ft_held";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(ft::run(c, {dir / "ft", true, false, 1e9}), 0);
  bem::run_quasi_steady(c, {dir / "bem", true});

  const auto ft_all = read_diagnostics(dir / "ft" / "diagnostics.h5");
  const auto bem_all = read_diagnostics(dir / "bem" / "diagnostics.h5");
  ASSERT_TRUE(ft_all.quasi_steady && bem_all.quasi_steady);
  ASSERT_EQ(ft_all.quasi_steady->size(), 1u);
  EXPECT_EQ(ft_all.attributes.at("solver"), "ftcapsule quasi-steady");

  // The hold: y_c stays at h within 1e-4 a over the whole history (the residual drift is the
  // difference between the volume-flux centroid velocity and the discrete centroid's motion).
  const auto hist = read_diagnostics(dir / "ft" / "h_1.75" / "diagnostics.h5");
  ASSERT_GT(hist.samples(), 30u);
  for (double y : hist.at("yc")) EXPECT_NEAR(y, 1.75, 1e-4);
  // The table's row is the history's last sample.
  const auto& q = *ft_all.quasi_steady;
  EXPECT_EQ(q.v_lat[0], hist.at("vy").back());
  EXPECT_EQ(q.D[0], hist.at("D").back());

  // Physics: the capsule migrates away from the wall and lags the shear in both solvers; the
  // held D of the FT (Δ = a/4) agrees with the BEM's at the same height and time within 15%
  // (the FT's measured grid error of D: −3…−10% at ε = 0.6, +7…+12% at ε ≤ 0.1 on Δ = a/9.6,
  // and +3% at Δ = a/4 at t = 0.5 in FrontSolver.ShortTransientAgreesWithBoundaryElements).
  const auto& b = *bem_all.quasi_steady;
  std::printf("held h = 1.75, t = 4: FT D = %.4f V_lat = %.5f V_slip = %.5f; BEM D = %.4f V_lat = %.5f "
              "V_slip = %.5f\n", q.D[0], q.v_lat[0], q.v_slip[0], b.D[0], b.v_lat[0], b.v_slip[0]);
  EXPECT_GT(q.v_lat[0], 0.0);
  EXPECT_GT(b.v_lat[0], 0.0);
  EXPECT_GT(q.v_slip[0], 0.0);
  EXPECT_NEAR(q.D[0], b.D[0], 0.15 * b.D[0]);
  // The isolated columns: the BEM's are its own values; the FT's remove the box's share, which
  // raises V_slip (theory/box_correction.hpp: the images make the capsule lag).
  EXPECT_EQ(b.v_lat_isolated[0], b.v_lat[0]);
  EXPECT_EQ(b.v_slip_isolated[0], b.v_slip[0]);
  const auto bc = theory::box_correction(q.S_mem[0] + q.S_vrat[0], q.h[0], {8.0, 6.0, 4.0});
  EXPECT_NEAR(q.v_slip_isolated[0], q.v_slip[0] - bc.dV_slip, 1e-12);
  EXPECT_NEAR(q.v_lat_isolated[0], q.v_lat[0] - bc.dV_lat, 1e-12);
  EXPECT_GT(bc.dV_slip, 0.0);
  std::printf("box correction: dV_slip = %.5f, dV_lat = %.5f\n", bc.dV_slip, bc.dV_lat);
  std::filesystem::remove_all(dir);
}

TEST(FrontQuasiSteady, BoxChangeOfTheSlipIsThePredictedOne) {
  // Fixed physics, not earlier output: the same held capsule in two boxes that differ only in
  // L_z (4a and 8a, the same Δ = a/4 and grid phase). The change of V_slip between them is what
  // the images and the top wall of each box add, predicted from each run's own stresslet by
  // the point-stresslet lattice sum and the momentum balance (theory/box_correction.hpp). At
  // Re = 0.005 the box's mean flow follows the stresslet within Re L_y² ≈ 0.2 γ̇⁻¹, so the
  // prediction holds at every instant of the transient, and the runs are compared at t = 3.
  // Tolerance, fixed from what the model neglects: the issue's 20 % plus the capsules' higher
  // multipoles, relative order (a/L_z)² ≈ 6 % at L_z = 4a: 26 %. (At Δ = a/6.4, 2562 nodes,
  // validation/results/ft_box: within 0.3–2.6 % at Re = 0.005, 0.5–8 % at Re = 0.05.) A wrong
  // sign or a missing Couette term fails it (checked below).
  const double Lz[2] = {4.0, 8.0};
  const int nz[2] = {16, 32};
  const auto dir = std::filesystem::temp_directory_path() / "caps_ft_box_change";
  std::filesystem::remove_all(dir);
  double v_slip[2], dV[2], top_mean[2];
  for (int b = 0; b < 2; ++b) {
    Case c = parse_case(kCase, "held");
    c.flow.reynolds = 0.005;
    c.run.t_end = 3.0;
    c.fronttrack.domain = {8.0, 6.0, Lz[b]};
    c.fronttrack.cells = {32, 24, nz[b]};
    const auto out = dir / ("Lz" + std::to_string(b));
    ASSERT_EQ(ft::run(c, {out, true, false, 1e9}), 0);
    const auto q = *read_diagnostics(out / "diagnostics.h5").quasi_steady;
    const auto bc = theory::box_correction(q.S_mem[0] + q.S_vrat[0], q.h[0], {8.0, 6.0, Lz[b]});
    v_slip[b] = q.v_slip[0];
    dV[b] = bc.dV_slip;
    top_mean[b] = -bc.top_mean(0);
  }
  const double measured = v_slip[0] - v_slip[1], predicted = dV[0] - dV[1];
  std::printf("L_z = 4 -> 8: V_slip %.5f -> %.5f, measured change %.5f, predicted %.5f (ratio %.3f)\n",
              v_slip[0], v_slip[1], measured, predicted, predicted / measured);
  EXPECT_GT(measured, 0.0);  // the denser lattice makes the capsule lag more
  EXPECT_NEAR(predicted, measured, 0.26 * std::abs(measured));
  // The Couette term is a real part of it: without it the prediction would be off by more.
  EXPECT_GT(std::abs(top_mean[0] - top_mean[1]), 0.26 * std::abs(measured));
  std::filesystem::remove_all(dir);
}

TEST(FrontQuasiSteady, RefusesResume) {
  const Case c = parse_case(kCase, "held");
  EXPECT_THROW(ft::run(c, {std::filesystem::temp_directory_path() / "caps_ft_held_resume", true, true, 1e9}),
               CaseError);
}
