// Flow slices in flow.h5 / flow.xdmf, read back with the HDF5 C API: shapes, cell-centre
// interpolation (with the periodic wrap of u and w), slice selection, times, XDMF consistency
// and resume.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "flow_snapshots.hpp"

using namespace caps::ft;
namespace fs = std::filesystem;

namespace {

// dx = 0.5, dy = 0.4, dz = 0.3: distinct, so a swapped axis shows.
const Grid kGrid{4, 3, 5, 2.0, 1.2, 1.5};

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("caps_flow_snapshots_" + name);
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

std::vector<double> read(hid_t file, const std::string& path) {
  hsize_t n = 1;
  for (auto d : dims_of(file, path)) n *= d;
  std::vector<double> v(n);
  const hid_t ds = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(ds, 0) << path;
  EXPECT_GE(H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << path;
  H5Dclose(ds);
  return v;
}

double attr(hid_t file, const std::string& object, const std::string& name) {
  double v = -1;
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << object << "@" << name;
  EXPECT_GE(H5Aread(a, H5T_NATIVE_DOUBLE, &v), 0);
  H5Aclose(a);
  return v;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<hsize_t> parse_dims(const std::string& s) {
  std::istringstream in(s);
  std::vector<hsize_t> d;
  for (hsize_t n; in >> n;) d.push_back(n);
  return d;
}

std::vector<double> parse_doubles(const std::string& s) {
  std::istringstream in(s);
  std::vector<double> d;
  for (double x; in >> x;) d.push_back(x);
  return d;
}

double xc(int i) { return (i + 0.5) * kGrid.dx(); }
double yc(int j) { return (j + 0.5) * kGrid.dy(); }
double zc(int k) { return (k + 0.5) * kGrid.dz(); }

// Step 0: u = y, v = 0, w = x (constant along each averaging direction).
void fill_step0(Velocity& u, Field& p) {
  for (int j = 0; j < kGrid.ny; ++j)
    for (int k = 0; k < kGrid.nz; ++k)
      for (int i = 0; i < kGrid.nx; ++i) {
        u.u(i, j, k) = yc(j);
        u.w(i, j, k) = xc(i);
        p(i, j, k) = xc(i) + 10 * yc(j) + 100 * zc(k);
      }
  for (double& v : u.v.data) v = 0;
}

// Step 1: u = face index i, v = y on the y-faces, w = face index k, so the averages are
// i + ½ and k + ½ except across the periodic seam.
void fill_step1(Velocity& u, Field& p) {
  for (int j = 0; j <= kGrid.ny; ++j)
    for (int k = 0; k < kGrid.nz; ++k)
      for (int i = 0; i < kGrid.nx; ++i) {
        u.v(i, j, k) = j * kGrid.dy();
        if (j == kGrid.ny) continue;
        u.u(i, j, k) = i;
        u.w(i, j, k) = k;
        p(i, j, k) = -(xc(i) + 10 * yc(j) + 100 * zc(k));
      }
}

}  // namespace

TEST(FlowSnapshot, NearestCentreWrapsPeriodically) {
  EXPECT_EQ(FlowSnapshotWriter::nearest_centre(0.7, 0.3, 5), 2);
  EXPECT_EQ(FlowSnapshotWriter::nearest_centre(0.0, 0.3, 5), 0);
  EXPECT_EQ(FlowSnapshotWriter::nearest_centre(1.49, 0.3, 5), 4);
  EXPECT_EQ(FlowSnapshotWriter::nearest_centre(1.5 + 0.1, 0.3, 5), 0);
  EXPECT_EQ(FlowSnapshotWriter::nearest_centre(-0.1, 0.5, 4), 3);
  EXPECT_EQ(FlowSnapshotWriter::nearest_centre(-20.1, 0.5, 4), 3);
  EXPECT_THROW(FlowSnapshotWriter::nearest_centre(std::nan(""), 0.5, 4), std::runtime_error);
}

TEST(FlowSnapshot, SlicesShapesValuesTimesAndXdmf) {
  const fs::path dir = fresh_dir("write");
  const int nx = kGrid.nx, ny = kGrid.ny, nz = kGrid.nz;
  {
    FlowSnapshotWriter w(dir, kGrid);
    Velocity u(kGrid);
    Field p(kGrid, kGrid.ny);
    fill_step0(u, p);
    w.write(0.25, u, p, 0.7, 0.6);  // k = 2, i = 1
    fill_step1(u, p);
    w.write(0.5, u, p, kGrid.Lz + 0.1, -0.1);  // wrapped: k = 0, i = nx − 1
    EXPECT_EQ(w.steps(), 2u);
    Field bad(Grid{4, 3, 6, 2.0, 1.2, 1.5}, 3);
    EXPECT_THROW(w.write(0.75, u, bad, 0, 0), std::runtime_error);
    EXPECT_EQ(w.steps(), 2u);
  }

  const hid_t f = H5Fopen((dir / "flow.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const std::vector<hsize_t> xy{1, hsize_t(ny), hsize_t(nx)}, yz{hsize_t(nz), hsize_t(ny), 1};
  auto with3 = [](std::vector<hsize_t> d) {
    d.push_back(3);
    return d;
  };
  for (const char* s : {"/step_000000", "/step_000001"}) {
    EXPECT_EQ(dims_of(f, std::string(s) + "/xy/p"), xy) << s;
    EXPECT_EQ(dims_of(f, std::string(s) + "/xy/velocity"), with3(xy)) << s;
    EXPECT_EQ(dims_of(f, std::string(s) + "/yz/p"), yz) << s;
    EXPECT_EQ(dims_of(f, std::string(s) + "/yz/velocity"), with3(yz)) << s;
  }
  EXPECT_DOUBLE_EQ(attr(f, "/step_000000", "time"), 0.25);
  EXPECT_DOUBLE_EQ(attr(f, "/step_000001", "time"), 0.5);
  EXPECT_DOUBLE_EQ(attr(f, "/step_000000/xy", "z"), zc(2));
  EXPECT_DOUBLE_EQ(attr(f, "/step_000000/yz", "x"), xc(1));
  EXPECT_DOUBLE_EQ(attr(f, "/step_000001/xy", "z"), zc(0));
  EXPECT_DOUBLE_EQ(attr(f, "/step_000001/yz", "x"), xc(nx - 1));

  {  // step 0: u = y, v = 0, w = x at the centres
    const auto v = read(f, "/step_000000/xy/velocity"), p = read(f, "/step_000000/xy/p");
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t n = static_cast<std::size_t>(j) * nx + i;
        EXPECT_DOUBLE_EQ(v[3 * n], yc(j)) << i << " " << j;
        EXPECT_DOUBLE_EQ(v[3 * n + 1], 0.0);
        EXPECT_DOUBLE_EQ(v[3 * n + 2], xc(i));
        EXPECT_DOUBLE_EQ(p[n], xc(i) + 10 * yc(j) + 100 * zc(2));
      }
    const auto vz = read(f, "/step_000000/yz/velocity"), pz = read(f, "/step_000000/yz/p");
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) {
        const std::size_t n = static_cast<std::size_t>(k) * ny + j;
        EXPECT_DOUBLE_EQ(vz[3 * n], yc(j)) << j << " " << k;
        EXPECT_DOUBLE_EQ(vz[3 * n + 1], 0.0);
        EXPECT_DOUBLE_EQ(vz[3 * n + 2], xc(1));
        EXPECT_DOUBLE_EQ(pz[n], xc(1) + 10 * yc(j) + 100 * zc(k));
      }
  }
  {  // step 1: face averages, wrapped across the periodic seam in x and z
    auto avg_u = [&](int i) { return 0.5 * (i + (i + 1) % nx); };
    auto avg_w = [&](int k) { return 0.5 * (k + (k + 1) % nz); };
    const auto v = read(f, "/step_000001/xy/velocity"), p = read(f, "/step_000001/xy/p");
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t n = static_cast<std::size_t>(j) * nx + i;
        EXPECT_DOUBLE_EQ(v[3 * n], avg_u(i)) << i << " " << j;
        EXPECT_DOUBLE_EQ(v[3 * n + 1], yc(j));
        EXPECT_DOUBLE_EQ(v[3 * n + 2], avg_w(0));
        EXPECT_DOUBLE_EQ(p[n], -(xc(i) + 10 * yc(j) + 100 * zc(0)));
      }
    const auto vz = read(f, "/step_000001/yz/velocity"), pz = read(f, "/step_000001/yz/p");
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) {
        const std::size_t n = static_cast<std::size_t>(k) * ny + j;
        EXPECT_DOUBLE_EQ(vz[3 * n], avg_u(nx - 1)) << j << " " << k;
        EXPECT_DOUBLE_EQ(vz[3 * n + 1], yc(j));
        EXPECT_DOUBLE_EQ(vz[3 * n + 2], avg_w(k));
        EXPECT_DOUBLE_EQ(pz[n], -(xc(nx - 1) + 10 * yc(j) + 100 * zc(k)));
      }
  }

  // XDMF: both steps, both planes each, every HDF item's Dimensions = the dataset's shape.
  const std::string x = slurp(dir / "flow.xdmf");
  EXPECT_FALSE(fs::exists(dir / "flow.xdmf.tmp"));
  EXPECT_NE(x.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(x.find("<Grid Name=\"step_000000\""), std::string::npos);
  EXPECT_NE(x.find("<Grid Name=\"step_000001\""), std::string::npos);
  EXPECT_NE(x.find("<Time Value=\"0.25\"/>"), std::string::npos);
  EXPECT_NE(x.find("<Time Value=\"0.5\"/>"), std::string::npos);
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = x.find(what); at != std::string::npos; at = x.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<Grid Name=\"xy\" GridType=\"Uniform\">"), 2u);
  EXPECT_EQ(count("<Grid Name=\"yz\" GridType=\"Uniform\">"), 2u);

  const std::regex item(
      R"re(<DataItem Dimensions="([^"]*)"[^>]*Format="HDF">flow\.h5:([^<]*)</DataItem>)re");
  int items = 0;
  for (auto it = std::sregex_iterator(x.begin(), x.end(), item); it != std::sregex_iterator(); ++it) {
    const std::string path = (*it)[2];
    EXPECT_EQ(parse_dims((*it)[1]), dims_of(f, path)) << path;
    ++items;
  }
  EXPECT_EQ(items, 8);  // 2 steps × 2 planes × {velocity, p}

  // Topology point counts and origins (z y x) per grid, in file order.
  const std::regex grid(
      R"re(<Grid Name="(xy|yz)"[\s\S]*?TopologyType="3DCoRectMesh" Dimensions="([^"]*)")re"
      R"re([\s\S]*?Name="Origin"[^>]*>([^<]*)<[\s\S]*?Name="Spacing"[^>]*>([^<]*)<)re");
  const std::vector<std::vector<double>> origins{{zc(2), yc(0), xc(0)}, {zc(0), yc(0), xc(1)},
                                                 {zc(0), yc(0), xc(0)}, {zc(0), yc(0), xc(nx - 1)}};
  std::size_t g = 0;
  for (auto it = std::sregex_iterator(x.begin(), x.end(), grid); it != std::sregex_iterator();
       ++it, ++g) {
    ASSERT_LT(g, origins.size());
    const bool is_xy = (*it)[1] == "xy";
    EXPECT_EQ(is_xy, g % 2 == 0);
    EXPECT_EQ(parse_dims((*it)[2]), is_xy ? xy : yz);
    const auto o = parse_doubles((*it)[3]), d = parse_doubles((*it)[4]);
    ASSERT_EQ(o.size(), 3u);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(o[c], origins[g][c], 1e-14) << "grid " << g;
    EXPECT_EQ(d, (std::vector<double>{kGrid.dz(), kGrid.dy(), kGrid.dx()}));
  }
  EXPECT_EQ(g, 4u);
  H5Fclose(f);
}

TEST(FlowSnapshot, ResumeKeepsAndTruncatesSteps) {
  const fs::path dir = fresh_dir("resume");
  Velocity u(kGrid);
  Field p(kGrid, kGrid.ny);
  fill_step0(u, p);
  {
    FlowSnapshotWriter w(dir, kGrid);
    w.write(0.25, u, p, 0.7, 0.6);
    w.write(0.5, u, p, 0.1, 1.6);
  }
  {
    FlowSnapshotWriter w(dir, kGrid, true);
    EXPECT_EQ(w.steps(), 2u);
    w.truncate_after(0.3);
    EXPECT_EQ(w.steps(), 1u);
    const std::string x = slurp(dir / "flow.xdmf");
    EXPECT_NE(x.find("step_000000"), std::string::npos);
    EXPECT_EQ(x.find("step_000001"), std::string::npos);
    w.write(0.75, u, p, 1.0, 0.2);
    EXPECT_EQ(w.steps(), 2u);
  }
  {
    FlowSnapshotWriter w(dir, kGrid, true);
    EXPECT_EQ(w.steps(), 2u);
    const std::string x = slurp(dir / "flow.xdmf");
    EXPECT_NE(x.find("<Time Value=\"0.75\"/>"), std::string::npos);
    EXPECT_EQ(x.find("<Time Value=\"0.5\"/>"), std::string::npos);
  }
  {
    const hid_t f = H5Fopen((dir / "flow.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    EXPECT_DOUBLE_EQ(attr(f, "/step_000001", "time"), 0.75);
    EXPECT_DOUBLE_EQ(attr(f, "/step_000001/xy", "z"), zc(3));
    EXPECT_DOUBLE_EQ(attr(f, "/step_000001/yz", "x"), xc(0));
    H5Fclose(f);
  }
  // Another grid cannot resume these steps; a fresh writer starts over.
  EXPECT_THROW(FlowSnapshotWriter(dir, Grid{4, 3, 6, 2.0, 1.2, 1.8}, true), std::runtime_error);
  FlowSnapshotWriter fresh(dir, kGrid);
  EXPECT_EQ(fresh.steps(), 0u);
}
