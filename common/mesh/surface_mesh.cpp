#include "mesh/surface_mesh.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace caps {

SurfaceMesh::SurfaceMesh(Points xs, std::vector<Triangle> ts) : x(std::move(xs)), tri(std::move(ts)) {
  for (const auto& t : tri)
    for (int v : t)
      if (v < 0 || v >= num_nodes()) throw std::invalid_argument("SurfaceMesh: triangle node index out of range");
  build_connectivity();
}

void SurfaceMesh::build_connectivity() {
  incident_.assign(x.size(), {});
  neighbours_.assign(x.size(), {});
  edges_.clear();
  for (int t = 0; t < num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) incident_[tri[t][k]].push_back({t, k});
  for (int t = 0; t < num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      int a = tri[t][k], b = tri[t][(k + 1) % 3];
      if (a < b) edges_.push_back({a, b});
      else {
        // Boundary edges (open meshes) appear only once; keep them too.
        bool paired = false;
        for (const auto& inc : incident_[b]) {
          const auto& u = tri[inc.tri];
          if (u[(inc.local + 1) % 3] == a) { paired = true; break; }
        }
        if (!paired) edges_.push_back({b, a});
      }
    }
  for (const auto& e : edges_) {
    neighbours_[e[0]].push_back(e[1]);
    neighbours_[e[1]].push_back(e[0]);
  }
}

bool SurfaceMesh::consistently_oriented() const {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : tri)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, n] : directed) {
    if (n != 1) return false;
    if (directed.find({e.second, e.first}) == directed.end()) return false;  // closed surface
  }
  return true;
}

}  // namespace caps
