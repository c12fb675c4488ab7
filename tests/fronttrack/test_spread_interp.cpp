// Delta kernel and front ↔ grid transfer: kernel moments, conservation of force and torque,
// adjointness of spreading and interpolation, exactness on linear fields, staggering, thread
// independence and the wall guard.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "delta_kernel.hpp"
#include "spread_interp.hpp"

using namespace caps;
using namespace caps::ft;

namespace {

// Unequal spacings (dx = 0.2, dy = 0.25, dz = 0.15) so that a mix-up of directions shows.
const Grid kGrid{16, 12, 8, 3.2, 3.0, 1.2};

constexpr Kernel kKernels[] = {Kernel::Cosine4, Kernel::Peskin4, Kernel::Roma3, Kernel::Bao6};
// The kernels with a zero first moment (linear fields and torques exact).
constexpr Kernel kMomentKernels[] = {Kernel::Peskin4, Kernel::Roma3, Kernel::Bao6};

// Position of point (i, j, k) of a field at loc.
Vec3 position(const Grid& g, Loc loc, int i, int j, int k) {
  const double cx = loc == Loc::XFace ? 0.0 : 0.5, cy = loc == Loc::YFace ? 0.0 : 0.5,
               cz = loc == Loc::ZFace ? 0.0 : 0.5;
  return {(i + cx) * g.dx(), (j + cy) * g.dy(), (k + cz) * g.dz()};
}

Field& component(Velocity& u, int c) { return c == 0 ? u.u : c == 1 ? u.v : u.w; }
constexpr Loc kFaceLoc[] = {Loc::XFace, Loc::YFace, Loc::ZFace};

// Nodes anywhere the wall guard allows; x and z also outside the box, to exercise the wrap.
// interior = true keeps every stencil clear of the periodic seam (for fields linear in x, z).
Points random_nodes(const Grid& g, int n, std::mt19937& rng, bool interior = false) {
  // 3 cells from the walls: the 6-point kernel's reach, so no stencil is folded.
  std::uniform_real_distribution<double> ux(interior ? 3.5 * g.dx() : -g.Lx,
                                            interior ? g.Lx - 3.5 * g.dx() : 2 * g.Lx);
  std::uniform_real_distribution<double> uy(3 * g.dy(), g.Ly - 3 * g.dy());
  std::uniform_real_distribution<double> uz(interior ? 3.5 * g.dz() : -g.Lz,
                                            interior ? g.Lz - 3.5 * g.dz() : 2 * g.Lz);
  Points X(n);
  for (auto& p : X) p = Vec3(ux(rng), uy(rng), uz(rng));
  return X;
}

Points random_vectors(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Points F(n);
  for (auto& p : F) p = Vec3(u(rng), u(rng), u(rng));
  return F;
}

void randomise(Field& f, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& v : f.data) v = u(rng);
}

double dv(const Grid& g) { return g.dx() * g.dy() * g.dz(); }

double sum(const Field& f) {
  double s = 0.0;
  for (double v : f.data) s += v;
  return s;
}

double dot(const Field& a, const Field& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.data.size(); ++i) s += a.data[i] * b.data[i];
  return s;
}

// First moment of the four weights at fractional position u: Σ_m (u + 1 − m) w_m.
double first_moment(double u, Kernel k) {
  const auto w = weights4(u, k);
  double m1 = 0.0;
  for (int m = 0; m < 4; ++m) m1 += (u + 1 - m) * w[m];
  return m1;
}

}  // namespace

TEST(DeltaKernel, WeightsMatchKernelAndSumToOne) {
  for (Kernel k : {Kernel::Cosine4, Kernel::Peskin4}) {
    for (int t = 0; t <= 1000; ++t) {
      const double u = t / 1000.0 * 0.999999;
      const auto w = weights4(u, k);
      double s0 = 0.0, s2 = 0.0;
      for (int m = 0; m < 4; ++m) {
        EXPECT_NEAR(w[m], kernel_phi(u + 1 - m, k), 1e-15);
        s0 += w[m];
        s2 += w[m] * w[m];
      }
      EXPECT_NEAR(s0, 1.0, 1e-15);
      EXPECT_NEAR(s2, 3.0 / 8.0, 1e-15);
    }
  }
}

TEST(DeltaKernel, StencilCoversTheSupport) {
  // Σ_j φ(ξ − j) over all j equals the four-point stencil sum, for any ξ (negative included).
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> uxi(-7.0, 7.0);
  for (int t = 0; t < 200; ++t) {
    const double xi = uxi(rng);
    const Stencil1D s = stencil1d(xi);
    double all = 0.0, moment = 0.0;
    for (int j = -12; j <= 12; ++j) {
      const double phi = kernel_phi(xi - j);
      all += phi;
      moment += (xi - j) * phi;
      if (j < s.i0 || j > s.i0 + 3) {
        EXPECT_EQ(phi, 0.0) << "xi = " << xi << ", j = " << j;
      }
    }
    EXPECT_NEAR(all, 1.0, 1e-15);
    EXPECT_NEAR(moment, first_moment(xi - std::floor(xi), Kernel::Cosine4), 1e-14);
  }
}

TEST(DeltaKernel, StencilPairMatchesSeparateStencils) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uxi(-5.0, 5.0);
  for (Kernel k : kKernels)
    for (int t = 0; t < 1000; ++t) {
      const double xi = t < 4 ? 0.5 * t : uxi(rng);  // include the exact switch points
      const auto pair = stencil_pair(xi, k);
      for (int o = 0; o < 2; ++o) {
        const Stencil1D one = stencil1d(xi - 0.5 * o, k);
        ASSERT_EQ(pair[o].i0, one.i0) << "xi = " << xi;
        for (int m = 0; m < kMaxSupport; ++m)
          EXPECT_NEAR(pair[o].w[m], one.w[m], 1e-15) << "xi = " << xi;
      }
    }
}

TEST(DeltaKernel, PeskinFirstMomentVanishes) {
  for (int t = 0; t < 1000; ++t) EXPECT_NEAR(first_moment(t / 1000.0, Kernel::Peskin4), 0.0, 1e-15);
}

TEST(DeltaKernel, CosineFirstMomentIsSmallButNotZero) {
  // Σ_j (r − j) φ(r − j) = u − ½ + (cos(πu/2) − sin(πu/2))/2 for the cosine kernel: zero at
  // integer and half-integer r only, at most 0.0211 in magnitude. This is why the cosine kernel
  // does not interpolate linear fields exactly.
  EXPECT_NEAR(first_moment(0.0, Kernel::Cosine4), 0.0, 1e-15);
  EXPECT_NEAR(first_moment(0.5, Kernel::Cosine4), 0.0, 1e-15);
  double peak = 0.0;
  for (int t = 0; t < 10000; ++t) {
    const double u = t / 10000.0;
    const double m1 = first_moment(u, Kernel::Cosine4);
    const double h = 0.5 * std::numbers::pi * u;
    EXPECT_NEAR(m1, u - 0.5 + 0.5 * (std::cos(h) - std::sin(h)), 1e-15);
    peak = std::max(peak, std::abs(m1));
  }
  EXPECT_GT(peak, 0.021);
  EXPECT_LT(peak, 0.0212);
}

TEST(Spread, SingleNodeMatchesTensorKernelOnEachStaggering) {
  // One node near the periodic corner: every face value is F δ_h(x_face − X) with the
  // component's own offsets, using the shortest periodic distance.
  const Grid& g = kGrid;
  const Vec3 X(0.07, 1.33, g.Lz - 0.04), F(0.3, -1.1, 0.7);
  for (Kernel k : kKernels) {
    Velocity f(g);
    spread(g, {X}, {F}, f, k);
    for (int c = 0; c < 3; ++c) {
      const Field& fc = component(f, c);
      int nonzero = 0;
      for (int j = 0; j < fc.planes; ++j)
        for (int kk = 0; kk < g.nz; ++kk)
          for (int i = 0; i < g.nx; ++i) {
            Vec3 d = position(g, kFaceLoc[c], i, j, kk) - X;
            d.x() -= g.Lx * std::round(d.x() / g.Lx);
            d.z() -= g.Lz * std::round(d.z() / g.Lz);
            const double want = F[c] * kernel_phi(d.x() / g.dx(), k) *
                                kernel_phi(d.y() / g.dy(), k) * kernel_phi(d.z() / g.dz(), k) /
                                dv(g);
            EXPECT_NEAR(fc(i, j, kk), want, 1e-13) << "component " << c;
            nonzero += fc(i, j, kk) != 0.0;
          }
      EXPECT_EQ(nonzero, support(k) * support(k) * support(k)) << "component " << c;
    }
  }
}

TEST(Spread, ConservesTotalForce) {
  std::mt19937 rng(2);
  const Grid& g = kGrid;
  const Points X = random_nodes(g, 500, rng), F = random_vectors(500, rng);
  Vec3 total = Vec3::Zero();
  for (const auto& p : F) total += p;
  for (Kernel k : kKernels) {
    Velocity f(g);
    spread(g, X, F, f, k);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum(component(f, c)) * dv(g), total[c], 1e-12);
    // Scalar spreading at every location conserves too.
    std::vector<double> q(X.size());
    for (std::size_t n = 0; n < X.size(); ++n) q[n] = F[n].x();
    for (Loc loc : {Loc::Centre, Loc::XFace, Loc::YFace, Loc::ZFace}) {
      Field s(g, loc == Loc::YFace ? g.ny + 1 : g.ny);
      spread_scalar(g, X, q, s, loc, k);
      EXPECT_NEAR(sum(s) * dv(g), total.x(), 1e-12);
    }
  }
}

TEST(Spread, IsAdjointToInterpolation) {
  std::mt19937 rng(3);
  const Grid& g = kGrid;
  const Points X = random_nodes(g, 300, rng), F = random_vectors(300, rng);
  for (Kernel k : kKernels) {
    Velocity u(g), f(g);
    randomise(u.u, rng);
    randomise(u.v, rng);
    randomise(u.w, rng);
    spread(g, X, F, f, k);
    Points U;
    interpolate(g, u, X, U, k);
    double grid_side = 0.0, front_side = 0.0, scale = 0.0;
    for (int c = 0; c < 3; ++c) grid_side += dot(component(f, c), component(u, c)) * dv(g);
    for (std::size_t n = 0; n < X.size(); ++n) {
      front_side += F[n].dot(U[n]);
      scale += F[n].norm() * U[n].norm();
    }
    EXPECT_NEAR(grid_side, front_side, 1e-14 * scale);

    // Same for a cell-centred scalar.
    std::vector<double> q(X.size()), Q;
    for (std::size_t n = 0; n < X.size(); ++n) q[n] = F[n].z();
    Field s(g, g.ny), phi(g, g.ny);
    randomise(phi, rng);
    spread_scalar(g, X, q, s, Loc::Centre, k);
    interpolate_scalar(g, phi, X, Q, Loc::Centre, k);
    double a = 0.0, sc = 0.0;
    for (std::size_t n = 0; n < X.size(); ++n) {
      a += q[n] * Q[n];
      sc += std::abs(q[n] * Q[n]);
    }
    EXPECT_NEAR(dot(s, phi) * dv(g), a, 1e-14 * sc);
  }
}

TEST(Spread, InterpolationOfLinearField) {
  // u_c = a_c + b_c·x on each component's own faces, nodes clear of the periodic seam.
  // Exact with a zero first moment (Peskin4, Roma3, Bao6); with Cosine4 the error is bounded by
  // the first moment (≤ 0.0212 cells).
  std::mt19937 rng(4);
  const Grid& g = kGrid;
  const Points X = random_nodes(g, 200, rng, true);
  const Vec3 a(0.3, -0.2, 0.5);
  const Eigen::Matrix3d b{{1.0, -2.0, 0.5}, {0.7, 0.4, -1.5}, {-0.3, 2.0, 1.2}};
  Velocity u(g);
  for (int c = 0; c < 3; ++c) {
    Field& fc = component(u, c);
    for (int j = 0; j < fc.planes; ++j)
      for (int k = 0; k < g.nz; ++k)
        for (int i = 0; i < g.nx; ++i)
          fc(i, j, k) = a[c] + b.row(c).dot(position(g, kFaceLoc[c], i, j, k));
  }
  const Vec3 h(g.dx(), g.dy(), g.dz());
  for (Kernel k : kKernels) {
    Points U;
    interpolate(g, u, X, U, k);
    for (std::size_t n = 0; n < X.size(); ++n) {
      const Vec3 exact = a + b * X[n];
      for (int c = 0; c < 3; ++c) {
        const double tol =
            k != Kernel::Cosine4 ? 1e-13 : 0.0212 * b.row(c).cwiseAbs().dot(h) + 1e-13;
        EXPECT_NEAR(U[n][c], exact[c], tol) << "component " << c;
      }
    }
  }
}

TEST(Spread, ConservesTorqueWithPeskinKernel) {
  // Σ_faces x_face × f dV = Σ_n X_n × F_n needs the first moment, so it holds exactly for
  // the kernels with a zero first moment only; nodes stay clear of the periodic seam so x_face
  // is unambiguous.
  std::mt19937 rng(5);
  const Grid& g = kGrid;
  const Points X = random_nodes(g, 300, rng, true), F = random_vectors(300, rng);
  Vec3 want = Vec3::Zero();
  for (std::size_t n = 0; n < X.size(); ++n) want += X[n].cross(F[n]);
  for (Kernel kern : kMomentKernels) {
  Velocity f(g);
  spread(g, X, F, f, kern);
  Vec3 torque = Vec3::Zero();
  for (int c = 0; c < 3; ++c) {
    const Field& fc = component(f, c);
    for (int j = 0; j < fc.planes; ++j)
      for (int k = 0; k < g.nz; ++k)
        for (int i = 0; i < g.nx; ++i) {
          Vec3 fv = Vec3::Zero();
          fv[c] = fc(i, j, k);
          torque += position(g, kFaceLoc[c], i, j, k).cross(fv) * dv(g);
        }
  }
  EXPECT_NEAR((torque - want).norm(), 0.0, 1e-12);
  }
}

TEST(Spread, IndependentOfThreadCount) {
  std::mt19937 rng(6);
  const Grid g{32, 32, 16, 10.0, 10.0, 5.0};
  const Points X = random_nodes(g, 4000, rng), F = random_vectors(4000, rng);
  Velocity u(g);
  randomise(u.u, rng);
  randomise(u.v, rng);
  randomise(u.w, rng);
  const int saved = omp_get_max_threads();
  auto run = [&](int threads, Velocity& f, Points& U, Field& s) {
    omp_set_num_threads(threads);
    spread(g, X, F, f);
    interpolate(g, u, X, U);
    spread_component(DeltaStencils(g, X), F, 1, s, Loc::Centre);
  };
  Velocity f1(g), f2(g);
  Field s1(g, g.ny), s2(g, g.ny);
  Points U1, U2;
  run(1, f1, U1, s1);
  run(2, f2, U2, s2);
  omp_set_num_threads(saved);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(component(f1, c).data, component(f2, c).data);
  EXPECT_EQ(s1.data, s2.data);
  ASSERT_EQ(U1.size(), U2.size());
  for (std::size_t n = 0; n < U1.size(); ++n) EXPECT_EQ(U1[n], U2[n]);
}

TEST(Spread, WritesOnlyTheTouchedPlanesAndClearPlanesZeroesThem) {
  // The front solver zeroes only touched_planes of its force buffer before the next spread
  // (front_solver.cpp). Every nonzero value of every component must lie in that range — u and
  // w use the cell-centred y stencils, v the face ones — and clear_planes must leave nothing.
  std::mt19937 rng(11);
  for (Kernel k : kKernels) {
    // Nodes in a band, so that the range is a strict part of the grid, one of them folded at
    // the bottom wall.
    Points X = random_nodes(kGrid, 60, rng);
    for (auto& x : X) x.y() = 0.9 + 0.3 * (x.y() / kGrid.Ly);
    X[0].y() = 0.3 * kGrid.dy();
    const Points F = random_vectors(X.size(), rng);
    const DeltaStencils st(kGrid, X, k);
    Velocity f(kGrid);
    spread(st, F, f);
    const PlaneRange r = touched_planes(st);
    ASSERT_LE(r.lo, r.hi);
    int lo = 1 << 30, hi = -1;
    for (int c = 0; c < 3; ++c) {
      const Field& fc = component(f, c);
      for (int j = 0; j < fc.planes; ++j)
        for (std::size_t m = 0; m < kGrid.plane(); ++m)
          if (fc.data[kGrid.plane() * j + m] != 0.0) {
            lo = std::min(lo, j);
            hi = std::max(hi, j);
          }
    }
    EXPECT_GE(lo, r.lo);
    EXPECT_LE(hi, r.hi);
    EXPECT_LT(r.hi, kGrid.ny - 1);  // a strict part: clearing everything would not be tested
    clear_planes(f, r);
    for (int c = 0; c < 3; ++c)
      for (double v : component(f, c).data) ASSERT_EQ(v, 0.0);
  }
  Velocity f(kGrid);
  component(f, 1).data.back() = 1.0;  // plane ny of v: cleared only when in range
  clear_planes(f, {0, kGrid.ny - 1});
  EXPECT_EQ(component(f, 1).data.back(), 1.0);
  clear_planes(f, {kGrid.ny, kGrid.ny});
  EXPECT_EQ(component(f, 1).data.back(), 0.0);
}

TEST(Spread, RejectsNodesNearTheWall) {
  // Keep2Cells refuses nodes within 2 dy; Mirror (the default) only those within 0.25 dy.
  const Grid& g = kGrid;
  const double dy = g.dy();
  for (double y : {1.9 * dy, g.Ly - 1.9 * dy, -0.5, g.Ly + 1.0}) {
    const Points X{Vec3(1.0, 1.5, 0.5), Vec3(1.0, y, 0.5)};
    try {
      DeltaStencils st(g, X, Kernel::Cosine4, WallMode::Keep2Cells);
      ADD_FAILURE() << "no error for y = " << y;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("cells of the wall"), std::string::npos) << e.what();
    }
  }
  for (double y : {0.2 * dy, g.Ly - 0.2 * dy, -0.5})
    EXPECT_THROW(DeltaStencils(g, {Vec3(1.0, y, 0.5)}), std::runtime_error) << y;
  EXPECT_NO_THROW(DeltaStencils(g, {Vec3(1.0, 0.3 * dy, 0.5)}));
  // Keep2Cells refuses what the kernel would reach beyond the wall: W/2 cells.
  EXPECT_THROW(DeltaStencils(g, {Vec3(1.0, 2.9 * dy, 0.5)}, Kernel::Bao6, WallMode::Keep2Cells),
               std::runtime_error);
  EXPECT_NO_THROW(DeltaStencils(g, {Vec3(1.0, 1.6 * dy, 0.5)}, Kernel::Roma3, WallMode::Keep2Cells));
  EXPECT_NO_THROW(DeltaStencils(g, {Vec3(1.0, 0.3 * dy, 0.5)}, Kernel::Bao6));
  EXPECT_THROW(DeltaStencils(g, {Vec3(1.0, std::nan(""), 0.5)}), std::runtime_error);
}

TEST(Spread, MirrorAtTheWallsInterpolatesCouetteExactly) {
  // The no-slip ghost cells extend u = U y/L_y linearly through both walls, so with a kernel of
  // zero first moment (Peskin4) the mirrored interpolation is exact right up to the walls.
  const Grid& g = kGrid;
  const double U = 2.5;
  Velocity u(g);
  for (int j = 0; j < g.ny; ++j)
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) u.u(i, j, k) = U * (j + 0.5) / g.ny;
  Points X;
  for (double e : {0.3, 0.7, 1.2, 1.6, 2.5}) {
    X.push_back(Vec3(0.37, e * g.dy(), 0.81));
    X.push_back(Vec3(1.13, g.Ly - e * g.dy(), 0.22));
  }
  for (Kernel k : kMomentKernels) {
    Points V;
    interpolate(DeltaStencils(g, X, k), u, V, U);
    for (std::size_t n = 0; n < X.size(); ++n) {
      EXPECT_NEAR(V[n].x(), U * X[n].y() / g.Ly, 1e-12) << "y = " << X[n].y();
      EXPECT_EQ(V[n].y(), 0.0);
    }
  }
}

TEST(Spread, MirrorKeepsAdjointnessNearTheWalls) {
  const Grid& g = kGrid;
  std::mt19937 gen(17);
  std::uniform_real_distribution<double> r(-1, 1);
  Velocity u(g), f(g);
  for (Field* c : {&u.u, &u.v, &u.w})
    for (double& x : c->data) x = r(gen);
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) u.v(i, 0, k) = u.v(i, g.ny, k) = 0.0;
  Points X, F;
  for (int n = 0; n < 40; ++n) {
    const double y = (n % 2 ? 0.3 : g.ny - 1.7) * g.dy() + 0.03 * n * g.dy();
    X.push_back(Vec3(0.1 * n, y, 0.05 * n));
    F.push_back(Vec3(r(gen), r(gen), r(gen)));
  }
  for (Kernel kern : kKernels) {  // the folds of the 3- and 6-point stencils too
    for (Field* c : {&f.u, &f.v, &f.w}) std::fill(c->data.begin(), c->data.end(), 0.0);
    const DeltaStencils st(g, X, kern);
    spread(st, F, f);
    Points V;
    interpolate(st, u, V);
    double lhs = 0, rhs = 0;
    const double dV = g.dx() * g.dy() * g.dz();
    for (int c = 0; c < 3; ++c) {
      const Field& a = c == 0 ? f.u : c == 1 ? f.v : f.w;
      const Field& b = c == 0 ? u.u : c == 1 ? u.v : u.w;
      for (std::size_t m = 0; m < a.data.size(); ++m) lhs += a.data[m] * b.data[m] * dV;
    }
    for (std::size_t n = 0; n < X.size(); ++n) rhs += F[n].dot(V[n]);
    EXPECT_NEAR(lhs, rhs, 1e-12 * (std::abs(lhs) + 1));
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) {
        EXPECT_EQ(f.v(i, 0, k), 0.0);
        EXPECT_EQ(f.v(i, g.ny, k), 0.0);
      }
  }
}

TEST(Spread, NeverTouchesTheWallFaces) {
  // Nodes exactly at the kernel's reach (2 dy, 3 dy for Bao6) from either wall are allowed; v on
  // the wall faces j = 0, ny stays zero, and the force is still conserved.
  const Grid& g = kGrid;
  const Points F{Vec3(1, 2, 3), Vec3(-1, 5, 2)};
  for (Kernel k : kKernels) {
    const double e = std::max(2.0, 0.5 * support(k)) * g.dy();
    const Points X{Vec3(0.5, e, 0.3), Vec3(1.7, g.Ly - e, 0.9)};
    Velocity f(g);
    spread(g, X, F, f, k);
    for (int kk = 0; kk < g.nz; ++kk)
      for (int i = 0; i < g.nx; ++i) {
        EXPECT_EQ(f.v(i, 0, kk), 0.0);
        EXPECT_EQ(f.v(i, g.ny, kk), 0.0);
      }
    EXPECT_NEAR(sum(f.v) * dv(g), 7.0, 1e-12);
    EXPECT_NEAR(sum(f.u) * dv(g), 0.0, 1e-12);
  }
}

TEST(Spread, RejectsMismatchedSizes) {
  const Grid& g = kGrid;
  Velocity f(g);
  const Points X{Vec3(1.0, 1.5, 0.5)};
  EXPECT_THROW(spread(g, X, Points(2, Vec3::Zero()), f), std::invalid_argument);
  Field wrong(g, g.ny);
  EXPECT_THROW(spread_scalar(g, X, {1.0}, wrong, Loc::YFace), std::invalid_argument);
}
