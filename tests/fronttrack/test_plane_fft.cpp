// The plane transform of the FFT solvers (plane_fft.hpp) against a direct DFT, its round trip,
// the unaligned path, and whether the compiled-in wisdom is in use at the paper's plane.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include "plane_fft.hpp"

using namespace caps::ft;

namespace {

// Largest |FFT − direct DFT| / max |DFT| over every mode of a random nz × nx plane.
double dft_error(int nx, int nz, unsigned flags, int offset = 0) {
  const int nh = nx / 2 + 1;
  std::mt19937 rng(nx * 31 + nz);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  // offset: doubles by which the real plane is shifted from an fftw_malloc boundary.
  FftwArray<double> mem(static_cast<std::size_t>(nx) * nz + 1);
  double* x = mem.p + offset;
  for (int i = 0; i < nx * nz; ++i) x[i] = U(rng);
  FftwArray<fftw_complex> spec(static_cast<std::size_t>(nh) * nz);
  PlaneFft fft(nx, nz, flags);
  fft.forward(x, spec.p);
  double err = 0.0, scale = 0.0;
  for (int kz = 0; kz < nz; ++kz)
    for (int kx = 0; kx < nh; ++kx) {
      std::complex<double> s = 0.0;
      for (int z = 0; z < nz; ++z)
        for (int i = 0; i < nx; ++i)
          s += x[z * nx + i] * std::polar(1.0, -2.0 * std::numbers::pi *
                                                   (double(kx) * i / nx + double(kz) * z / nz));
      const std::complex<double> f(spec.p[kz * nh + kx][0], spec.p[kz * nh + kx][1]);
      err = std::max(err, std::abs(f - s));
      scale = std::max(scale, std::abs(s));
    }
  return err / scale;
}

}  // namespace

TEST(PlaneFft, MatchesDirectDft) {
  EXPECT_LT(dft_error(96, 48, FFTW_ESTIMATE), 1e-13);  // a shape of the compiled-in wisdom
  EXPECT_LT(dft_error(20, 10, FFTW_ESTIMATE), 1e-13);  // not one: FFTW's ESTIMATE plans
  EXPECT_LT(dft_error(15, 9, FFTW_ESTIMATE), 1e-13);   // odd sizes
  EXPECT_LT(dft_error(16, 8, FFTW_MEASURE), 1e-13);
  EXPECT_LT(dft_error(96, 48, FFTW_ESTIMATE, 1), 1e-13);  // unaligned arrays: the second set
}

TEST(PlaneFft, RoundTripIsScaledIdentity) {
  const int nx = 64, nz = 32, nh = nx / 2 + 1;
  FftwArray<double> x(nx * nz), y(nx * nz);
  FftwArray<fftw_complex> spec(nh * nz);
  for (int i = 0; i < nx * nz; ++i) x.p[i] = std::sin(0.37 * i) + 0.1 * (i % 5);
  PlaneFft fft(nx, nz, FFTW_ESTIMATE);
  fft.forward(x.p, spec.p);
  fft.inverse(spec.p, y.p);
  double err = 0.0;
  for (int i = 0; i < nx * nz; ++i) err = std::max(err, std::abs(y.p[i] / (nx * nz) - x.p[i]));
  EXPECT_LT(err, 1e-14);
}

TEST(PlaneFft, EstimatePlansAreTheSameBits) {
  // Two objects (as in two processes: ESTIMATE and wisdom plans are built without timing) give
  // the same bits.
  const int nx = 96, nz = 48, nh = nx / 2 + 1;
  FftwArray<double> x(nx * nz);
  FftwArray<fftw_complex> a(nh * nz), b(nh * nz);
  for (int i = 0; i < nx * nz; ++i) x.p[i] = std::cos(0.11 * i);
  PlaneFft(nx, nz, FFTW_ESTIMATE).forward(x.p, a.p);
  PlaneFft(nx, nz, FFTW_ESTIMATE).forward(x.p, b.p);
  for (int m = 0; m < nh * nz; ++m) {
    ASSERT_EQ(a.p[m][0], b.p[m][0]);
    ASSERT_EQ(a.p[m][1], b.p[m][1]);
  }
}

TEST(PlaneFft, PaperPlaneUsesCompiledInWisdom) {
  // Where FFTW cannot use the wisdom (another FFTW build or CPU), the solvers are correct but
  // take FFTW's slower ESTIMATE plans; the skip says so in the test log.
  if (!PlaneFft(96, 48, FFTW_ESTIMATE).from_wisdom())
    GTEST_SKIP() << "FFTW " << fftw_version
                 << " does not take the compiled-in wisdom here: ESTIMATE plans (slower)";
  for (auto [nx, nz] : kWisdomShapes) EXPECT_TRUE(PlaneFft(nx, nz, FFTW_ESTIMATE).from_wisdom()) << nx << " × " << nz;
  EXPECT_FALSE(PlaneFft(40, 20, FFTW_ESTIMATE).from_wisdom());
}
