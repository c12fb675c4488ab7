#include "fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "theory/theory.hpp"

namespace caps::analysis {

namespace {

struct Data {
  const Model* f;
  std::span<const double> y;
};

int residuals(const gsl_vector* p, void* params, gsl_vector* r) {
  const auto* d = static_cast<const Data*>(params);
  const std::span<const double> pv(p->data, p->size);  // stride 1 for a vector GSL allocated
  for (std::size_t i = 0; i < d->y.size(); ++i) {
    const double v = (*d->f)(i, pv) - d->y[i];
    if (!std::isfinite(v)) return GSL_EDOM;  // lets the trust region shrink the step
    gsl_vector_set(r, i, v);
  }
  return GSL_SUCCESS;
}

// Straight-line least squares y = a + b x; {a, b}.
std::pair<double, double> line(std::span<const double> x, std::span<const double> y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  const double det = n * sxx - sx * sx;
  if (det == 0.0) return {sy / n, 0.0};
  const double b = (n * sxy - sx * sy) / det;
  return {(sy - b * sx) / n, b};
}

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

FitResult fit_nonlinear(const Model& f, std::span<const double> y, std::vector<double> p0,
                        double sigma) {
  const std::size_t n = y.size(), np = p0.size();
  require(np > 0 && n > np, "fit: needs more points than parameters");
  gsl_set_error_handler_off();  // GSL errors come back as status codes, never abort

  Data data{&f, y};
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residuals;
  fdf.df = nullptr;  // forward-difference Jacobian
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = np;
  fdf.params = &data;
  gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
  std::unique_ptr<gsl_multifit_nlinear_workspace, void (*)(gsl_multifit_nlinear_workspace*)> w(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, n, np),
      gsl_multifit_nlinear_free);
  std::unique_ptr<gsl_vector, void (*)(gsl_vector*)> x0(gsl_vector_alloc(np), gsl_vector_free);
  std::unique_ptr<gsl_matrix, void (*)(gsl_matrix*)> cov(gsl_matrix_alloc(np, np),
                                                         gsl_matrix_free);
  for (std::size_t k = 0; k < np; ++k) gsl_vector_set(x0.get(), k, p0[k]);

  FitResult out;
  out.dof = static_cast<int>(n - np);
  int status = gsl_multifit_nlinear_init(x0.get(), &fdf, w.get());
  int info = 0;
  if (status == GSL_SUCCESS)
    status = gsl_multifit_nlinear_driver(500, 1e-12, 1e-12, 0.0, nullptr, nullptr, &info, w.get());
  out.iterations = gsl_multifit_nlinear_niter(w.get());
  out.converged = status == GSL_SUCCESS;
  if (!out.converged) out.message = gsl_strerror(status);

  const gsl_vector* p = gsl_multifit_nlinear_position(w.get());
  const gsl_vector* r = gsl_multifit_nlinear_residual(w.get());
  gsl_blas_ddot(r, r, &out.chi2);
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w.get()), 0.0, cov.get());
  const bool known = sigma > 0.0;
  out.sigma = known ? sigma : std::sqrt(out.chi2 / out.dof);
  const double q = known ? gsl_cdf_ugaussian_Pinv(0.975) : gsl_cdf_tdist_Pinv(0.975, out.dof);
  for (std::size_t k = 0; k < np; ++k) {
    out.p.push_back(gsl_vector_get(p, k));
    const double se = out.sigma * std::sqrt(gsl_matrix_get(cov.get(), k, k));
    out.std_error.push_back(se);
    out.ci95.push_back(q * se);
  }
  return out;
}

FitResult fit_power_law(std::span<const double> x, std::span<const double> y, double sigma) {
  require(x.size() == y.size(), "fit_power_law: x and y differ in length");
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size(); ++i) {
    require(x[i] > 0 && y[i] > 0, "fit_power_law: x and y must be > 0");
    lx.push_back(std::log(x[i]));
    ly.push_back(std::log(y[i]));
  }
  const auto [a, b] = line(lx, ly);
  const Model f = [x](std::size_t i, std::span<const double> p) {
    return p[0] * std::pow(x[i], p[1]);
  };
  return fit_nonlinear(f, y, {std::exp(a), b}, sigma);
}

FitResult fit_viscosity_ratio(std::span<const double> lambda, std::span<const double> v,
                              double sigma) {
  require(lambda.size() == v.size(), "fit_viscosity_ratio: lambda and V differ in length");
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < v.size(); ++i) {
    require(v[i] > 0, "fit_viscosity_ratio: V must be > 0");
    lx.push_back(lambda[i] - 1.0);
    ly.push_back(std::log(v[i]));
  }
  const auto [a, b] = line(lx, ly);
  const Model f = [lambda](std::size_t i, std::span<const double> p) {
    return theory::viscosity_ratio_correction(p[0], p[1], lambda[i]);
  };
  return fit_nonlinear(f, v, {std::exp(a), -b}, sigma);
}

FitResult fit_critical_capillary(std::span<const double> eps, std::span<const double> h,
                                 std::span<const double> v, bool fit_intercept,
                                 double intercept) {
  require(eps.size() == v.size() && h.size() == v.size(),
          "fit_critical_capillary: eps, h and V differ in length");
  const Model f = [=](std::size_t i, std::span<const double> p) {
    const double ec = p[0];
    if (!(ec > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return theory::capsule_lateral_velocity(eps[i], h[i], ec, fit_intercept ? p[1] : intercept);
  };
  // Scan for a start: the sum of squares is piecewise smooth with kinks at the data's ε.
  double best = std::numeric_limits<double>::infinity(), start = 0.15;
  for (double ec = 0.05; ec <= 0.5 + 1e-12; ec += 0.005) {
    const std::vector<double> p{ec, intercept};
    double s = 0;
    for (std::size_t i = 0; i < v.size(); ++i) s += std::pow(f(i, p) - v[i], 2);
    if (s < best) best = s, start = ec;
  }
  return fit_nonlinear(f, v, fit_intercept ? std::vector<double>{start, intercept}
                                           : std::vector<double>{start});
}

}  // namespace caps::analysis
