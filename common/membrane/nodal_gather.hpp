#pragma once
// Race-free assembly of per-element nodal contributions: elements write their own slots, then
// each node sums its incident slots in a fixed order. The sum is therefore identical for any
// thread count (the scatter pattern of a shared node array would race or need atomics).
#include <array>
#include <vector>

#include "mesh/surface_mesh.hpp"

namespace caps {

inline void gather_nodal(const std::vector<std::vector<Incidence>>& incident,
                         const std::vector<std::array<Vec3, 3>>& element, Points& F) {
  const int nn = static_cast<int>(incident.size());
  F.resize(nn);
#pragma omp parallel for schedule(static)
  for (int n = 0; n < nn; ++n) {
    Vec3 s = Vec3::Zero();
    for (const auto& inc : incident[n]) s += element[inc.tri][inc.local];
    F[n] = s;
  }
}

}  // namespace caps
