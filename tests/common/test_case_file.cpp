// Case file: defaults, round trip, overrides, and one test per class of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/case_file.hpp"
#include "io/solver_error.hpp"
#include "mesh/icosphere.hpp"

using namespace caps;

namespace {

// The CaseError message for text (+ overrides); fails the test if nothing is thrown.
std::string error_of(const std::string& text, const std::vector<std::string>& ov = {}) {
  try {
    parse_case(text, "case.toml", ov);
  } catch (const CaseError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    EXPECT_EQ(msg.rfind("case.toml", 0), 0u) << "names the source: " << msg;
    return msg;
  }
  ADD_FAILURE() << "no CaseError for:\n" << text;
  return {};
}

bool same(const Case& a, const Case& b) { return case_attributes(a) == case_attributes(b); }

}  // namespace

TEST(CaseFile, DefaultsFromEmptyText) {
  const Case c = parse_case("", "case.toml");
  EXPECT_EQ(c.particle.type, "capsule");
  EXPECT_EQ(c.particle.law, "neo-hookean");
  EXPECT_DOUBLE_EQ(c.particle.capillary, 0.6);
  EXPECT_EQ(c.particle.mesh_level, 5);
  EXPECT_DOUBLE_EQ(c.particle.h0, 1.2);
  EXPECT_TRUE(c.flow.wall);
  EXPECT_DOUBLE_EQ(c.flow.reynolds, 0.05);
  EXPECT_EQ(c.fronttrack.cells, (std::array<int, 3>{96, 96, 48}));
  EXPECT_EQ(c.fronttrack.domain, (std::array<double, 3>{10.0, 10.0, 5.0}));
  EXPECT_EQ(c.run.mode, "transient");
  EXPECT_EQ(c.run.heights, (std::vector<double>{1.5, 2.0, 3.0}));
  EXPECT_DOUBLE_EQ(c.run.output_interval, 0.05);
  EXPECT_EQ(c.run.threads, 0);
  EXPECT_EQ(kExitBadInput, 2);
}

TEST(CaseFile, FullFileRoundTripsThroughToToml) {
  const char* text = R"(
[particle]
type = "drop"
law = "skalak"
C = 10
A = 2.5
capillary = 0.1
viscosity_ratio = 5.0
mesh_level = 3
radius = 1.0
h0 = 2.5
x0 = 0.1
z0 = -0.3
[flow]
wall = false
shear_rate = 2.0
reynolds = 0.0
[fronttrack]
domain = [12.0, 10, 6.0]
cells = [64, 64, 32]
dt = 1e-4
cfl = 0.25
safety = 0.4
[bem]
dt = 0.002
[run]
mode = "quasi-steady"
heights = [1.1, 1.7, 4.0]
tolerance = 1e-5
t_end = 20
output_interval = 0.1
snapshot_interval = 0
threads = 4
)";
  const Case c = parse_case(text, "case.toml");
  EXPECT_EQ(c.particle.type, "drop");
  EXPECT_DOUBLE_EQ(c.particle.law_parameters.at("C"), 10.0);  // an integer is fine for a float
  EXPECT_FALSE(c.flow.wall);
  EXPECT_EQ(c.fronttrack.cells[2], 32);
  EXPECT_TRUE(c.quasi_steady());
  const Case back = parse_case(to_toml(c), "roundtrip.toml");
  EXPECT_TRUE(same(c, back)) << to_toml(c);
  EXPECT_EQ(to_toml(back), to_toml(c));
  EXPECT_EQ(back.run.heights, c.run.heights);
  // Non-terminating binary fractions must survive too.
  Case d;
  d.particle.capillary = 0.1 + 0.2;
  EXPECT_EQ(parse_case(to_toml(d), "x").particle.capillary, d.particle.capillary);
}

TEST(CaseFile, AttributesListEveryKey) {
  const auto attrs = case_attributes(Case{});
  EXPECT_EQ(attrs.size(), 37u);  // 34 + the law parameters C, A, psi
  auto find = [&](const std::string& k) {
    for (const auto& [key, v] : attrs)
      if (key == k) return v;
    return std::string("<missing>");
  };
  EXPECT_EQ(find("particle.capillary"), "0.6");
  EXPECT_EQ(find("particle.type"), "capsule");
  EXPECT_EQ(find("flow.wall"), "true");
  EXPECT_EQ(find("fronttrack.cells"), "[96, 96, 48]");
  EXPECT_EQ(find("run.threads"), "0");
  EXPECT_EQ(find("run.turns"), "0");
  EXPECT_EQ(find("particle.psi"), "0.5");
  EXPECT_EQ(find("fronttrack.viscous_tolerance"), "1e-09");
  EXPECT_EQ(find("bem.tolerance"), "1e-04");
  EXPECT_EQ(find("bem.continuation"), "false");
  EXPECT_EQ(find("fronttrack.retraction"), "0.0");
  EXPECT_EQ(find("fronttrack.retraction_mode"), "both");
  EXPECT_EQ(find("fronttrack.base_advection"), "implicit");
}

TEST(CaseFile, UnknownKeyAndTable) {
  EXPECT_NE(error_of("[particle]\ncapilary = 0.3\n").find("particle.capilary"), std::string::npos);
  EXPECT_NE(error_of("[solver]\nx = 1\n").find("solver"), std::string::npos);
  EXPECT_NE(error_of("capillary = 0.3\n").find("capillary"), std::string::npos);
  EXPECT_NE(error_of("[particle.extra]\n").find("particle.extra"), std::string::npos);
}

TEST(CaseFile, WrongTypes) {
  EXPECT_NE(error_of("[particle]\ncapillary = \"big\"\n").find("particle.capillary"),
            std::string::npos);
  EXPECT_NE(error_of("[particle]\nmesh_level = 4.0\n").find("particle.mesh_level"),
            std::string::npos);
  EXPECT_NE(error_of("[flow]\nwall = 1\n").find("flow.wall"), std::string::npos);
  EXPECT_NE(error_of("[fronttrack]\ncells = [96, 96]\n").find("fronttrack.cells"),
            std::string::npos);
  EXPECT_NE(error_of("[run]\nheights = [2, \"x\"]\n").find("run.heights"), std::string::npos);
  EXPECT_NE(error_of("particle = 3\n").find("particle"), std::string::npos);
}

TEST(CaseFile, ImpossibleValues) {
  const std::string cap = error_of("[particle]\ncapillary = -1\n");
  EXPECT_EQ(cap, "case.toml: particle.capillary: must be > 0 (got -1)");
  EXPECT_NE(error_of("[particle]\nradius = -1\n").find("particle.radius"), std::string::npos);
  EXPECT_NE(error_of("[particle]\nradius = 0\n").find("particle.radius"), std::string::npos);
  EXPECT_NE(error_of("[particle]\nh0 = 1.0\n").find("particle.h0"), std::string::npos);
  EXPECT_NE(error_of("[particle]\nh0 = 0.5\n").find("particle.h0"), std::string::npos);
  EXPECT_NE(error_of("[particle]\nmesh_level = 8\n").find("particle.mesh_level"),
            std::string::npos);
  EXPECT_NE(error_of("[particle]\nmesh_level = -1\n").find("particle.mesh_level"),
            std::string::npos);
  EXPECT_NE(error_of("[particle]\nlaw = \"mooney\"\n").find("particle.law"), std::string::npos);
  // Law names and parameter bounds come from the law registry (laws/registry.cpp).
  EXPECT_NE(error_of("[particle]\nlaw = \"mooney\"\n").find("\"mooney-rivlin\""), std::string::npos);
  EXPECT_NE(error_of("[particle]\nlaw = \"mooney-rivlin\"\npsi = 1.5\n").find("particle.psi: must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of("[particle]\nC = -1\n").find("particle.C: must be >= 0"), std::string::npos);
  EXPECT_NE(error_of("[particle]\nA = 0\n").find("particle.A: must be > 0"), std::string::npos);
  EXPECT_DOUBLE_EQ(parse_case("[particle]\nlaw = \"mooney-rivlin\"\npsi = 0.25\n", "case.toml")
                       .particle.law_parameters.at("psi"),
                   0.25);
  EXPECT_NE(error_of("[particle]\ntype = \"bubble\"\n").find("particle.type"), std::string::npos);
  EXPECT_NE(error_of("[run]\nt_end = nan\n").find("run.t_end"), std::string::npos);
  EXPECT_NE(error_of("[run]\nmode = \"quasi-steady\"\nheights = [2, 0.9]\n").find("run.heights"),
            std::string::npos);
  // Touching the wall is fine without a wall; mesh level limits are inclusive.
  EXPECT_NO_THROW(parse_case("[particle]\nh0 = 0.5\n[flow]\nwall = false\n", "case.toml"));
  EXPECT_NO_THROW(parse_case("[particle]\nmesh_level = 0\n", "case.toml"));
  EXPECT_NO_THROW(parse_case("[particle]\nmesh_level = " + std::to_string(kMaxMeshLevel) + "\n",
                             "case.toml"));
}

TEST(CaseFile, MalformedTomlNamesLine) {
  const std::string msg = error_of("[particle]\ncapillary = = 3\n");
  EXPECT_NE(msg.find("case.toml:2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("parse error"), std::string::npos) << msg;
}

TEST(CaseFile, OverridesChangeValues) {
  const Case c = parse_case("[particle]\ncapillary = 0.6\n", "case.toml",
                            {"particle.capillary=0.3", "run.mode=quasi-steady",
                             "run.heights=[2,3]", "flow.wall = false", "particle.law=\"skalak\""});
  EXPECT_DOUBLE_EQ(c.particle.capillary, 0.3);
  EXPECT_EQ(c.run.mode, "quasi-steady");
  EXPECT_EQ(c.run.heights, (std::vector<double>{2.0, 3.0}));
  EXPECT_FALSE(c.flow.wall);
  EXPECT_EQ(c.particle.law, "skalak");
}

TEST(CaseFile, BadOverridesNameOverrideAndKey) {
  const std::string neg = error_of("", {"particle.capillary=-1"});
  EXPECT_NE(neg.find("override 'particle.capillary=-1'"), std::string::npos) << neg;
  EXPECT_NE(neg.find("particle.capillary: must be > 0"), std::string::npos) << neg;
  EXPECT_NE(error_of("", {"particle.capilary=1"}).find("particle.capilary"), std::string::npos);
  EXPECT_NE(error_of("", {"particle.capillary"}).find("particle.capillary"), std::string::npos);
  EXPECT_NE(error_of("", {"capillary=1"}).find("capillary"), std::string::npos);
  EXPECT_NE(error_of("", {"run.heights=[2,"}).find("run.heights"), std::string::npos);
  EXPECT_NE(error_of("", {"particle.mesh_level=high"}).find("particle.mesh_level"),
            std::string::npos);
  // A cross-key failure caused by an override points at the override.
  const std::string wall = error_of("", {"particle.radius=2"});
  EXPECT_NE(wall.find("override 'particle.radius=2'"), std::string::npos) << wall;
  EXPECT_NE(wall.find("particle.h0"), std::string::npos) << wall;
}

TEST(CaseFile, LoadFromFile) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "caps_case_file";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "case.toml").string();
  std::ofstream(path) << "[particle]\nlaw = \"evans-skalak\"\n";
  const Case c = load_case(path, {"particle.A=4"});
  EXPECT_EQ(c.particle.law, "evans-skalak");
  EXPECT_DOUBLE_EQ(c.particle.law_parameters.at("A"), 4.0);
  try {
    load_case((dir / "missing.toml").string());
    ADD_FAILURE() << "no error for a missing file";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.toml"), std::string::npos);
  }
}
