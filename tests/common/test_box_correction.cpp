// The box correction of the front-tracking solver (common/theory/box_correction.hpp): the Blake
// stresslet it is built from, the lattice sum, the top wall, and the corrections' sizes.
#include <gtest/gtest.h>
#include <gsl/gsl_integration.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "diagnostics/stresslet.hpp"
#include "theory/blake_stresslet.hpp"
#include "theory/box_correction.hpp"
#include "theory/slab_modes.hpp"
#include "theory/theory.hpp"

using namespace caps;
using namespace caps::theory;

namespace {

constexpr double kPi = std::numbers::pi;

Mat3 sym(double s11, double s12, double s13, double s22, double s23, double s33) {
  Mat3 S;
  S << s11, s12, s13, s12, s22, s23, s13, s23, s33;
  return S;
}
const Mat3 kS12 = sym(0, 1, 0, 0, 0, 0);
const Mat3 kS22 = sym(-0.5, 0, 0, 1, 0, -0.5);  // traceless, S₂₂ = 1
const Mat3 kS23 = sym(0, 0, 0, 0, 1, 0);
const Mat3 kS13 = sym(0, 0, 1, 0, 0, 0);
const Mat3 kS11mS33 = sym(1, 0, 0, 0, 0, -1);
// A generic stresslet: the BEM's capsule at ε = 0.3, h = 3 (fig05_bem_eps0.3 below).
const Mat3 kGeneric = sym(6.2992, 7.8667, 0.3, -4.2562, -0.2, -2.0430);

// Sixth-order central difference of f at t along the unit step e (error O(δ⁶)).
Mat3 fd6(const std::function<Mat3(double)>& f, double d) {
  return (45.0 * (f(d) - f(-d)) - 9.0 * (f(2 * d) - f(-2 * d)) + (f(3 * d) - f(-3 * d))) / (60.0 * d);
}

// ∫∫ u dx dz over the plane y = y_eval of the Blake stresslet S at (0, h, 0): polar
// coordinates about the pole's foot, an even trapezoid rule in θ (exact cancellation of the
// odd free-space part at y = h), Gauss–Legendre on [0, ρ₁] in pieces and ρ = ρ₁/t beyond.
Vec3 plane_integral(const Mat3& S, double h, double y_eval, double mu) {
  gsl_integration_glfixed_table* gl = gsl_integration_glfixed_table_alloc(48);
  const int nth = 96;
  const Vec3 pole(0.0, h, 0.0);
  auto ring = [&](double rho) -> Vec3 {  // ρ ∫ u dθ
    Vec3 s = Vec3::Zero();
    for (int m = 0; m < nth; ++m) {
      const double th = 2.0 * kPi * (m + 0.5) / nth;
      s += blake_stresslet_velocity(S, pole, Vec3(rho * std::cos(th), y_eval, rho * std::sin(th)), mu);
    }
    return (rho * 2.0 * kPi / nth) * s;
  };
  auto gauss = [&](double a, double b, const std::function<Vec3(double)>& g) {
    Vec3 s = Vec3::Zero();
    for (std::size_t i = 0; i < gl->n; ++i) {
      double x = 0, w = 0;
      gsl_integration_glfixed_point(a, b, i, &x, &w, gl);
      s += w * g(x);
    }
    return s;
  };
  const double rho1 = 8.0 * h;
  Vec3 total = Vec3::Zero();
  const double edges[] = {0.0, 0.05 * h, 0.2 * h, 0.5 * h, h, 2.0 * h, 4.0 * h, rho1};
  for (int e = 0; e + 1 < 8; ++e) total += gauss(edges[e], edges[e + 1], ring);
  total += gauss(0.0, 1.0, [&](double t) -> Vec3 { return ring(rho1 / t) * (rho1 / (t * t)); });
  gsl_integration_glfixed_table_free(gl);
  return total;
}

}  // namespace

// ---- (B1): the Blake tensor written in common/theory ----

TEST(BoxBlake, GreenVanishesOnTheWallIsSymmetricAndSolenoidal) {
  const Vec3 y(0.3, 1.7, -0.4);
  for (const Vec3& xw : {Vec3(2.0, 0.0, 1.0), Vec3(-0.5, 0.0, 0.2)})
    EXPECT_LT(blake_green(xw, y).cwiseAbs().maxCoeff(), 1e-14);
  const Vec3 x(1.1, 0.6, 0.9);
  // G_ij(x, y) = G_ji(y, x).
  EXPECT_LT((blake_green(x, y) - blake_green(y, x).transpose()).cwiseAbs().maxCoeff(), 1e-14);
  // ∂G_ij/∂x_i = 0 (sixth-order differences, δ = 1e−3).
  Vec3 div = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    const Mat3 d = fd6([&](double s) { return blake_green(x + s * Vec3::Unit(i), y); }, 1e-3);
    div += d.row(i).transpose();
  }
  EXPECT_LT(div.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(BoxBlake, AnalyticPoleGradientMatchesFiniteDifferences) {
  const Vec3 y(0.3, 1.7, -0.4);
  for (const Vec3& x : {Vec3(1.1, 0.6, 0.9), Vec3(0.2, 3.0, -0.1), Vec3(-2.0, 1.7, 4.0)}) {
    for (bool image_only : {false, true}) {
      const auto dG = blake_green_pole_gradient(x, y, image_only);
      for (int k = 0; k < 3; ++k) {
        const Mat3 fd = fd6(
            [&](double s) {
              const Vec3 ys = y + s * Vec3::Unit(k);
              Mat3 G = blake_green(x, ys);
              if (image_only) {  // minus the free-space Stokeslet
                const Vec3 r = x - ys;
                G -= Mat3::Identity() / r.norm() + r * r.transpose() / std::pow(r.norm(), 3);
              }
              return G;
            },
            1e-3);
        EXPECT_LT((dG[k] - fd).cwiseAbs().maxCoeff(), 1e-9) << "k = " << k;
      }
    }
  }
}

TEST(BoxBlake, FarFromTheWallIsBatchelorsFreeSpaceStresslet) {
  // Pole 10⁶ above the wall: the image is ~1e−12 of the free field at distance ~1.
  const Vec3 y(0.0, 1e6, 0.0);
  const Vec3 r(0.7, -0.4, 0.5);
  const Vec3 u = blake_stresslet_velocity(kGeneric, y, y + r, 2.0);
  const Vec3 v = free_stresslet_velocity(kGeneric, r, 2.0);
  // −(3/(8πμ)) r (r·S·r)/r⁵ by hand.
  const double rr = r.norm();
  const Vec3 hand = (-3.0 / (8.0 * kPi * 2.0) * r.dot(kGeneric * r) / std::pow(rr, 5)) * r;
  EXPECT_LT((u - hand).norm(), 1e-9 * hand.norm());
  EXPECT_LT((v - hand).norm(), 1e-14 * hand.norm());
}

TEST(BoxBlake, OwnImageGivesTheDrift417) {
  // The single-image limit: V_y = −9S₂₂/(64πH²), V_x = −3S₁₂/(32πH²), V_z = −3S₂₃/(32πH²).
  for (double H : {1.5, 2.0, 3.0}) {
    const Vec3 p(0.0, H, 0.0);
    const Vec3 vy = blake_stresslet_velocity(kS22, p, p, 1.0, true);
    const Vec3 vx = blake_stresslet_velocity(kS12, p, p, 1.0, true);
    const Vec3 vz = blake_stresslet_velocity(kS23, p, p, 1.0, true);
    EXPECT_NEAR(vy(1), -9.0 / (64.0 * kPi * H * H), 1e-14);
    EXPECT_NEAR(vx(0), -3.0 / (32.0 * kPi * H * H), 1e-14);
    EXPECT_NEAR(vz(2), -3.0 / (32.0 * kPi * H * H), 1e-14);
    EXPECT_NEAR(vy(0), 0.0, 1e-15);
    EXPECT_NEAR(vx(1), 0.0, 1e-15);
    // The coefficient of (4.17): 0.04476 (the seed's printed 0.4476 is a misprint).
    EXPECT_NEAR(-vy(1) * H * H, 0.04476, 5e-6);
    EXPECT_NEAR(-vy(1) * H * H, kStressletCoefficient, 1e-14);
    // The same as the diagnostics' closed form.
    EXPECT_LT((blake_stresslet_velocity(kGeneric, p, p, 1.0, true) - stresslet_drift(kGeneric, H)).norm(), 1e-14);
  }
}

TEST(BoxBlake, MomentumBalanceOfThePlaneIntegral) {
  // ∫∫u_x dA = 0 below the stresslet, −S₁₂/(2μ) at its height, −S₁₂/μ above (u_z with S₂₃;
  // u_y: 0), for every height: μ d²ū/dy² = −⟨b_x⟩ with b = S·∇δ.
  const double h = 1.5, mu = 2.0;
  const Mat3& S = kGeneric;
  const double expect_x[] = {0.0, -0.5 * S(0, 1) / mu, -S(0, 1) / mu, -S(0, 1) / mu};
  const double expect_z[] = {0.0, -0.5 * S(1, 2) / mu, -S(1, 2) / mu, -S(1, 2) / mu};
  const double heights[] = {0.5 * h, h, 1.5 * h, 4.0 * h};
  for (int n = 0; n < 4; ++n) {
    const Vec3 I = plane_integral(S, h, heights[n], mu);
    EXPECT_NEAR(I(0), expect_x[n], 1e-6) << "y = " << heights[n];
    EXPECT_NEAR(I(1), 0.0, 1e-6) << "y = " << heights[n];
    EXPECT_NEAR(I(2), expect_z[n], 1e-6) << "y = " << heights[n];
  }
}

// ---- (M1): the slab modes ----

TEST(BoxSlab, ReproducesExactModes) {
  // Two exact solutions with u = 0 and v′ = 0 at y = 0, for the stream function f(y)e^{iκx_∥}:
  // f₁ = sinh κy − κy cosh κy, f₂ = κy sinh κy; u_∥ = f′, v = −iκf; plus u_⊥ = sinh κy.
  const std::complex<double> I(0.0, 1.0);
  const double L = 10.0;
  for (const auto& [kx, kz] : {std::pair{0.628, 0.0}, std::pair{0.3, -1.2}, std::pair{0.0, 2.5}, std::pair{0.03, 0.04}}) {
    const double k = std::hypot(kx, kz), cx = kx / k, cz = kz / k;
    auto exact = [&](double y) {
      const double sh = std::sinh(k * y), ch = std::cosh(k * y);
      const std::complex<double> f = (sh - k * y * ch) + (0.7 - 0.2 * I) * (k * y * sh);
      const std::complex<double> df = (-k * k * y * sh) + (0.7 - 0.2 * I) * (k * sh + k * k * y * ch);
      const std::complex<double> uperp = (0.3 + 0.9 * I) * sh;
      return CVec3(cx * df - cz * uperp, -I * k * f, cz * df + cx * uperp);
    };
    const CVec3 top = exact(L);
    for (double y : {0.0, 1.5, 3.0, 9.0, L}) {
      const CVec3 got = slab_mode(top, kx, kz, L, y);
      EXPECT_LT((got - exact(y)).norm(), 1e-12 * top.norm()) << "k = " << k << ", y = " << y;
    }
  }
  // The mean mode: Couette.
  const CVec3 U(0.2, 0.0, -0.1);
  EXPECT_LT((slab_mode(U, 0.0, 0.0, L, 3.0) - 0.3 * U).norm(), 1e-15);
}

// ---- the lattice sum (C2) ----

TEST(BoxLattice, ConvergesInTheLatticeSize) {
  const BoxSize box;  // 10 × 10 × 5
  const double h = 3.0;
  // The windowed sums approach their limit as 1/R (the ρ⁻³ tail of u_x); Richardson over
  // R, 2R, 4R leaves O(R⁻⁵), and its estimates from growing R agree to the stated error.
  const LatticeSum a = lattice_images(kGeneric, h, box, 1.0, 40.0);
  const LatticeSum b = lattice_images(kGeneric, h, box, 1.0, 80.0);
  const LatticeSum c = lattice_images(kGeneric, h, box, 1.0, 160.0);
  const LatticeSum d = lattice_images(kGeneric, h, box);  // the default, R0 = 320
  const double step1 = c.level[1](0) - c.level[0](0), step2 = c.level[2](0) - c.level[1](0);
  EXPECT_NEAR(step1 / step2, 2.0, 0.05);  // a/R: halving steps
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.value(i), d.value(i), 1e-5);
    EXPECT_NEAR(c.value(i), d.value(i), 1e-6);
    EXPECT_LE(std::abs(c.value(i) - d.value(i)), 2.0 * c.error(i) + 1e-12);
    EXPECT_LT(d.error(i), 1e-6);
  }
  EXPECT_GT(a.error(0), 4.0 * b.error(0));  // the error estimate falls as R⁻³
  EXPECT_GT(b.error(0), 4.0 * c.error(0));
  std::printf("lattice images, R0 = 40, 80, 160, 320: x %.9f %.9f %.9f %.9f  y %.9f %.9f %.9f %.9f\n",
              a.value(0), b.value(0), c.value(0), d.value(0), a.value(1), b.value(1), c.value(1),
              d.value(1));
}

TEST(BoxLattice, SingleRowLimitIsTheDirectRowSum) {
  // L_x → ∞: the lattice becomes one row of images L_z apart, whose sum Σ_{k≠0} u^B(kL_z)
  // converges absolutely along the row (u_x ∝ |k|⁻³ at the pole's height) and is summed here
  // directly to |k| = 2·10⁵. Each other row, X = iL_x away (X ≫ L_z), acts as a line of
  // stresslets, u ∝ h/(L_z X²) + O(X⁻⁴) for u_x, u_z (u_y ∝ X⁻³): the lattice minus the row
  // falls as L_x⁻², and Richardson over L_x = 100, 200 leaves O(h³/(L_z L_x⁴)) ≈ 10⁻⁷ ≪ 2·10⁻⁶.
  // Without the other rows (or with them summed wrongly) the difference is ≈ 10⁻⁴.
  const double h = 2.0, Lz = 5.0;
  const Vec3 xc(0.0, h, 0.0);
  Vec3 row = Vec3::Zero();
  for (int k = 200000; k >= 1; --k)  // small terms first
    for (int sgn : {-1, 1})
      row += blake_stresslet_velocity(kGeneric, Vec3(0.0, h, sgn * k * Lz), xc);
  const Vec3 s1 = lattice_images(kGeneric, h, {100.0, 10.0, Lz}).value;
  const Vec3 s2 = lattice_images(kGeneric, h, {200.0, 10.0, Lz}).value;
  const Vec3 limit = (4.0 * s2 - s1) / 3.0;
  EXPECT_GT(row.cwiseAbs().maxCoeff(), 1e-3);  // a real test: the row's flow is not small
  EXPECT_NEAR((s1(0) - row(0)) / (s2(0) - row(0)), 4.0, 0.2);  // the L_x⁻² approach
  EXPECT_LT((limit - row).cwiseAbs().maxCoeff(), 2e-6);
  std::printf("row of images, h = %.1f: direct (%.8f, %.8f, %.8f); L_x = 100: (%.8f, %.8f, %.8f), "
              "200: (%.8f, %.8f, %.8f), extrapolated (%.8f, %.8f, %.8f)\n", h, row(0), row(1), row(2),
              s1(0), s1(1), s1(2), s2(0), s2(1), s2(2), limit(0), limit(1), limit(2));
}

TEST(BoxLattice, SingleImageLimitNearAPole) {
  // Close to one pole of a sparse lattice (L = 2000, distance δ ≈ 0.3 from the image (1, 0)),
  // the sum over every pole is that pole's own Blake flow (∝ δ⁻²) plus the rest of the lattice:
  // its plane mean, at most S₁₂/(μA) = 2·10⁻⁶, and the ρ⁻³ far fields, ≈ 9S h/L³ ≈ 10⁻⁸. So the
  // poles sit at (iL_x, h, kL_z) and none is dropped or doubled.
  const BoxSize box{2000.0, 10.0, 2000.0};
  const double h = 2.0;
  for (const Vec3& d : {Vec3(0.3, 0.0, 0.0), Vec3(0.0, 0.2, -0.2), Vec3(-0.1, -0.1, 0.25)}) {
    const Vec3 pole(box.Lx, h, 0.0), x = pole + d;
    const Vec3 single = blake_stresslet_velocity(kGeneric, pole, x);
    const Vec3 all = windowed_lattice_sum(kGeneric, h, x, box, 32.0 * box.Lx, true);
    EXPECT_GT(single.norm(), 0.5);
    EXPECT_LT((all - single).cwiseAbs().maxCoeff(), 1e-5) << "d = " << d.transpose();
  }
}

TEST(BoxLattice, QuarterTurnMapsTheLatticeSum) {
  // A quarter turn about y (x → z, z → −x) maps the box L_x × L_y × L_z onto L_z × L_y × L_x
  // and S onto QSQᵀ: the images of the turned problem are Q times those of the first.
  Mat3 Q;
  Q << 0, 0, -1, 0, 1, 0, 1, 0, 0;  // (x, y, z) → (−z, y, x)
  const Mat3 S = kGeneric, SQ = Q * S * Q.transpose();
  const double h = 2.0;
  const LatticeSum a = lattice_images(S, h, {10.0, 10.0, 5.0});
  const LatticeSum b = lattice_images(SQ, h, {5.0, 10.0, 10.0});
  EXPECT_GT(a.value.norm(), 1e-3);
  EXPECT_LT((b.value - Q * a.value).cwiseAbs().maxCoeff(), 1e-9);
  const BoxCorrection ca = box_correction(S, h, {10.0, 10.0, 5.0});
  const BoxCorrection cb = box_correction(SQ, h, {5.0, 10.0, 10.0});
  EXPECT_LT((cb.total - Q * ca.total).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(BoxLattice, MeanFlowAboveTheSheetIsMinusSxyOverMuA) {
  // The momentum balance through the lattice: far above the sheet every k ≠ 0 mode has died
  // (e^{−2π·7/2} ≈ 3e−10), so the whole lattice, self included, gives −(S₁₂, 0, S₂₃)/(μA).
  const BoxSize box{2.0, 100.0, 1.0};
  const double h = 1.0, mu = 2.0, A = box.Lx * box.Lz;
  const Vec3 x(0.3, 8.0, 0.2);
  Vec3 s[3];
  for (int l = 0; l < 3; ++l) s[l] = windowed_lattice_sum(kGeneric, h, x, box, 256.0 * (1 << l), true, mu);
  const Vec3 A1 = 2.0 * s[1] - s[0], A2 = 2.0 * s[2] - s[1];
  const Vec3 u = (8.0 * A2 - A1) / 7.0;  // as in lattice_images
  EXPECT_NEAR(u(0), -kGeneric(0, 1) / (mu * A), 1e-7);
  EXPECT_NEAR(u(1), 0.0, 1e-7);
  EXPECT_NEAR(u(2), -kGeneric(1, 2) / (mu * A), 1e-7);
  std::printf("mean above the sheet: %.9f %.2e %.9f (windowed at R = 256: %.6f)\n", u(0), u(1), u(2), s[0](0));
}

// ---- the top wall ----

TEST(BoxTopWall, RestoresTheTopWallAndKeepsTheBottomOne) {
  const BoxSize box;
  const double h = 2.5;
  // u_T + u_P is uniform on y = L_y (the k ≠ 0 part cancels), between samples too.
  const double R = 32.0 * box.Lx;  // the default of top_wall_modes
  const Vec3 x1(1.234, box.Ly, 0.777), x2(7.1, box.Ly, 3.9);
  const Vec3 dP = windowed_lattice_sum(kGeneric, h, x1, box, R, true) -
                  windowed_lattice_sum(kGeneric, h, x2, box, R, true);
  const Vec3 dT = top_wall_modes(kGeneric, h, box, x1) - top_wall_modes(kGeneric, h, box, x2);
  EXPECT_GT(dP.norm(), 1e-4);  // a real test: the top data is not uniform
  EXPECT_LT((dP + dT).norm(), 1e-10);
  // No slip at the bottom wall.
  EXPECT_LT(top_wall_modes(kGeneric, h, box, Vec3(0.4, 0.0, 1.1)).norm(), 1e-15);
  // Converged in the samples' window.
  const Vec3 c = Vec3(0.0, h, 0.0);
  EXPECT_LT((top_wall_modes(kGeneric, h, box, c) - top_wall_modes(kGeneric, h, box, c, 1.0, 2.0 * R)).norm(), 1e-10);
}

// ---- (C2) in the front-tracking box ----

TEST(BoxCorrection, PartsSymmetryAndViscosity) {
  const BoxSize box;
  const double h = 2.0;
  const BoxCorrection c = box_correction(kGeneric, h, box);
  EXPECT_LT((c.total - (c.images + c.top_mean + c.top_modes)).norm(), 1e-15);
  EXPECT_EQ(c.dV_lat, c.total(1));
  EXPECT_EQ(c.dV_slip, -c.total(0));
  EXPECT_NEAR(c.top_mean(0), kGeneric(0, 1) * h / (box.Lx * box.Lz * box.Ly), 1e-15);
  EXPECT_NEAR(c.sheet_mean(0), -kGeneric(0, 1) / (2.0 * box.Lx * box.Lz), 1e-15);
  EXPECT_NEAR(v_slip_isolated(0.07, c), 0.07 - c.dV_slip, 1e-15);
  EXPECT_NEAR(v_lat_isolated(0.03, c), 0.03 - c.dV_lat, 1e-15);
  // Linear in S/μ.
  const BoxCorrection c2 = box_correction(3.0 * kGeneric, h, box, 6.0);
  EXPECT_LT((c2.total - 0.5 * c.total).norm(), 1e-9 * c.total.norm());
  // The trace does not act.
  EXPECT_LT((box_correction(kGeneric + Mat3::Identity(), h, box).total - c.total).norm(), 1e-12);

  // x-reflection maps the lattice to itself, S₁₂ → −S₁₂ and V_x → −V_x: S₁₂ drives V_x alone,
  // S₂₂ and S₁₁ − S₃₃ drive V_y alone; z-reflection: S₂₃ drives V_z alone, S₁₃ nothing.
  const BoxCorrection a = box_correction(kS12, h, box), b = box_correction(kS22, h, box);
  const BoxCorrection e = box_correction(kS11mS33, h, box), z = box_correction(kS23, h, box);
  const BoxCorrection o = box_correction(kS13, h, box);
  const double tiny = 1e-14;
  EXPECT_NEAR(a.dV_lat, 0.0, tiny);
  EXPECT_NEAR(a.total(2), 0.0, tiny);
  EXPECT_GT(std::abs(a.dV_slip), 1e-3);
  EXPECT_NEAR(b.dV_slip, 0.0, tiny);
  EXPECT_NEAR(e.dV_slip, 0.0, tiny);
  EXPECT_NEAR(z.total(0), 0.0, tiny);
  EXPECT_NEAR(z.total(1), 0.0, tiny);
  EXPECT_LT(o.total.norm(), tiny);
  // The sign of S₂₂'s share: the neighbours' images push the capsule the way opposite to its
  // own image (−9S₂₂/(64πh²)): with S₂₂ < 0 (a capsule in shear) they lower V_lat.
  EXPECT_GT(b.dV_lat, 0.0);
  EXPECT_GT(e.dV_lat, 0.0);  // S₁₁ > S₃₃ raises it
  std::printf("per unit S at h = %.1f: S12 -> dV_slip %.6f; S22 -> dV_lat %.6f; S11-S33 -> dV_lat %.6f; "
              "S23 -> dV_z %.6f\n", h, a.dV_slip, b.dV_lat, e.dV_lat, z.total(2));
}

TEST(BoxCorrection, VanishesInALargeBox) {
  // Scaling the box by s (h fixed): the images at distance ~L act through the ρ⁻³ tail
  // (u_x ∝ S h/(μL³)) and the Couette part is S₁₂h/(μAL_y) ∝ L⁻³, so ΔV_slip ∝ L⁻³; ΔV_lat
  // falls faster (u_y ∝ ρ⁻⁵ in the plane; the top wall's v ∝ h²).
  const double h = 2.0;
  double slip[3], lat[3];
  const double scales[] = {4.0, 8.0, 16.0};
  for (int n = 0; n < 3; ++n) {
    const double s = scales[n];
    const BoxCorrection c = box_correction(kGeneric, h, {10.0 * s, 10.0 * s, 5.0 * s});
    slip[n] = c.dV_slip;
    lat[n] = c.dV_lat;
  }
  EXPECT_NEAR(slip[0] / slip[1], 8.0, 0.4);
  EXPECT_NEAR(slip[1] / slip[2], 8.0, 0.2);
  EXPECT_GT(std::abs(lat[0] / lat[1]), 16.0);
  EXPECT_GT(std::abs(lat[1] / lat[2]), 16.0);
  std::printf("large box, s = 4, 8, 16: dV_slip %.3e %.3e %.3e, dV_lat %.3e %.3e %.3e\n", slip[0],
              slip[1], slip[2], lat[0], lat[1], lat[2]);
}

TEST(BoxCorrection, PaperBoxEstimate) {
  // S = S_mem + S_vrat of committed runs (read with h5py):
  //   BEM: validation/results/standard/runs/fig05_bem_eps0.6, /quasi_steady rows h = 1.5 … 3;
  //   FT:  validation/results/fig02_04_ft_h1.2.h5 (96 × 96 × 48, ε = 0.6), the samples where
  //        yc = 1.9995, 2.5000, 2.9803 (t = 17.65, 32.05, 49.90), with their V_lat, V_slip.
  struct Row { const char* run; double h, S11, S12, S22, S33, v_lat, v_slip; };
  const Row rows[] = {
      {"BEM", 1.5, 9.2343, 7.5234, -6.2347, -2.9996, 0.05008, 0.06675},
      {"BEM", 2.0, 8.4562, 7.0450, -5.6978, -2.7584, 0.03635, 0.04079},
      {"BEM", 2.5, 8.0646, 6.8054, -5.4155, -2.6491, 0.02653, 0.02731},
      {"BEM", 3.0, 7.8537, 6.6743, -5.2632, -2.5905, 0.01994, 0.01952},
      {"FT", 1.9995, 10.3219, 9.1914, -7.0180, -3.3039, 0.03976, 0.07471},
      {"FT", 2.5000, 10.3896, 8.8154, -7.0647, -3.3249, 0.02781, 0.07287},
      {"FT", 2.9803, 9.9863, 9.0289, -6.6637, -3.3226, 0.02699, 0.04927},
  };
  double lo[2] = {1.0, 1.0}, hi[2] = {0.0, 0.0};  // per solver
  for (const Row& r : rows) {
    const int run = r.run[0] == 'F';
    const Mat3 S = sym(r.S11, r.S12, 0.0, r.S22, 0.0, r.S33);
    const BoxCorrection c = box_correction(S, r.h, {10.0, 10.0, 5.0});
    const BoxCorrection c10 = box_correction(S, r.h, {10.0, 10.0, 10.0});
    const double own = -9.0 * r.S22 / (64.0 * kPi * r.h * r.h);
    std::printf("%-3s h %.2f: dV_slip %.4f (images %.4f, top mean %.4f, top modes %.4f), "
                "L_z = 10: %.4f; dV_lat %.5f = %.1f%% of the own image's %.4f (top modes %.5f, "
                "lone top image %.5f)",
                r.run, r.h, c.dV_slip, -c.images(0), -c.top_mean(0), -c.top_modes(0), c10.dV_slip,
                c.dV_lat, 100.0 * c.dV_lat / own, own, c.top_modes(1), c.lone_top_image(1));
    if (run == 1)
      std::printf("; isolated V_slip %.4f, V_lat %.4f", v_slip_isolated(r.v_slip, c),
                  v_lat_isolated(r.v_lat, c));
    std::printf("\n");
    // The notes' estimate: +0.024 … +0.034, nearly independent of h; 0.008 for L_z = 10.
    EXPECT_GT(c.dV_slip, 0.018);
    EXPECT_LT(c.dV_slip, 0.036);
    EXPECT_GT(c10.dV_slip, 0.004);
    EXPECT_LT(c10.dV_slip, 0.013);
    lo[run] = std::min(lo[run], c.dV_slip);
    hi[run] = std::max(hi[run], c.dV_slip);
    // V_lat: lower by up to ≈ 8 % of the own image at h = 3, and the top wall's share is a
    // fraction of a lone capsule's top image (the lattice cancels most of it).
    EXPECT_LT(c.dV_lat, 0.01 * own);
    EXPECT_GT(c.dV_lat, -0.10 * own);
    EXPECT_LT(std::abs(c.top_modes(1)), 0.25 * std::abs(c.lone_top_image(1)));
  }
  for (int run = 0; run < 2; ++run) EXPECT_LT(hi[run] / lo[run], 1.4);
}

TEST(BoxCorrection, RejectsABadBox) {
  EXPECT_THROW(box_correction(kGeneric, 0.0), std::invalid_argument);
  EXPECT_THROW(box_correction(kGeneric, 10.0), std::invalid_argument);
  EXPECT_THROW(box_correction(kGeneric, 2.0, {10.0, 10.0, -5.0}), std::invalid_argument);
  EXPECT_THROW(box_correction(kGeneric, std::nan(""), {}), std::invalid_argument);
}
