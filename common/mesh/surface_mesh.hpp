#pragma once
// A closed triangulated surface: current node positions, triangles and the connectivity both
// solvers need (node -> incident triangles, unique edges, one-ring neighbours).
#include <stdexcept>
#include <string>

#include "types.hpp"

namespace caps {

struct Incidence {
  int tri;    // triangle index
  int local;  // position 0..2 of the node inside that triangle
};

class SurfaceMesh {
 public:
  SurfaceMesh() = default;
  SurfaceMesh(Points x, std::vector<Triangle> tri);

  Points x;                                     // node positions (current configuration)
  std::vector<Triangle> tri;

  int num_nodes() const { return static_cast<int>(x.size()); }
  int num_triangles() const { return static_cast<int>(tri.size()); }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  int euler_characteristic() const { return num_nodes() - num_edges() + num_triangles(); }

  const std::vector<std::array<int, 2>>& edges() const { return edges_; }
  const std::vector<Incidence>& incident(int node) const { return incident_[node]; }
  const std::vector<int>& neighbours(int node) const { return neighbours_[node]; }

  // True when every interior edge is traversed once in each direction (consistent orientation).
  bool consistently_oriented() const;

 private:
  void build_connectivity();
  std::vector<std::array<int, 2>> edges_;
  std::vector<std::vector<Incidence>> incident_;
  std::vector<std::vector<int>> neighbours_;
};

}  // namespace caps
