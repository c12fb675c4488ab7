#include "checkpoint.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "io/case_file.hpp"
#include "io/h5.hpp"

namespace caps::ft {

namespace {

namespace fs = std::filesystem;

// The state of a run as one table of (name, member): arrays become datasets, scalars root
// attributes (stored as doubles). write_checkpoint and read_checkpoint both walk it, so a new
// state member is added here only. A checkpoint that lacks a member (written by an earlier
// build) is refused when read.
template <class S, class D, class F>
void visit_state(S& s, D& next_sample, D& next_snapshot, F&& f) {
  auto& fl = s.flow();
  f("u", fl.u.u.data);
  f("v", fl.u.v.data);
  f("w", fl.u.w.data);
  f("p", fl.p.data);
  f("p_prev", fl.p_prev.data);
  f("Nu", fl.N_prev.u.data);
  f("Nv", fl.N_prev.v.data);
  f("Nw", fl.N_prev.w.data);
  if (s.viscosity()) {  // λ ≠ 1: uⁿ⁻¹ of the semi-implicit viscous step's extrapolation
    f("u_prev", fl.u_prev.u.data);
    f("v_prev", fl.u_prev.v.data);
    f("w_prev", fl.u_prev.w.data);
  }
  f("X", s.X);
  if (s.viscosity()) f("X_mu", s.viscosity_front());  // λ ≠ 1: the front of μⁿ (front_solver.hpp)
  f("U_pred", s.predictor_velocity());  // I[uⁿ](X^{n−½}), the next step's predictor velocity
  f("have_predictor", s.predictor_valid());
  f("t", s.t);
  f("steps", s.steps);
  f("dt_prev", fl.dt_prev);
  f("have_history", fl.have_history);
  f("next_sample", next_sample);
  f("next_snapshot", next_snapshot);
}

struct Writer {
  hid_t f;
  const fs::path& p;
  void operator()(const char* name, const std::vector<double>& v) const {
    h5::write_dataset(f, name, H5T_NATIVE_DOUBLE, {v.size()}, v.data(), p);
  }
  void operator()(const char* name, const Points& X) const {
    std::vector<double> v;
    v.reserve(3 * X.size());
    for (const auto& x : X) v.insert(v.end(), {x.x(), x.y(), x.z()});
    (*this)(name, v);
  }
  void operator()(const char* name, double v) const { h5::double_attribute(f, name, v, p); }
  void operator()(const char* name, long v) const { (*this)(name, static_cast<double>(v)); }
  void operator()(const char* name, bool v) const { (*this)(name, v ? 1.0 : 0.0); }
};

// 64-bit FNV-1a of every state entry in table order, each as the doubles the file stores: a
// byte changed inside a dataset or an attribute changes it.
struct Hasher {
  std::uint64_t h = 14695981039346656037ull;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  void operator()(const char*, const std::vector<double>& v) { bytes(v.data(), v.size() * sizeof(double)); }
  void operator()(const char*, const Points& X) {
    for (const auto& x : X) {
      const double d[3] = {x.x(), x.y(), x.z()};
      bytes(d, sizeof d);
    }
  }
  void operator()(const char*, double v) { bytes(&v, sizeof v); }
  void operator()(const char* name, long v) { (*this)(name, static_cast<double>(v)); }
  void operator()(const char* name, bool v) { (*this)(name, v ? 1.0 : 0.0); }
  void operator()(const char*, const std::string& s) { bytes(s.data(), s.size()); }
  std::string text() const {
    char buf[40];
    std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
    return buf;
  }
};

template <class S>
std::string checksum(const S& s, double next_sample, double next_snapshot) {
  Hasher hash;
  visit_state(s, next_sample, next_snapshot, [&](const char* name, const auto& v) { hash(name, v); });
  return hash.text();
}

struct Reader {
  hid_t f;
  const fs::path& p;
  // The arrays must have the sizes of the state built from the case.
  void operator()(const char* name, std::vector<double>& v) const {
    const auto in = h5::read_doubles(f, name, p);
    if (in.size() != v.size())
      throw std::runtime_error(p.string() + ": " + name +
                               ": size does not match the case (different grid or mesh?)");
    std::copy(in.begin(), in.end(), v.begin());  // in place: the fields keep their storage
  }
  void operator()(const char* name, Points& X) const {
    std::vector<double> v(3 * X.size());
    (*this)(name, v);
    for (std::size_t n = 0; n < X.size(); ++n) X[n] = Vec3(v[3 * n], v[3 * n + 1], v[3 * n + 2]);
  }
  void operator()(const char* name, double& v) const {
    v = h5::read_double_attribute(f, name, p, "checkpoint");
  }
  void operator()(const char* name, long& v) const {
    double d = 0;
    (*this)(name, d);
    v = static_cast<long>(d);
  }
  void operator()(const char* name, bool& v) const {
    double d = 0;
    (*this)(name, d);
    v = d != 0.0;
  }
};

}  // namespace

void write_checkpoint(const fs::path& file, const FrontSolver& s, double next_sample,
                      double next_snapshot) {
  const fs::path tmp = file.string() + ".tmp";
  {
    h5::Id f(h5::create_file(tmp), H5Fclose);
    visit_state(s, next_sample, next_snapshot, Writer{f, tmp});
    h5::string_attribute(f, "checksum", checksum(s, next_sample, next_snapshot), tmp);
  }
  fs::rename(tmp, file);
}

bool read_checkpoint(const fs::path& file, FrontSolver& s, double& next_sample,
                     double& next_snapshot) {
  if (!fs::exists(file)) return false;
  // A checkpoint that cannot be used is bad input (exit status 2), like a bad case file.
  std::optional<std::string> stored;
  try {
    h5::Id f(h5::open_file_read_only(file), H5Fclose);
    stored = h5::read_string_attribute(f, "checksum");
    if (stored) visit_state(s, next_sample, next_snapshot, Reader{f, file});
  } catch (const std::runtime_error& e) {
    throw CaseError(std::string(e.what()) + " (checkpoint; delete it to start from t = 0)");
  }
  if (!stored)
    throw CaseError(file.string() + ": no checksum attribute (damaged, or written before "
                    "checksums); delete it to start from t = 0");
  if (checksum(s, next_sample, next_snapshot) != *stored)
    throw CaseError(file.string() + ": checksum mismatch, the file is damaged; delete it to "
                    "start from t = 0");
  s.restore_step_state();  // λ ≠ 1: μⁿ from the stored X̃ⁿ; the stored predictor is X's
  return true;
}

}  // namespace caps::ft
