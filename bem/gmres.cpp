#include "gmres.hpp"

#include <algorithm>
#include <cmath>

namespace caps::bem {

namespace {
double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}
}  // namespace

GmresResult gmres(const LinearOperator& A, const std::vector<double>& b, std::vector<double>& x,
                  const GmresOptions& opt) {
  const std::size_t n = b.size();
  if (x.size() != n) x.assign(n, 0.0);
  GmresResult res;
  const double bnorm = std::sqrt(dot(b, b));
  if (bnorm == 0.0) {
    x.assign(n, 0.0);
    res.converged = true;
    return res;
  }
  const int m = opt.restart;
  std::vector<std::vector<double>> V(m + 1, std::vector<double>(n));
  std::vector<std::vector<double>> H(m + 1, std::vector<double>(m, 0.0));  // H[i][k]
  std::vector<double> cs(m), sn(m), g(m + 1), w(n), r(n);
  for (;;) {
    A(x, w);
    for (std::size_t i = 0; i < n; ++i) r[i] = b[i] - w[i];
    const double beta = std::sqrt(dot(r, r));
    res.residual = beta / bnorm;
    if (res.residual <= opt.tol) {
      res.converged = true;
      return res;
    }
    if (res.iterations >= opt.max_iter) return res;
    for (std::size_t i = 0; i < n; ++i) V[0][i] = r[i] / beta;
    std::fill(g.begin(), g.end(), 0.0);
    g[0] = beta;
    int k = 0;
    for (; k < m && res.iterations < opt.max_iter; ++k) {
      A(V[k], w);
      ++res.iterations;
      for (int i = 0; i <= k; ++i) {  // modified Gram–Schmidt
        H[i][k] = dot(w, V[i]);
        for (std::size_t l = 0; l < n; ++l) w[l] -= H[i][k] * V[i][l];
      }
      H[k + 1][k] = std::sqrt(dot(w, w));
      if (H[k + 1][k] > 0.0)
        for (std::size_t l = 0; l < n; ++l) V[k + 1][l] = w[l] / H[k + 1][k];
      for (int i = 0; i < k; ++i) {  // previous rotations on the new column
        const double t = cs[i] * H[i][k] + sn[i] * H[i + 1][k];
        H[i + 1][k] = -sn[i] * H[i][k] + cs[i] * H[i + 1][k];
        H[i][k] = t;
      }
      const double d = std::hypot(H[k][k], H[k + 1][k]);
      if (d == 0.0) break;  // singular operator on the Krylov space: keep the cycle's k columns
      cs[k] = H[k][k] / d;
      sn[k] = H[k + 1][k] / d;
      H[k][k] = d;
      H[k + 1][k] = 0.0;
      g[k + 1] = -sn[k] * g[k];
      g[k] = cs[k] * g[k];
      if (std::abs(g[k + 1]) <= opt.tol * bnorm) {
        ++k;
        break;
      }
    }
    // x += V_k y with H y = g (upper triangular, k × k).
    std::vector<double> y(k);
    for (int i = k - 1; i >= 0; --i) {
      double s = g[i];
      for (int j = i + 1; j < k; ++j) s -= H[i][j] * y[j];
      y[i] = s / H[i][i];
    }
    for (int i = 0; i < k; ++i)
      for (std::size_t l = 0; l < n; ++l) x[l] += y[i] * V[i][l];
  }
}

}  // namespace caps::bem
