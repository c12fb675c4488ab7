#include "io/xdmf_snapshots.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "io/diagnostics_h5.hpp"

namespace caps {

namespace {

using h5::shortest;
using h5::step_name;

bool valid_field_name(const std::string& s) {
  return !s.empty() && s != "x" && s != "tri" &&
         std::all_of(s.begin(), s.end(), [](unsigned char ch) {
           return std::isalnum(ch) || ch == '_' || ch == '-';
         });
}

// Shape of dataset `name` in group g; empty when it cannot be read.
std::vector<hsize_t> shape(hid_t g, const char* name) {
  h5::Id ds(H5Dopen2(g, name, H5P_DEFAULT), H5Dclose);
  if (ds < 0) return {};
  h5::Id space(H5Dget_space(ds), H5Sclose);
  hsize_t dims[8];
  const int rank = space < 0 ? -1 : H5Sget_simple_extent_ndims(space);
  if (rank < 1 || rank > 8 || H5Sget_simple_extent_dims(space, dims, nullptr) < 0) return {};
  return {dims, dims + rank};
}

}  // namespace

SnapshotWriter::SnapshotWriter(const std::filesystem::path& dir, bool resume) : dir_(dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(dir_.string() + ": cannot create directory: " + ec.message());
  const bool reopen = resume && std::filesystem::exists(h5_path());
  file_ = reopen ? h5::open_file(h5_path()) : h5::create_file(h5_path());
  try {
    if (reopen) scan_existing();
    write_xdmf();
  } catch (...) {
    H5Fclose(file_);
    throw;
  }
}

SnapshotWriter::~SnapshotWriter() {
  if (file_ >= 0) H5Fclose(file_);
}

// Rebuilds the step list of a resumed file from its groups.
void SnapshotWriter::scan_existing() {
  const auto path = h5_path();
  H5G_info_t info;
  h5::check(H5Gget_info(file_, &info), path, "cannot list groups");
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char name[64];
    int index = -1;
    if (H5Lget_name_by_idx(file_, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name,
                           H5P_DEFAULT) <= 0 ||
        std::sscanf(name, "step_%d", &index) != 1 || step_name(index) != name)
      continue;
    h5::Id g(h5::check(H5Gopen2(file_, name, H5P_DEFAULT), path, std::string("open ") + name),
             H5Gclose);
    Step s{index, 0.0, 0, 0, {}};
    h5::Id attr(h5::check(H5Aopen(g, "time", H5P_DEFAULT), path, std::string(name) + ": time"),
                H5Aclose);
    h5::check(H5Aread(attr, H5T_NATIVE_DOUBLE, &s.t), path, std::string(name) + ": time");
    const auto xs = shape(g, "x"), ts = shape(g, "tri");
    if (xs.size() != 2 || ts.size() != 2)
      throw std::runtime_error(path.string() + ": " + name + ": missing x or tri");
    s.nodes = xs[0];
    s.triangles = ts[0];
    H5G_info_t ginfo;
    h5::check(H5Gget_info(g, &ginfo), path, std::string("list ") + name);
    for (hsize_t k = 0; k < ginfo.nlinks; ++k) {
      char field[256];
      if (H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, field, sizeof field,
                             H5P_DEFAULT) <= 0 ||
          !valid_field_name(field))
        continue;
      s.fields.push_back({field, shape(g, field).size() == 2 ? 3 : 1});
    }
    steps_.push_back(std::move(s));
  }
  std::sort(steps_.begin(), steps_.end(),
            [](const Step& a, const Step& b) { return a.index < b.index; });
}

void SnapshotWriter::write(double t, const Points& x, const std::vector<Triangle>& tri,
                           const NodalFields& fields) {
  const auto path = h5_path();
  const std::size_t n = x.size(), m = tri.size();
  for (const auto& [name, values] : fields) {
    if (!valid_field_name(name))
      throw std::runtime_error(path.string() + ": bad nodal field name '" + name + "'");
    if (values.size() != n && values.size() != 3 * n)
      throw std::runtime_error(path.string() + ": nodal field '" + name + "' has " +
                               std::to_string(values.size()) + " values for " +
                               std::to_string(n) + " nodes");
  }
  Step s{steps_.empty() ? 0 : steps_.back().index + 1, t, n, m, {}};
  const std::string name = step_name(s.index);
  if (H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0)  // left over from a truncated run
    h5::check(H5Ldelete(file_, name.c_str(), H5P_DEFAULT), path, "cannot replace " + name);
  h5::Id g(h5::check(H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                     "cannot create " + name),
           H5Gclose);
  h5::double_attribute(g, "time", t, path);

  std::vector<double> xyz;
  xyz.reserve(3 * n);
  for (const auto& p : x) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  h5::write_dataset(g, "x", H5T_NATIVE_DOUBLE, {n, 3}, xyz.data(), path);
  std::vector<int> idx;
  idx.reserve(3 * m);
  for (const auto& tr : tri) idx.insert(idx.end(), tr.begin(), tr.end());
  h5::write_dataset(g, "tri", H5T_NATIVE_INT, {m, 3}, idx.data(), path);
  for (const auto& [fname, values] : fields) {
    const int comps = values.size() == n ? 1 : 3;
    std::vector<hsize_t> dims{n};
    if (comps == 3) dims.push_back(3);
    h5::write_dataset(g, fname, H5T_NATIVE_DOUBLE, dims, values.data(), path);
    s.fields.push_back({fname, comps});
  }
  h5::check(H5Fflush(file_, H5F_SCOPE_GLOBAL), path, "cannot flush");
  steps_.push_back(std::move(s));
  write_xdmf();
}

void SnapshotWriter::truncate_after(double t) {
  h5::delete_steps_after(file_, steps_, t, h5_path());
  write_xdmf();
}

// Written to a temporary and renamed, so a reader never sees half a file.
void SnapshotWriter::write_xdmf() const {
  const auto tmp = dir_ / "snapshots.xdmf.tmp";
  {
    std::ofstream out(tmp);
    const std::string h5file = h5_path().filename().string();
    auto item = [&](const std::string& dims, const char* type, int precision,
                    const std::string& where) {
      out << "      <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type
          << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << h5file << ":/" << where
          << "</DataItem>\n";
    };
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
        << "  <Grid Name=\"membrane\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& s : steps_) {
      const std::string g = step_name(s.index), n = std::to_string(s.nodes);
      out << "   <Grid Name=\"" << g << "\" GridType=\"Uniform\">\n"
          << "    <Time Value=\"" << shortest(s.t) << "\"/>\n"
          << "    <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << s.triangles
          << "\">\n";
      item(std::to_string(s.triangles) + " 3", "Int", 4, g + "/tri");
      out << "    </Topology>\n    <Geometry GeometryType=\"XYZ\">\n";
      item(n + " 3", "Float", 8, g + "/x");
      out << "    </Geometry>\n";
      for (const auto& f : s.fields) {
        out << "    <Attribute Name=\"" << f.name << "\" AttributeType=\""
            << (f.components == 1 ? "Scalar" : "Vector") << "\" Center=\"Node\">\n";
        item(f.components == 1 ? n : n + " 3", "Float", 8, g + "/" + f.name);
        out << "    </Attribute>\n";
      }
      out << "   </Grid>\n";
    }
    out << "  </Grid>\n </Domain>\n</Xdmf>\n";
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, xdmf_path(), ec);
  if (ec) throw std::runtime_error(xdmf_path().string() + ": cannot write: " + ec.message());
}

}  // namespace caps
