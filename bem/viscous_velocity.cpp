#include "viscous_velocity.hpp"

#include <atomic>

#include "double_layer.hpp"

namespace caps::bem {

namespace {
std::atomic<long> g_solves{0}, g_iterations{0};
std::atomic<int> g_max_iterations{0};
}  // namespace

ViscousSolveStats viscous_solve_stats() {
  return {g_solves.load(), g_iterations.load(), g_max_iterations.load()};
}

void reset_viscous_solve_stats() {
  g_solves = 0, g_iterations = 0, g_max_iterations = 0;
}

ViscousVelocity::ViscousVelocity(const SurfaceMesh& mesh, ViscousVelocityOptions opt)
    : tri_(mesh.tri),
      single_layer_(mesh, SingleLayerOptions{opt.wall, opt.shear_rate, opt.viscosity, opt.duffy_order}),
      opt_(opt) {}

GmresResult ViscousVelocity::velocity(const Points& x, const Points& F, Points& u) const {
  const std::size_t nn = x.size();
  Points rhs;
  single_layer_.velocity(x, F, rhs);  // u∞ + u^SL
  const DoubleLayer K(tri_, x, opt_.wall);
  const Points& N = K.vector_areas();
  Points nhat(nn);
  double S = 0.0;
  for (std::size_t n = 0; n < nn; ++n) {
    S += N[n].norm();
    nhat[n] = N[n].normalized();
  }
  const double c = 1.0 - opt_.viscosity_ratio;
  const bool deflate = opt_.deflate_volume;
  // y = u − (1 − λ)(K[u] − n̂ (1/S) Σ K[u]·N): the flux of K[u] is removed (see the header).
  const LinearOperator A = [&](const std::vector<double>& v, std::vector<double>& y) {
    y.resize(v.size());
    K.apply(v.data(), y.data());
    double flux = 0.0;
    if (deflate)
      for (std::size_t n = 0; n < nn; ++n)
        flux += y[3 * n] * N[n].x() + y[3 * n + 1] * N[n].y() + y[3 * n + 2] * N[n].z();
    flux /= S;
    for (std::size_t n = 0; n < nn; ++n)
      for (int k = 0; k < 3; ++k) y[3 * n + k] = v[3 * n + k] - c * (y[3 * n + k] - flux * nhat[n](k));
  };
  std::vector<double> b(3 * nn), sol(3 * nn);
  const Points& guess = u.size() == nn ? u : rhs;
  for (std::size_t n = 0; n < nn; ++n)
    for (int k = 0; k < 3; ++k) b[3 * n + k] = rhs[n](k), sol[3 * n + k] = guess[n](k);
  const GmresResult r = gmres(A, b, sol, opt_.gmres);
  u.resize(nn);
  for (std::size_t n = 0; n < nn; ++n) u[n] = Vec3(sol[3 * n], sol[3 * n + 1], sol[3 * n + 2]);
  ++g_solves;
  g_iterations += r.iterations;
  int prev = g_max_iterations.load();
  while (prev < r.iterations && !g_max_iterations.compare_exchange_weak(prev, r.iterations)) {
  }
  return r;
}

}  // namespace caps::bem
