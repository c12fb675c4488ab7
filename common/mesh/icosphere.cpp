#include "mesh/icosphere.hpp"

#include <cmath>
#include <string>
#include <unordered_map>

namespace caps {

SurfaceMesh icosphere(int level, double radius, const Vec3& centre) {
  if (level < 0 || level > kMaxMeshLevel)
    throw std::invalid_argument("icosphere: level " + std::to_string(level) + " outside [0, " +
                                std::to_string(kMaxMeshLevel) + "]");
  if (!(radius > 0)) throw std::invalid_argument("icosphere: radius must be positive");
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  Points x = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
              {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  for (auto& v : x) v.normalize();
  std::vector<Triangle> t = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                             {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                             {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                             {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::unordered_map<long long, int> mid;
    auto midpoint = [&](int a, int b) {
      long long key = static_cast<long long>(std::min(a, b)) << 32 | std::max(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      x.push_back((x[a] + x[b]).normalized());
      int id = static_cast<int>(x.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<Triangle> t2;
    t2.reserve(4 * t.size());
    for (const auto& f : t) {
      int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      t2.push_back({f[0], ab, ca});
      t2.push_back({f[1], bc, ab});
      t2.push_back({f[2], ca, bc});
      t2.push_back({ab, bc, ca});
    }
    t.swap(t2);
  }
  for (auto& v : x) v = centre + radius * v;
  return SurfaceMesh(std::move(x), std::move(t));
}

}  // namespace caps
