#include "checkpoint.hpp"

#include <stdexcept>

#include "io/diagnostics_h5.hpp"

namespace caps::ft {

namespace {

void put(hid_t f, const char* name, const std::vector<double>& v, const std::filesystem::path& p) {
  h5::write_dataset(f, name, H5T_NATIVE_DOUBLE, {v.size()}, v.data(), p);
}

void get(hid_t f, const char* name, std::vector<double>& v, const std::filesystem::path& p) {
  h5::Id d(h5::check(H5Dopen2(f, name, H5P_DEFAULT), p, std::string("open ") + name), H5Dclose);
  h5::Id sp(H5Dget_space(d), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(sp);
  if (n != static_cast<hssize_t>(v.size()))
    throw std::runtime_error(p.string() + ": " + name + ": size does not match the case (different grid or mesh?)");
  if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw std::runtime_error(p.string() + ": cannot read " + name);
}

double get_attr(hid_t f, const char* name, const std::filesystem::path& p) {
  h5::Id a(h5::check(H5Aopen(f, name, H5P_DEFAULT), p, std::string("attribute ") + name), H5Aclose);
  double v = 0;
  if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) throw std::runtime_error(p.string() + ": cannot read " + name);
  return v;
}

std::vector<double> flat(const Points& X) {
  std::vector<double> v;
  v.reserve(3 * X.size());
  for (const auto& x : X) v.insert(v.end(), {x.x(), x.y(), x.z()});
  return v;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const FrontSolver& s, double next_sample,
                      double next_snapshot) {
  const auto tmp = file.string() + ".tmp";
  {
    h5::Id f(h5::create_file(tmp), H5Fclose);
    const FlowSolver& fl = s.flow();
    put(f, "u", fl.u.u.data, tmp);
    put(f, "v", fl.u.v.data, tmp);
    put(f, "w", fl.u.w.data, tmp);
    put(f, "p", fl.p.data, tmp);
    put(f, "p_prev", fl.p_prev.data, tmp);
    put(f, "Nu", fl.N_prev.u.data, tmp);
    put(f, "Nv", fl.N_prev.v.data, tmp);
    put(f, "Nw", fl.N_prev.w.data, tmp);
    put(f, "X", flat(s.X), tmp);
    h5::double_attribute(f, "t", s.t, tmp);
    h5::double_attribute(f, "steps", static_cast<double>(s.steps), tmp);
    h5::double_attribute(f, "dt_prev", fl.dt_prev, tmp);
    h5::double_attribute(f, "have_history", fl.have_history ? 1.0 : 0.0, tmp);
    h5::double_attribute(f, "next_sample", next_sample, tmp);
    h5::double_attribute(f, "next_snapshot", next_snapshot, tmp);
  }
  std::filesystem::rename(tmp, file);
}

bool read_checkpoint(const std::filesystem::path& file, FrontSolver& s, double& next_sample,
                     double& next_snapshot) {
  if (!std::filesystem::exists(file)) return false;
  h5::Id f(h5::open_file(file), H5Fclose);
  FlowSolver& fl = s.flow();
  get(f, "u", fl.u.u.data, file);
  get(f, "v", fl.u.v.data, file);
  get(f, "w", fl.u.w.data, file);
  get(f, "p", fl.p.data, file);
  get(f, "p_prev", fl.p_prev.data, file);
  get(f, "Nu", fl.N_prev.u.data, file);
  get(f, "Nv", fl.N_prev.v.data, file);
  get(f, "Nw", fl.N_prev.w.data, file);
  std::vector<double> X(3 * s.X.size());
  get(f, "X", X, file);
  for (std::size_t n = 0; n < s.X.size(); ++n) s.X[n] = Vec3(X[3 * n], X[3 * n + 1], X[3 * n + 2]);
  s.t = get_attr(f, "t", file);
  s.steps = static_cast<long>(get_attr(f, "steps", file));
  fl.dt_prev = get_attr(f, "dt_prev", file);
  fl.have_history = get_attr(f, "have_history", file) != 0.0;
  next_sample = get_attr(f, "next_sample", file);
  next_snapshot = get_attr(f, "next_snapshot", file);
  return true;
}

}  // namespace caps::ft
