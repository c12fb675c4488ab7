#include "rkc.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "io/solver_error.hpp"

namespace caps::bem {

namespace {

double norm2(const Points& a) {
  double s = 0;
  for (const auto& v : a) s += v.squaredNorm();
  return std::sqrt(s);
}

constexpr int kRhoIterations = 50;

}  // namespace

Rkc::Eval rhs_only(std::function<void(const Points&, Points&)> f) {
  return [f = std::move(f)](const Points& x, Evaluation& e) {
    e.x = x;
    f(x, e.w);
  };
}

Rkc::Rkc(Eval eval, double tolerance, double scale, double h0, int max_stages)
    : eval_(std::move(eval)), tol_(tolerance), scale_(scale), h_(h0), h0_(h0),
      max_stages_(std::max(2, max_stages)) {}

// Nonlinear power method (rkcrho of Sommeijer et al.): v ← x + δ (w(v) − w(x))/|w(v) − w(x)|,
// σ = |w(v) − w(x)|/δ with δ = |x| √u, until σ changes by < 1%; ρ = 1.2 σ, likelier an upper
// bound. The start is the last eigenvector (first: w itself).
void Rkc::estimate_rho(const Evaluation& e) {
  const Points& y = e.x;
  const std::size_t n = y.size();
  if (v_.size() != n) v_ = e.w;
  const double dy = std::max(norm2(y), 1.0) * std::sqrt(std::numeric_limits<double>::epsilon());
  double vn = norm2(v_);
  if (vn == 0) {  // a state at rest: any direction
    for (std::size_t k = 0; k < n; ++k) v_[k] = Vec3(1.0, -0.5, 0.25) * (1.0 + static_cast<double>(k % 7));
    vn = norm2(v_);
  }
  Points v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = y[k] + v_[k] * (dy / vn);
  double sigma = 0, sigma_max = 0;
  work_.u = e.u;
  for (int it = 1; it <= kRhoIterations; ++it) {
    eval_(v, work_);
    ++stats_.evaluations, ++stats_.rho_evaluations;
    Points& d = work_.w;
    for (std::size_t k = 0; k < n; ++k) d[k] -= e.w[k];
    const double df = norm2(d);
    const double sigma_last = sigma;
    sigma = df / dy;
    sigma_max = std::max(sigma_max, sigma);
    if (it >= 2 && std::abs(sigma - sigma_last) <= 0.01 * std::max(sigma, 1.0)) break;
    if (it == kRhoIterations) sigma = sigma_max;  // not settled: the largest seen
    if (df > 0)
      for (std::size_t k = 0; k < n; ++k) v[k] = y[k] + d[k] * (dy / df);
    else
      v[it % n] = 2 * y[it % n] - v[it % n];  // no response: flip a node
  }
  for (std::size_t k = 0; k < n; ++k) v_[k] = v[k] - y[k];
  stats_.rho = 1.2 * sigma;
  ++stats_.rho_estimates;
}

// The RKC stage recursion (Chebyshev polynomials T_j of the first kind at w₀, damping 2/13):
//   Y₁ = Y₀ + μ̃₁ Δt w₀,  Yⱼ = (1 − μⱼ − νⱼ) Y₀ + μⱼ Yⱼ₋₁ + νⱼ Yⱼ₋₂ + μ̃ⱼ Δt (w(Yⱼ₋₁) − aⱼ₋₁ w₀),
// with bⱼ = T″ⱼ/T′ⱼ², aⱼ = 1 − bⱼ Tⱼ, μⱼ = 2w₀bⱼ/bⱼ₋₁, νⱼ = −bⱼ/bⱼ₋₂, μ̃ⱼ = μⱼ w₁/w₀.
void Rkc::stages(const Evaluation& e, double h, int s, Evaluation& out) {
  const Points &yn = e.x, &fn = e.w;
  const std::size_t n = yn.size();
  const double w0 = 1.0 + 2.0 / (13.0 * s * s);
  const double t1 = w0 * w0 - 1.0, t2 = std::sqrt(t1), arg = s * std::log(w0 + t2);
  const double w1 = std::sinh(arg) * t1 / (std::cosh(arg) * s * t2 - w0 * std::sinh(arg));
  double bjm1 = 1.0 / (4.0 * w0 * w0), bjm2 = bjm1;
  y2_.x = yn;
  y1_.x.resize(n);
  const double mus1 = w1 * bjm1;
  for (std::size_t k = 0; k < n; ++k) y1_.x[k] = yn[k] + h * mus1 * fn[k];
  double zjm1 = w0, zjm2 = 1, dzjm1 = 1, dzjm2 = 0, d2zjm1 = 0, d2zjm2 = 0;
  work_.u = e.u;
  Points yj(n);
  for (int j = 2; j <= s; ++j) {
    const double zj = 2 * w0 * zjm1 - zjm2, dzj = 2 * w0 * dzjm1 - dzjm2 + 2 * zjm1;
    const double d2zj = 2 * w0 * d2zjm1 - d2zjm2 + 4 * dzjm1;
    const double bj = d2zj / (dzj * dzj), ajm1 = 1 - zjm1 * bjm1;
    const double mu = 2 * w0 * bj / bjm1, nu = -bj / bjm2, mus = mu * w1 / w0;
    eval_(y1_.x, work_);
    for (std::size_t k = 0; k < n; ++k)
      yj[k] = mu * y1_.x[k] + nu * y2_.x[k] + (1 - mu - nu) * yn[k] + h * mus * (work_.w[k] - ajm1 * fn[k]);
    std::swap(y2_.x, y1_.x);
    std::swap(y1_.x, yj);
    zjm2 = zjm1, zjm1 = zj, dzjm2 = dzjm1, dzjm1 = dzj, d2zjm2 = d2zjm1, d2zjm1 = d2zj;
    bjm2 = bjm1, bjm1 = bj;
  }
  out.u = work_.u;
  eval_(y1_.x, out);
}

double Rkc::error_norm(const Evaluation& e, const Evaluation& next, double h) const {
  double sum = 0;
  for (std::size_t k = 0; k < e.x.size(); ++k)
    sum += (0.8 * (e.x[k] - next.x[k]) + 0.4 * h * (e.w[k] + next.w[k])).squaredNorm();
  const double err = std::sqrt(sum / (3.0 * static_cast<double>(e.x.size()))) / (tol_ * scale_);
  return std::isfinite(err) ? err : std::numeric_limits<double>::infinity();
}

double Rkc::step(Evaluation& e, double h_max) {
  bool fresh = false;
  if (since_rho_ < 0 || since_rho_ >= kRhoInterval) {
    estimate_rho(e);
    since_rho_ = 0, fresh = true;
  }
  Evaluation next;
  int refused = 0;
  for (;;) {
    double h = std::min(h_, h_max);
    bool cut = h_ > h_max;  // shortened to land on h_max (an output time)
    const double rho = stats_.rho;
    int s = 1 + static_cast<int>(std::sqrt(1.0 + 1.54 * h * rho));
    if (s > max_stages_) {  // stability caps the step: Δt ρ ≤ (s² − 1)/1.54
      s = max_stages_;
      h = (s * s - 1.0) / (1.54 * rho);
      cut = false;
    }
    s = std::max(s, 2);
    stages(e, h, s, next);
    stats_.evaluations += s;
    const double err = error_norm(e, next, h);
    if (err <= 1.0 && accept_ && refused < kUnstableRetries && !accept_(e, next, h)) {
      ++stats_.refused, ++refused;
      h_ = 0.5 * h;
      if (!fresh) {  // ρ may have grown since the last estimate
        estimate_rho(e);
        since_rho_ = 0, fresh = true;
      }
      continue;
    }
    if (err <= 1.0) {
      // Step controller of RKC: with the previous step's error (h_old, err_old) when known.
      double fac = 10.0;
      if (h_old_ == 0) {
        const double c = std::cbrt(err);
        if (0.8 < fac * c) fac = 0.8 / c;
      } else {
        const double a = 0.8 * h * std::cbrt(err_old_), b = h_old_ * std::pow(err, 2.0 / 3.0);
        if (a < fac * b) fac = a / b;
      }
      const double h_new = std::max(0.1, fac) * h;
      h_ = cut ? std::max(h_new, h_) : h_new;  // a cut step does not shrink the next one
      h_old_ = h, err_old_ = err;
      std::swap(e, next);
      ++stats_.steps, ++since_rho_;
      stats_.max_stages = std::max(stats_.max_stages, s);
      return h;
    }
    ++stats_.rejected;
    h_ = std::isfinite(err) ? 0.8 * h / std::cbrt(err) : 0.1 * h;
    if (!fresh) {  // the stiffness may have grown: measure it again
      estimate_rho(e);
      since_rho_ = 0, fresh = true;
    }
    if (!(h_ >= kMinStepFraction * h0_)) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "the adaptive step collapsed to %.3g (error %.3g × the "
                    "tolerance): the run went unstable", h_, err);
      throw SolverError(buf);
    }
  }
}

}  // namespace caps::bem
