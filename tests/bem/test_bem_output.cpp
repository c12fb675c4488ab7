// What a boundary-element run writes: the start at the origin by default (unchanged results),
// sampling times from a counter, and the snapshot arrays.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>

#include "diagnostics/sample_times.hpp"
#include "io/case_file.hpp"
#include "io/diagnostics_read.hpp"
#include "io/h5.hpp"
#include "run.hpp"

using namespace caps;
namespace fs = std::filesystem;

namespace {

const char* kCase = R"(
[particle]
capillary = 0.3
mesh_level = 1
h0 = 2.0
[run]
t_end = 0.3
output_interval = 0.05
snapshot_interval = 0.15
)";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("caps_bem_output_" + name);
  fs::remove_all(dir);
  return dir;
}

}  // namespace

TEST(BemOutput, DefaultStartIsTheOriginAndChangesNothing) {
  const Case c = parse_case(kCase, "test");
  ASSERT_FALSE(start_resolved(c));
  const fs::path a = fresh_dir("default"), b = fresh_dir("zero");
  bem::run_transient(c, {a, true});
  bem::run_transient(parse_case(kCase, "test", {"particle.x0=0", "particle.z0=0"}), {b, true});
  const auto da = read_diagnostics(a / "diagnostics.h5"), db = read_diagnostics(b / "diagnostics.h5");
  EXPECT_EQ(da.attributes.at("particle.x0"), "0.0");
  ASSERT_EQ(da.samples(), db.samples());
  for (const char* k : {"t", "xc", "yc", "zc", "D", "phi", "vy", "v_slip"})
    for (std::size_t i = 0; i < da.samples(); ++i) EXPECT_EQ(da.at(k)[i], db.at(k)[i]) << k << i;
  // Sampling times are k·Δt from a counter: 0.15 is 0.15, not 0.15000000000000002.
  const SampleTimes t(0.05);
  ASSERT_EQ(da.samples(), 7u);
  for (std::size_t k = 0; k < da.samples(); ++k) EXPECT_EQ(da.at("t")[k], t(k)) << k;
  EXPECT_EQ(da.at("t")[3], 0.15);
}

TEST(BemOutput, SnapshotsCarryTheMembraneArrays) {
  const fs::path dir = fresh_dir("snapshots");
  bem::run_transient(parse_case(kCase, "test"), {dir, true});
  h5::Id f(h5::open_file_read_only(dir / "snapshots.h5"), H5Fclose);
  const std::size_t n = 42, m = 80;  // level 1
  for (const char* step : {"step_000000", "step_000001", "step_000002"}) {
    h5::Id g(H5Gopen2(f, step, H5P_DEFAULT), H5Gclose);
    ASSERT_GE(g, 0) << step;
    EXPECT_EQ(h5::shape(g, "velocity"), (std::vector<hsize_t>{n, 3}));
    EXPECT_EQ(h5::shape(g, "force_density"), (std::vector<hsize_t>{n, 3}));
    EXPECT_EQ(h5::shape(g, "mean_curvature"), (std::vector<hsize_t>{n}));
    for (const char* c : {"tension_1", "tension_2", "energy_density", "area_dilation"})
      EXPECT_EQ(h5::shape(g, c), (std::vector<hsize_t>{m})) << c;
  }
  h5::Id g0(H5Gopen2(f, "step_000000", H5P_DEFAULT), H5Gclose);
  for (double J : h5::read_doubles(g0, "area_dilation", dir)) EXPECT_NEAR(J, 0.0, 1e-13);
  for (double tau : h5::read_doubles(g0, "tension_1", dir)) EXPECT_NEAR(tau, 0.0, 1e-12);
  // the fluid velocity at t = 0 is the undisturbed shear plus the particle's disturbance:
  // of order γ̇h
  const auto u = h5::read_doubles(g0, "velocity", dir);
  EXPECT_GT(u[0] * u[0] + u[1] * u[1], 0.1);
  h5::Id g2(H5Gopen2(f, "step_000002", H5P_DEFAULT), H5Gclose);
  double Jmax = 0;
  for (double J : h5::read_doubles(g2, "area_dilation", dir)) Jmax = std::max(Jmax, std::abs(J));
  EXPECT_GT(Jmax, 1e-3);  // deformed by t = 0.3
  EXPECT_LT(Jmax, 0.5);
}

TEST(BemOutput, ContinuationStartsFromTheNeighboursShapeAtTheNewHeight) {
  // Two held heights; with continuation the second starts deformed (the first one's last
  // shape), its centroid moved to (x0, h, z0); without it, from the sphere (D = 0 to round-off).
  const std::vector<std::string> held = {"run.mode=\"quasi-steady\"", "run.heights=[2.0, 2.5]",
                                         "run.t_end=0.5"};
  for (bool cont : {false, true}) {
    std::vector<std::string> sets = held;
    sets.push_back(std::string("bem.continuation=") + (cont ? "true" : "false"));
    const fs::path dir = fresh_dir(cont ? "continued" : "fresh");
    bem::run_quasi_steady(parse_case(kCase, "test", sets), {dir, true});
    const auto first = read_diagnostics(dir / "h_2" / "diagnostics.h5");
    const auto second = read_diagnostics(dir / "h_2.5" / "diagnostics.h5");
    EXPECT_LT(first.at("D")[0], 1e-12);
    EXPECT_NEAR(second.at("yc")[0], 2.5, 1e-12);
    EXPECT_NEAR(second.at("xc")[0], 0.0, 1e-12);
    if (cont) EXPECT_NEAR(second.at("D")[0], first.at("D").back(), 1e-12);
    else EXPECT_LT(second.at("D")[0], 1e-12);
  }
}
