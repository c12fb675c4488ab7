#include "finite_size.hpp"

#include <cmath>
#include <numbers>

#include <gsl/gsl_integration.h>

#include "theory/blake_stresslet.hpp"

namespace caps::analysis {

FiniteSizeDrift image_drift_over_volume(const Mat3& S, double h, double L, double B, double W,
                                        double phi, int n) {
  const Vec3 yc(0.0, h, 0.0);
  FiniteSizeDrift out;
  out.centre = theory::blake_stresslet_velocity(S, yc, yc, 1.0, true).y();
  // Unit ball: Gauss–Legendre in r (weight r²) and cos θ, the trapezoidal rule in ψ (exact for
  // the periodic integrand's low harmonics); tests/validation/test_finite_size.cpp checks the
  // convergence in n.
  const int nr = n, nc = n, np = 2 * n;
  gsl_integration_glfixed_table* gr = gsl_integration_glfixed_table_alloc(nr);
  gsl_integration_glfixed_table* gc = gsl_integration_glfixed_table_alloc(nc);
  const double c = std::cos(phi), s = std::sin(phi);
  double sum = 0.0, wsum = 0.0;
  for (int i = 0; i < nr; ++i) {
    double r, wr;
    gsl_integration_glfixed_point(0.0, 1.0, i, &r, &wr, gr);
    for (int k = 0; k < nc; ++k) {
      double ct, wc;
      gsl_integration_glfixed_point(-1.0, 1.0, k, &ct, &wc, gc);
      const double st = std::sqrt(1.0 - ct * ct);
      for (int m = 0; m < np; ++m) {
        const double psi = 2.0 * std::numbers::pi * (m + 0.5) / np;
        // Body axes (L, B, W) → lab: L at angle φ from x in the x–y plane, W along z.
        const double pl = L * r * st * std::cos(psi), pb = B * r * st * std::sin(psi), pw = W * r * ct;
        const Vec3 x(c * pl - s * pb, h + s * pl + c * pb, pw);
        if (x.y() <= 0.0) continue;  // the ellipsoid reaching the wall: not a far-field point
        const double w = wr * r * r * wc;
        sum += w * theory::blake_stresslet_velocity(S, yc, x, 1.0, true).y();
        wsum += w;
      }
    }
  }
  gsl_integration_glfixed_table_free(gr);
  gsl_integration_glfixed_table_free(gc);
  out.volume = wsum > 0 ? sum / wsum : std::nan("");
  return out;
}

}  // namespace caps::analysis
