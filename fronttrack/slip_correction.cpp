#include "slip_correction.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <utility>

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

SlipCorrection::SlipCorrection(const Points& reference, std::vector<Triangle> tri, double spacing,
                               double mu, Kernel k)
    : tri_(std::move(tri)), sigma_(spacing), c_(spacing * sheet_slip_mean(k) / (2.0 * mu)) {
  if (!(spacing > 0.0) || !(mu > 0.0))
    throw std::invalid_argument("SlipCorrection: need a positive spacing and viscosity");
  const double r2 = 16.0 * sigma_ * sigma_;
  neighbours_.resize(reference.size());
  for (std::size_t i = 0; i < reference.size(); ++i)
    for (std::size_t j = 0; j < reference.size(); ++j)
      if ((reference[i] - reference[j]).squaredNorm() < r2) neighbours_[i].push_back(static_cast<int>(j));
}

Points SlipCorrection::smoothed_tangential_load(const Points& X, const Points& F) const {
  if (X.size() != neighbours_.size() || F.size() != X.size())
    throw std::invalid_argument("SlipCorrection: X and F must have one entry per node");
  std::vector<double> A(X.size(), 0.0);
  Points n(X.size(), Vec3::Zero());
  for (const auto& t : tri_) {
    const Vec3 n2 = (X[t[1]] - X[t[0]]).cross(X[t[2]] - X[t[0]]);
    const double a3 = n2.norm() / 6.0;
    for (int m = 0; m < 3; ++m) {
      A[t[m]] += a3;
      n[t[m]] += n2;
    }
  }
  Points ft(X.size());
  for (std::size_t i = 0; i < X.size(); ++i) {
    n[i].normalize();
    const Vec3 f = F[i] / A[i];
    ft[i] = f - f.dot(n[i]) * n[i];
  }
  Points out(X.size());
  const double inv2s2 = 0.5 / (sigma_ * sigma_);
  for (std::size_t i = 0; i < X.size(); ++i) {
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

void SlipCorrection::add(const Points& X, const Points& F, Points& U) const {
  if (U.size() != X.size()) throw std::invalid_argument("SlipCorrection: U must have one entry per node");
  const Points fs = smoothed_tangential_load(X, F);
  for (std::size_t i = 0; i < X.size(); ++i) U[i] += c_ * fs[i];
}

}  // namespace caps::ft
