// bem_shape_velocity: the boundary-element velocity of a given membrane shape. The membrane
// nodes X (one "x y z" line per node, in the case's mesh order, e.g. a front of ft_held_front)
// are loaded at the case's reference mesh; the tool writes, per node, the nodal force F on the
// fluid and the fluid velocity u the single layer (λ = 1) or the second-kind equation (λ ≠ 1)
// gives there (bem/dynamics.hpp):
//   bem_shape_velocity CASE.toml POSITIONS.txt OUT.txt [--set TABLE.KEY=V ...]
// OUT.txt: "ux uy uz Fx Fy Fz" per node. Used to compare the front tracking's interpolated
// membrane velocity with the BEM's on the same shape (validation/ft/tangential_velocity.py).
// Exit 2 for bad arguments, a bad case file or a positions file that does not fit the mesh; 1
// for a failure during the evaluation.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynamics.hpp"
#include "io/case_file.hpp"

using namespace caps;

namespace {

Points read_points(const std::string& name, std::size_t expected) {
  std::ifstream in(name);
  if (!in) throw std::invalid_argument("cannot read " + name);
  Points X;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream s(line);
    double x, y, z;
    std::string rest;
    if (!(s >> x >> y >> z) || (s >> rest) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw std::invalid_argument(name + ": line " + std::to_string(X.size() + 1) +
                                  " is not three finite numbers");
    X.emplace_back(x, y, z);
  }
  if (X.size() != expected)
    throw std::invalid_argument(name + ": " + std::to_string(X.size()) + " nodes, the case's mesh has " +
                                std::to_string(expected));
  return X;
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage = "usage: bem_shape_velocity CASE.toml POSITIONS.txt OUT.txt [--set TABLE.KEY=V ...]";
  std::vector<std::string> sets;
  Case c;
  try {
    if (argc < 4) throw std::invalid_argument(usage);
    for (int i = 4; i < argc; ++i) {
      if (std::string(argv[i]) != "--set" || i + 1 >= argc)
        throw std::invalid_argument(std::string("unexpected argument '") + argv[i] + "' (" + usage + ")");
      sets.push_back(argv[++i]);
    }
    c = load_case(argv[1], sets);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bem_shape_velocity: %s\n", e.what());
    return 2;
  }
  try {
    const bem::Dynamics d(c);
    Points X;
    try {
      X = read_points(argv[2], d.mesh().x.size());
      if (c.flow.wall)
        for (const auto& x : X)
          if (!(x.y() > 0.0))
            throw std::invalid_argument(std::string(argv[2]) + ": a node is not above the wall (y ≤ 0)");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bem_shape_velocity: %s\n", e.what());
      return 2;
    }
    bem::Evaluation e;
    d.evaluate(X, e);
    FILE* f = std::fopen(argv[3], "w");
    if (!f) throw std::runtime_error(std::string("cannot write ") + argv[3]);
    for (std::size_t n = 0; n < X.size(); ++n)
      std::fprintf(f, "%.17g %.17g %.17g %.17g %.17g %.17g\n", e.u[n].x(), e.u[n].y(), e.u[n].z(),
                   e.F[n].x(), e.F[n].y(), e.F[n].z());
    std::fclose(f);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bem_shape_velocity: %s\n", e.what());
    return 1;
  }
}
