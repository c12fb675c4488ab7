#pragma once
// Nonlinear least squares (GSL gsl_multifit_nlinear, trust region with Levenberg–Marquardt
// steps, finite-difference Jacobian) and the fits of the paper's §4.5–4.6: power laws in a/h,
// the ε_cr of the correlation (4.18) and the β of (4.19).
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace caps::analysis {

struct FitResult {
  std::vector<double> p;       // best-fit parameters
  std::vector<double> std_error;  // standard errors: √diag(cov)
  std::vector<double> ci95;    // 95% half-widths: t_{0.975,dof} · std_error (normal quantile with known σ)
  double chi2 = 0.0;           // sum of squared residuals
  int dof = 0;                 // points − parameters
  double sigma = 0.0;          // the σ used: given, or √(χ²/dof) estimated from the residuals
  bool converged = false;
  std::size_t iterations = 0;
  std::string message;  // empty on success
};

// Residual model: value of point i for parameters p.
using Model = std::function<double(std::size_t i, std::span<const double> p)>;

// Fits y_i ≈ f(i, p) from p0. sigma > 0: known, equal noise σ of every y_i (the covariance is
// σ²(JᵀJ)⁻¹); sigma = 0: σ is estimated as √(χ²/dof). Needs more points than parameters.
FitResult fit_nonlinear(const Model& f, std::span<const double> y, std::vector<double> p0,
                        double sigma = 0.0);

// y = c xⁿ, p = {c, n}; started from the straight line through (ln x, ln y). x, y > 0.
FitResult fit_power_law(std::span<const double> x, std::span<const double> y,
                        double sigma = 0.0);

// (4.19): V = V₁ e^{−β(λ−1)}, p = {V₁, β}; started from the line through (λ − 1, ln V).
FitResult fit_viscosity_ratio(std::span<const double> lambda, std::span<const double> v,
                              double sigma = 0.0);

// (4.18) with its coefficients 0.65, 0.02, 0.6 and 1.35, fitted for p = {ε_cr, intercept}
// (fit_intercept) or p = {ε_cr} with the given intercept. The start is the best of a scan of
// ε_cr over [0.05, 0.5] (the model is only piecewise smooth in ε_cr).
FitResult fit_critical_capillary(std::span<const double> eps, std::span<const double> h,
                                 std::span<const double> v, bool fit_intercept,
                                 double intercept = 0.0);

}  // namespace caps::analysis
