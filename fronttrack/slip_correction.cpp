#include "slip_correction.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "mesh/geometry.hpp"

namespace caps::ft {

double sheet_slip_sum(Kernel k, double u) {
  // Any whole shift of the position gives the same weights; 10 keeps i0 positive.
  const Stencil1D s = stencil1d(10.0 + u, k);
  const int W = support(k);
  double sum = 0.0;
  for (int i = 0; i < W; ++i)
    for (int j = 0; j < W; ++j) sum += s.w[i] * s.w[j] * std::abs(i - j);
  return sum;
}

double sheet_slip_mean(Kernel k, int samples) {
  if (samples < 1) throw std::invalid_argument("sheet_slip_mean: samples must be positive");
  double sum = 0.0;
  for (int q = 0; q < samples; ++q) sum += sheet_slip_sum(k, (q + 0.5) / samples);
  return sum / samples;
}

double sheet_slip(Kernel k, double spacing, double mu) {
  if (!(spacing > 0.0) || !(mu > 0.0))
    throw std::invalid_argument("sheet_slip: need a positive spacing and viscosity");
  return spacing * sheet_slip_mean(k) / (2.0 * mu);
}

SlipCorrection::SlipCorrection(const SurfaceMesh& reference, double spacing, double mu, Kernel k)
    : mesh_(reference), sigma_(spacing), c_(sheet_slip(k, spacing, mu)) {
  const Points& X = reference.x;
  const double r2 = 16.0 * sigma_ * sigma_;
  neighbours_.resize(X.size());
  for (std::size_t i = 0; i < X.size(); ++i)
    for (std::size_t j = 0; j < X.size(); ++j)
      if ((X[i] - X[j]).squaredNorm() < r2) neighbours_[i].push_back(static_cast<int>(j));
}

Points SlipCorrection::smoothed_tangential_load(const Points& X, const Points& F) const {
  if (X.size() != neighbours_.size() || F.size() != X.size())
    throw std::invalid_argument("SlipCorrection: X and F must have one entry per node");
  const std::vector<double> A = node_areas(mesh_, X);
  const Points n = node_normals(mesh_, X);
  Points ft(X.size());
  const int nn = static_cast<int>(X.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nn; ++i) {
    const Vec3 f = F[i] / A[i];
    ft[i] = f - f.dot(n[i]) * n[i];
  }
  Points out(X.size());
  const double inv2s2 = 0.5 / (sigma_ * sigma_);
  // Each node sums its own neighbours in a fixed order: the same bits for any thread count.
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nn; ++i) {
    Vec3 sum = Vec3::Zero();
    double wsum = 0.0;
    for (int j : neighbours_[i]) {
      const double w = A[j] * std::exp(-inv2s2 * (X[i] - X[j]).squaredNorm());
      sum += w * ft[j];
      wsum += w;
    }
    const Vec3 fs = sum / wsum;
    out[i] = fs - fs.dot(n[i]) * n[i];
  }
  return out;
}

Points SlipCorrection::velocity(const Points& X, const Points& F) const {
  Points W = smoothed_tangential_load(X, F);
  for (Vec3& w : W) w *= c_;
  return W;
}

void SlipCorrection::add(const Points& X, const Points& F, Points& U) const {
  if (U.size() != X.size()) throw std::invalid_argument("SlipCorrection: U must have one entry per node");
  const Points W = velocity(X, F);
  for (std::size_t i = 0; i < X.size(); ++i) U[i] += W[i];
}

}  // namespace caps::ft
