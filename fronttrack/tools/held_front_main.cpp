// ft_held_front: holds a capsule at its case's h0 as `ftcapsule run` does in quasi-steady mode
// (FrontSolver::hold_height, the automatic step) and writes the front's node positions at the
// given times, for the membrane's state under a long hold (validation/ft/membrane_state.py):
//   ft_held_front CASE.toml OUTPREFIX T1 [T2 ...] [--set TABLE.KEY=V ...]
// writes OUTPREFIX_tri.txt (triangles, node indices), OUTPREFIX_t0.txt (the reference mesh: the
// undeformed sphere) and OUTPREFIX_t<T>.txt (x y z per node, unwrapped: the front's own
// coordinates). A diagnostic tool: no diagnostics.h5, no checkpoint, no steadiness test.
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "front_solver.hpp"
#include "io/case_file.hpp"

using namespace caps;

namespace {

void write_points(const std::string& name, const Points& X) {
  FILE* f = std::fopen(name.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + name);
  for (const auto& x : X) std::fprintf(f, "%.17g %.17g %.17g\n", x.x(), x.y(), x.z());
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 4) {
    std::fprintf(stderr, "usage: ft_held_front CASE.toml OUTPREFIX T1 [T2 ...] [--set TABLE.KEY=V ...]\n");
    return 2;
  }
  std::vector<double> times;
  std::vector<std::string> sets;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--set" && i + 1 < argc) sets.push_back(argv[++i]);
    else times.push_back(std::stod(a));
  }
  Case c = load_case(argv[1], sets);
  ft::FrontSolver s(c);
  s.hold_height(true);
  const std::string prefix = argv[2];
  {
    FILE* f = std::fopen((prefix + "_tri.txt").c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + prefix + "_tri.txt");
    for (const auto& t : s.mesh().tri) std::fprintf(f, "%d %d %d\n", t[0], t[1], t[2]);
    std::fclose(f);
  }
  write_points(prefix + "_t0.txt", s.X);
  for (double T : times) {
    while (s.t < T - 1e-9 * T) s.step(std::min(s.automatic_dt(), T - s.t));
    write_points(prefix + "_t" + std::to_string(static_cast<long>(T)) + ".txt", s.X);
    std::printf("t = %g: %s_t%ld.txt\n", s.t, prefix.c_str(), static_cast<long>(T));
    std::fflush(stdout);
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "ft_held_front: %s\n", e.what());
  return 1;
}
