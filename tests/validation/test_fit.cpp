// Fits of validation/analysis/fit.hpp on synthetic data with known parameters and known noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "fit.hpp"
#include "theory/theory.hpp"

using namespace caps;
using namespace caps::analysis;

namespace {

std::vector<double> inverse_heights() {  // a/h at h/a = 1.5 .. 3.5
  std::vector<double> x;
  for (double h = 1.5; h <= 3.5 + 1e-12; h += 0.25) x.push_back(1.0 / h);
  return x;
}

}  // namespace

TEST(PowerLawFit, RecoversExactExponent) {
  const auto x = inverse_heights();
  std::vector<double> y;
  for (double v : x) y.push_back(0.065 * std::pow(v, 1.35));
  const FitResult f = fit_power_law(x, y);
  ASSERT_TRUE(f.converged) << f.message;
  EXPECT_NEAR(f.p[0], 0.065, 1e-9);
  EXPECT_NEAR(f.p[1], 1.35, 1e-8);
  EXPECT_LT(f.ci95[1], 1e-6);  // no noise, no width
  EXPECT_EQ(f.dof, static_cast<int>(x.size()) - 2);
}

// Additive Gaussian noise of known σ: the exponent is unbiased, the reported standard error
// matches the spread over realisations, the 95% intervals cover the truth 95% of the time, and
// √(χ²/dof) estimates σ.
TEST(PowerLawFit, ConfidenceIntervalsMatchKnownNoise) {
  const auto x = inverse_heights();
  const double c = 0.1, n = 2.0, sigma = 1e-3;  // 2-8% of V over the range
  std::mt19937 rng(12345);
  std::normal_distribution<double> noise(0.0, sigma);
  const int trials = 500;
  double sum_n = 0, sum_n2 = 0, sum_se = 0, sum_s2 = 0;
  int covered = 0, covered_known = 0;
  for (int k = 0; k < trials; ++k) {
    std::vector<double> y;
    for (double v : x) y.push_back(c * std::pow(v, n) + noise(rng));
    const FitResult f = fit_power_law(x, y);
    ASSERT_TRUE(f.converged) << f.message;
    sum_n += f.p[1];
    sum_n2 += f.p[1] * f.p[1];
    sum_se += f.std_error[1];
    sum_s2 += f.sigma * f.sigma;
    covered += std::abs(f.p[1] - n) <= f.ci95[1];
    const FitResult g = fit_power_law(x, y, sigma);
    covered_known += std::abs(g.p[1] - n) <= g.ci95[1];
  }
  const double mean = sum_n / trials, spread = std::sqrt(sum_n2 / trials - mean * mean);
  EXPECT_NEAR(mean, n, 4 * spread / std::sqrt(trials));
  // E[s] < σ for dof = 7 (c4 ≈ 0.96); the spread itself is known to ≈ 3% at 500 trials.
  EXPECT_NEAR(sum_se / trials / spread, 1.0, 0.12);
  EXPECT_NEAR(sum_s2 / trials / (sigma * sigma), 1.0, 0.12);  // sd of the mean ≈ 0.024
  // Binomial sd of the coverage at 500 trials is 0.0097: 3 sd either side of 0.95.
  EXPECT_NEAR(covered / double(trials), 0.95, 0.03);
  EXPECT_NEAR(covered_known / double(trials), 0.95, 0.03);
}

TEST(PowerLawFit, RejectsBadInput) {
  const std::vector<double> x{0.5, 0.4}, y{0.1, 0.05};
  EXPECT_THROW(fit_power_law(x, y), std::invalid_argument);  // 2 points, 2 parameters
  const std::vector<double> x3{0.5, 0.4, 0.3}, y3{0.1, -0.05, 0.02};
  EXPECT_THROW(fit_power_law(x3, y3), std::invalid_argument);  // V ≤ 0 has no power law
}

// (4.19) with β = 0.2 and 3% relative noise: β within its interval, interval of the right size.
TEST(ViscosityRatioFit, RecoversBeta) {
  const std::vector<double> lambda{1, 2, 3, 5, 7};
  std::vector<double> v;
  for (double l : lambda) v.push_back(theory::viscosity_ratio_correction(0.04, 0.2, l));
  FitResult f = fit_viscosity_ratio(lambda, v);
  ASSERT_TRUE(f.converged) << f.message;
  EXPECT_NEAR(f.p[0], 0.04, 1e-10);
  EXPECT_NEAR(f.p[1], 0.2, 1e-8);

  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 5e-4);
  int covered = 0;
  const int trials = 400;
  for (int k = 0; k < trials; ++k) {
    std::vector<double> w;
    for (double x : v) w.push_back(x + noise(rng));
    f = fit_viscosity_ratio(lambda, w);
    covered += std::abs(f.p[1] - 0.2) <= f.ci95[1];
  }
  EXPECT_NEAR(covered / double(trials), 0.95, 0.035);  // binomial sd 0.011
}

// ε_cr of (4.18) from synthetic correlation data at the paper's ε and h.
TEST(CriticalCapillaryFit, RecoversEpsCr) {
  std::vector<double> e, h, v;
  for (double eps : {0.05, 0.1, 0.2, 0.3, 0.45, 0.6})
    for (double hh : {1.5, 2.0, 3.0}) {
      e.push_back(eps);
      h.push_back(hh);
      v.push_back(theory::capsule_lateral_velocity(eps, hh, 0.14, 0.0));
    }
  FitResult f = fit_critical_capillary(e, h, v, false);
  ASSERT_TRUE(f.converged) << f.message;
  EXPECT_NEAR(f.p[0], 0.14, 1e-6);

  v.clear();  // with the paper's intercept as well
  for (std::size_t i = 0; i < e.size(); ++i)
    v.push_back(theory::capsule_lateral_velocity(e[i], h[i], 0.16, 0.021));
  f = fit_critical_capillary(e, h, v, true);
  ASSERT_TRUE(f.converged) << f.message;
  EXPECT_NEAR(f.p[0], 0.16, 1e-6);
  EXPECT_NEAR(f.p[1], 0.021, 1e-8);
}
