#include "singular_quadrature.hpp"

#include <gsl/gsl_integration.h>

#include <map>
#include <mutex>
#include <stdexcept>

namespace caps::bem {

const std::vector<DuffyPoint>& duffy_rule(int n) {
  static std::map<int, std::vector<DuffyPoint>> cache;
  static std::mutex mtx;
  std::lock_guard<std::mutex> lock(mtx);
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  if (n < 1 || n > 64) throw std::invalid_argument("duffy_rule: order out of range");
  gsl_integration_glfixed_table* t = gsl_integration_glfixed_table_alloc(n);
  std::vector<double> xs(n), ws(n);
  for (int i = 0; i < n; ++i) gsl_integration_glfixed_point(0.0, 1.0, i, &xs[i], &ws[i], t);
  gsl_integration_glfixed_table_free(t);
  std::vector<DuffyPoint> rule;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = xs[i], v = xs[j];
      // y = x₀ + u(x₁ − x₀) + uv(x₂ − x₁) = (1 − u) x₀ + u(1 − v) x₁ + uv x₂
      rule.push_back({u * (1.0 - v), u * v, ws[i] * ws[j] * u});
    }
  return cache.emplace(n, std::move(rule)).first->second;
}

}  // namespace caps::bem
