// HDF5 diagnostics, quasi-steady table and XDMF snapshots, read back with the HDF5 C API.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/diagnostics_h5.hpp"
#include "io/xdmf_snapshots.hpp"
#include "mesh/icosphere.hpp"
#include "version.hpp"

using namespace caps;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("caps_output_" + name);
  fs::remove_all(dir);
  return dir;
}

std::vector<hsize_t> dims_of(hid_t file, const std::string& path) {
  const hid_t ds = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (ds < 0) return {};
  const hid_t space = H5Dget_space(ds);
  std::vector<hsize_t> d(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, d.data(), nullptr);
  H5Sclose(space);
  H5Dclose(ds);
  return d;
}

template <class T = double>
std::vector<T> read(hid_t file, const std::string& path, hid_t type = H5T_NATIVE_DOUBLE) {
  hsize_t n = 1;
  for (auto d : dims_of(file, path)) n *= d;
  std::vector<T> v(n);
  const hid_t ds = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << path;
  H5Dclose(ds);
  return v;
}

std::string string_attr(hid_t obj, const std::string& name) {
  const hid_t a = H5Aopen(obj, name.c_str(), H5P_DEFAULT);
  if (a < 0) return "<missing>";
  const hid_t type = H5Aget_type(a);  // variable-length UTF-8, as h5py writes str
  EXPECT_TRUE(H5Tis_variable_str(type) > 0) << name;
  char* text = nullptr;
  H5Aread(a, type, &text);
  std::string out = text ? text : "";
  H5free_memory(text);
  H5Tclose(type);
  H5Aclose(a);
  return out;
}

DiagnosticsSample sample(int k) {
  DiagnosticsSample s;
  s.t = 0.05 * k;
  s.xc = 1.0 + k;
  s.yc = 1.2 + 0.01 * k;
  s.D = 0.1 * k;
  s.v_slip = -0.5 * k;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.S_mem(i, j) = 10 * i + j + 100 * k;  // tells rows from columns
  s.S_vrat = -s.S_mem;
  if (k > 0) s.extras["kinetic_energy"] = 7.0 * k;
  return s;
}

}  // namespace

TEST(Output, DiagnosticsValuesShapesAndAttributes) {
  const fs::path dir = fresh_dir("diag");
  Case c;
  c.particle.capillary = 0.3;
  {
    DiagnosticsWriter w(dir / "nested", c, "bem");
    for (int k = 0; k < 3; ++k) w.append(sample(k));
    EXPECT_EQ(w.samples(), 3u);
    EXPECT_DOUBLE_EQ(w.last_time(), 0.1);
  }
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen((dir / "nested" / "diagnostics.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* name : {"t", "xc", "yc", "zc", "vx", "vy", "vz", "D", "phi", "L", "B", "W",
                           "volume", "area", "v_slip", "kinetic_energy"})
    EXPECT_EQ(dims_of(f, std::string("/diagnostics/") + name), (std::vector<hsize_t>{3})) << name;
  EXPECT_EQ(dims_of(f, "/diagnostics/S_mem"), (std::vector<hsize_t>{3, 3, 3}));
  EXPECT_EQ(dims_of(f, "/diagnostics/S_vrat"), (std::vector<hsize_t>{3, 3, 3}));
  EXPECT_EQ(read(f, "/diagnostics/t"), (std::vector<double>{0.0, 0.05, 0.1}));
  EXPECT_EQ(read(f, "/diagnostics/xc"), (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(read(f, "/diagnostics/v_slip"), (std::vector<double>{-0.0, -0.5, -1.0}));
  const auto S = read(f, "/diagnostics/S_mem");
  EXPECT_EQ(S[9 * 2 + 3 * 1 + 2], 212.0);  // sample 2, row 1, column 2: row-major
  EXPECT_EQ(read(f, "/diagnostics/S_vrat")[9 * 1 + 3 * 2 + 0], -120.0);
  const auto ke = read(f, "/diagnostics/kinetic_energy");  // first met in sample 1
  EXPECT_TRUE(std::isnan(ke[0]));
  EXPECT_EQ(ke[2], 14.0);
  EXPECT_EQ(string_attr(f, "version"), kVersion);
  EXPECT_EQ(string_attr(f, "solver"), "bem");
  EXPECT_EQ(string_attr(f, "particle.capillary"), "0.3");
  EXPECT_EQ(string_attr(f, "particle.law"), "neo-hookean");
  H5Fclose(f);
}

TEST(Output, ResumeAppendsAndTruncates) {
  const fs::path dir = fresh_dir("resume");
  {
    DiagnosticsWriter w(dir, Case{}, "fronttrack");
    for (int k = 0; k < 3; ++k) w.append(sample(k));
  }
  {
    DiagnosticsWriter w(dir, Case{}, "fronttrack", /*resume=*/true);
    EXPECT_EQ(w.samples(), 3u);
    w.truncate_after(0.06);  // checkpoint between samples 1 and 2
    EXPECT_EQ(w.samples(), 2u);
    w.append(sample(5));
  }
  const hid_t f = H5Fopen((dir / "diagnostics.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read(f, "/diagnostics/t"), (std::vector<double>{0.0, 0.05, 0.25}));
  EXPECT_EQ(read(f, "/diagnostics/kinetic_energy")[2], 35.0);  // extra kept across resume
  EXPECT_EQ(dims_of(f, "/diagnostics/S_mem"), (std::vector<hsize_t>{3, 3, 3}));
  H5Fclose(f);
  // Without resume the file starts over.
  { DiagnosticsWriter w(dir, Case{}, "fronttrack"); }
  const hid_t g = H5Fopen((dir / "diagnostics.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_EQ(dims_of(g, "/diagnostics/t"), (std::vector<hsize_t>{0}));
  H5Fclose(g);
}

TEST(Output, QuasiSteadyTable) {
  const fs::path dir = fresh_dir("qs");
  std::vector<QuasiSteadyRow> rows(2);
  rows[0].h = 1.5;
  rows[0].v_lat = 0.02;
  rows[0].converged = true;
  rows[1].h = 3.0;
  rows[1].tank_treading_period = 12.5;
  rows[1].S_mem(0, 1) = 4.0;
  rows[1].S_vrat(1, 1) = -2.5;
  {
    DiagnosticsWriter w(dir, Case{}, "bem");
    w.write_quasi_steady({rows[0]});
    QuasiSteadyWriter(w.path()).write(rows);  // replaces the table, same file still open
  }
  const hid_t f = H5Fopen((dir / "diagnostics.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* name : {"h", "v_lat", "v_slip", "D", "phi", "tank_treading_period", "converged"})
    EXPECT_EQ(dims_of(f, std::string("/quasi_steady/") + name), (std::vector<hsize_t>{2})) << name;
  EXPECT_EQ(dims_of(f, "/quasi_steady/S_mem"), (std::vector<hsize_t>{2, 3, 3}));
  EXPECT_EQ(read(f, "/quasi_steady/h"), (std::vector<double>{1.5, 3.0}));
  EXPECT_EQ(read(f, "/quasi_steady/tank_treading_period")[1], 12.5);
  EXPECT_EQ(read<unsigned char>(f, "/quasi_steady/converged", H5T_NATIVE_UCHAR),
            (std::vector<unsigned char>{1, 0}));
  EXPECT_EQ(read(f, "/quasi_steady/S_mem")[9 + 1], 4.0);
  EXPECT_EQ(dims_of(f, "/quasi_steady/S_vrat"), (std::vector<hsize_t>{2, 3, 3}));
  EXPECT_EQ(read(f, "/quasi_steady/S_vrat")[9 + 4], -2.5);
  H5Fclose(f);
}

TEST(Output, HdfErrorsAreOneLineRuntimeErrors) {
  const fs::path dir = fresh_dir("err");
  fs::create_directories(dir / "diagnostics.h5");  // a directory where the file should go
  try {
    DiagnosticsWriter w(dir, Case{}, "bem");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("diagnostics.h5"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_THROW(QuasiSteadyWriter(dir / "none.h5").write({}), std::runtime_error);
}

TEST(Output, SnapshotsXdmfAndShapes) {
  const fs::path dir = fresh_dir("snap");
  const SurfaceMesh m = icosphere(1);
  const std::size_t n = m.x.size();
  {
    SnapshotWriter w(dir);
    for (int k = 0; k < 3; ++k) {
      std::vector<double> f(n, 1.0 * k), vel(3 * n, 0.5);
      w.write(0.5 * k, m.x, m.tri, {{"force", f}, {"velocity", vel}});
    }
    EXPECT_EQ(w.steps(), 3u);
    EXPECT_THROW(w.write(2.0, m.x, m.tri, {{"bad", {1.0}}}), std::runtime_error);
  }
  std::stringstream xdmf;
  xdmf << std::ifstream(dir / "snapshots.xdmf").rdbuf();
  const std::string text = xdmf.str();
  EXPECT_NE(text.find("GridType=\"Collection\" CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(text.find("TopologyType=\"Triangle\""), std::string::npos);
  EXPECT_NE(text.find("GeometryType=\"XYZ\""), std::string::npos);
  for (const char* step : {"step_000000", "step_000001", "step_000002"}) {
    EXPECT_NE(text.find(std::string("snapshots.h5:/") + step + "/x<"), std::string::npos) << step;
    EXPECT_NE(text.find(std::string("snapshots.h5:/") + step + "/tri<"), std::string::npos);
  }
  EXPECT_EQ(text.find("step_000003"), std::string::npos);
  EXPECT_NE(text.find("<Time Value=\"1\"/>"), std::string::npos);
  EXPECT_NE(text.find("Name=\"force\" AttributeType=\"Scalar\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"velocity\" AttributeType=\"Vector\""), std::string::npos);

  const hid_t f = H5Fopen((dir / "snapshots.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(dims_of(f, "/step_000002/x"), (std::vector<hsize_t>{n, 3}));
  EXPECT_EQ(dims_of(f, "/step_000002/tri"), (std::vector<hsize_t>{m.tri.size(), 3}));
  EXPECT_EQ(dims_of(f, "/step_000002/force"), (std::vector<hsize_t>{n}));
  EXPECT_EQ(dims_of(f, "/step_000002/velocity"), (std::vector<hsize_t>{n, 3}));
  const auto tri = read<int>(f, "/step_000001/tri", H5T_NATIVE_INT);
  EXPECT_EQ(tri[3 * 5 + 2], m.tri[5][2]);
  EXPECT_EQ(read(f, "/step_000001/x")[3 * 7 + 1], m.x[7].y());
  H5Fclose(f);

  // Resume after a checkpoint at t = 0.6: step 2 goes, numbering continues.
  {
    SnapshotWriter w(dir, /*resume=*/true);
    EXPECT_EQ(w.steps(), 3u);
    w.truncate_after(0.6);
    EXPECT_EQ(w.steps(), 2u);
    w.write(0.75, m.x, m.tri);
  }
  std::stringstream again;
  again << std::ifstream(dir / "snapshots.xdmf").rdbuf();
  EXPECT_NE(again.str().find("<Time Value=\"0.75\"/>"), std::string::npos);
  EXPECT_NE(again.str().find("Name=\"force\""), std::string::npos);  // kept from step 0
  EXPECT_EQ(again.str().find("<Time Value=\"1\"/>"), std::string::npos);
}
