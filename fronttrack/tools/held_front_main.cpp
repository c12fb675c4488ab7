// ft_held_front: holds a capsule at its case's h0 as `ftcapsule run` does in quasi-steady mode
// (FrontSolver::hold_height, the automatic step) and writes the front at given times:
//   ft_held_front CASE.toml OUTPREFIX T1 [T2 ...] [--set TABLE.KEY=V ...] [--slip-correction]
// OUTPREFIX_tri.txt      triangles (node indices)
// OUTPREFIX_t0.txt       the reference mesh (the undeformed sphere)
// OUTPREFIX_t<T>.txt     x y z per node at T (unwrapped: the front's own coordinates; T as given,
//                        %g-style), for validation/ft/membrane_state.py
// OUTPREFIX_t<T>_u.txt   the fluid velocity interpolated at the nodes (FrontSolver::sample_state),
//                        for the comparison with the BEM's of the same shape (bem_shape_velocity)
// OUTPREFIX_diag.txt     a header line with the kernel, Δ (= dx) and the sheet slip c of
//                        slip_correction.hpp (S1), then per T: t D phi S_mem (9, row-major) v_lat
//                        v_slip area volume (diagnostics/sample.hpp; v_lat the centroid velocity of
//                        the fluid, which the hold removes from the front)
// Times must be positive and increasing. Exit 2 for bad arguments or a bad case file, 1 for a
// failure during the run. A diagnostic tool: no diagnostics.h5, no checkpoint, no steadiness test.
//   --slip-correction  an experiment, not ftcapsule's method: the nodes move with the
//     interpolated velocity plus c ⟨f_t⟩_Δ (slip_correction.hpp: the slip of the regularised
//     membrane against its own tangential load, added back), inside the midpoint step at
//     X^{n+½} with the load the step spreads (FrontSolver::set_slip_correction; second order in
//     time, and its stability limit enters the automatic step). The _u files stay the fluid's
//     interpolated velocity.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "diagnostics/sample.hpp"
#include "front_solver.hpp"
#include "slip_correction.hpp"
#include "io/case_file.hpp"

using namespace caps;

namespace {

void write_points(const std::string& name, const Points& X) {
  FILE* f = std::fopen(name.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + name);
  for (const auto& x : X) std::fprintf(f, "%.17g %.17g %.17g\n", x.x(), x.y(), x.z());
  std::fclose(f);
}

// A positive time, written in full (no trailing characters), else an error naming it.
double parse_time(const std::string& a) {
  std::size_t used = 0;
  double t = 0.0;
  try {
    t = std::stod(a, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != a.size() || !(t > 0.0) || !std::isfinite(t))
    throw std::invalid_argument("times must be positive numbers, got '" + a + "'");
  return t;
}

// The file suffix of a time: its shortest form (t20, t2.5), so that no two times share a file.
std::string time_tag(double T) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", T);
  return buf;
}

// Holds the capsule and writes the triangles, the reference nodes and the nodes at each time.
int run(const Case& c, const std::string& prefix, const std::vector<double>& times, bool slip) {
  ft::FrontSolver s(c);
  s.hold_height(true);
  if (slip) {
    s.set_slip_correction(true);
    const double cs = s.slip_correction()->coefficient(), dx = s.flow().grid().dx();
    std::printf("slip correction: c = %.5g a (%.4f Δ)\n", cs, cs / dx);
  }
  {
    FILE* f = std::fopen((prefix + "_tri.txt").c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + prefix + "_tri.txt");
    for (const auto& t : s.mesh().tri) std::fprintf(f, "%d %d %d\n", t[0], t[1], t[2]);
    std::fclose(f);
  }
  write_points(prefix + "_t0.txt", s.X);
  FILE* diag = std::fopen((prefix + "_diag.txt").c_str(), "w");
  if (!diag) throw std::runtime_error("cannot write " + prefix + "_diag.txt");
  {
    // The transfer's own numbers, for the comparison scripts: Δ and the sheet slip c of (S1).
    const ft::Grid& g = s.flow().grid();
    std::fprintf(diag, "# kernel %s spacing %.17g c_sheet %.17g\n", c.fronttrack.kernel.c_str(), g.dx(),
                 ft::sheet_slip(ft::kernel_of(c.fronttrack.kernel), g.dx(), s.flow().properties().mu));
  }
  std::fprintf(diag, "# t D phi S11 S12 S13 S21 S22 S23 S31 S32 S33 v_lat v_slip area volume\n");
  for (double T : times) {
    while (s.t < T - 1e-9 * T) {
      const double dt = std::min(s.automatic_dt(), T - s.t);
      s.step(dt);
    }
    const std::string name = prefix + "_t" + time_tag(T) + ".txt";
    write_points(name, s.X);
    Points F, U;
    s.sample_state(F, U);
    write_points(prefix + "_t" + time_tag(T) + "_u.txt", U);
    const DiagnosticsSample d = make_sample(s.t, s.mesh(), s.X, F, U, s.particle().viscosity_ratio(), c.flow.shear_rate);
    std::fprintf(diag, "%.10g %.10g %.10g", s.t, d.D, d.phi);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) std::fprintf(diag, " %.10g", d.S_mem(i, j));
    std::fprintf(diag, " %.10g %.10g %.10g %.10g\n", d.vy, d.v_slip, d.area, d.volume);
    std::fflush(diag);
    std::printf("t = %g: %s\n", s.t, name.c_str());
    std::fflush(stdout);
  }
  std::fclose(diag);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage =
      "usage: ft_held_front CASE.toml OUTPREFIX T1 [T2 ...] [--set TABLE.KEY=V ...] [--slip-correction]";
  std::vector<double> times;
  std::vector<std::string> sets;
  bool slip = false;
  Case c;
  try {
    if (argc < 4) throw std::invalid_argument(usage);
    for (int i = 3; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--set") {
        if (i + 1 >= argc) throw std::invalid_argument("--set needs TABLE.KEY=V");
        sets.push_back(argv[++i]);
      } else if (a == "--slip-correction") {
        slip = true;
      } else {
        times.push_back(parse_time(a));
        if (times.size() > 1 && !(times.back() > times[times.size() - 2]))
          throw std::invalid_argument("times must increase, got " + a + " after " +
                                      time_tag(times[times.size() - 2]));
      }
    }
    if (times.empty()) throw std::invalid_argument("no output time given");
    c = load_case(argv[1], sets);
    if (const std::string why = slip ? ft::slip_correction_refusal(c) : ""; !why.empty())
      throw std::invalid_argument("--slip-correction: " + why);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ft_held_front: %s\n", e.what());
    return 2;
  }
  try {
    return run(c, argv[2], times, slip);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ft_held_front: %s\n", e.what());
    return 1;
  }
}
