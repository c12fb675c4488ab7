// Time per front-tracking step at the paper's resolution (96 × 96 × 48 grid, 10242-node
// neo-Hookean membrane at h0 = 1.2, ε = 0.6), split into its parts, against the bare FFT
// skeleton measured in the same run: 2-D real forward and inverse FFTs of every y plane plus
// one tridiagonal sweep per Fourier mode. The target is step / skeleton ≤ 8 (README, Benchmarks).
// BM_FrontTrackingStep/λ: the same step with viscosity ratio λ (λ = 1 takes the direct
// constant-μ path, λ ≠ 1 the indicator function and the conjugate-gradient viscous solve).
#include <benchmark/benchmark.h>
#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <complex>
#include <vector>

#include "front_solver.hpp"
#include "plane_fft.hpp"
#include "io/case_file.hpp"

using namespace caps;

namespace {

const char* kCase = R"(
[particle]
capillary = 0.6
mesh_level = 5
h0 = 1.2
[fronttrack]
domain = [10.0, 10.0, 5.0]
cells = [96, 96, 48]
)";


void BM_FftSkeleton(benchmark::State& st) {
  const int nx = 96, ny = 96, nz = 48, nh = nx / 2 + 1;
  std::vector<double> real(static_cast<std::size_t>(nx) * nz * ny, 1.0);
  std::vector<std::complex<double>> spec(static_cast<std::size_t>(nh) * nz * ny);
  int n[2] = {nz, nx};
  fftw_plan fwd = fftw_plan_many_dft_r2c(2, n, 1, real.data(), nullptr, 1, nx * nz,
                                         reinterpret_cast<fftw_complex*>(spec.data()), nullptr, 1,
                                         nh * nz, FFTW_ESTIMATE);
  fftw_plan inv = fftw_plan_many_dft_c2r(2, n, 1, reinterpret_cast<fftw_complex*>(spec.data()),
                                         nullptr, 1, nh * nz, real.data(), nullptr, 1, nx * nz,
                                         FFTW_ESTIMATE);
  const std::size_t modes = static_cast<std::size_t>(nh) * nz;
  std::vector<std::complex<double>> c(ny);
  for (auto _ : st) {
#pragma omp parallel for schedule(static)
    for (int j = 0; j < ny; ++j)
      fftw_execute_dft_r2c(fwd, real.data() + static_cast<std::size_t>(j) * nx * nz,
                           reinterpret_cast<fftw_complex*>(spec.data() + j * modes));
#pragma omp parallel for schedule(static)
    for (std::size_t m = 0; m < modes; ++m) {  // Thomas sweep of a fixed tridiagonal (−1, 4, −1)
      std::complex<double> prev = 0.0;
      for (int j = 0; j < ny; ++j) {
        auto& v = spec[j * modes + m];
        v = (v + prev) * 0.25;
        prev = v;
      }
      for (int j = ny - 2; j >= 0; --j) spec[j * modes + m] += 0.25 * spec[(j + 1) * modes + m];
    }
#pragma omp parallel for schedule(static)
    for (int j = 0; j < ny; ++j)
      fftw_execute_dft_c2r(inv, reinterpret_cast<fftw_complex*>(spec.data() + j * modes),
                           real.data() + static_cast<std::size_t>(j) * nx * nz);
    benchmark::DoNotOptimize(real.data());
  }
  fftw_destroy_plan(fwd);
  fftw_destroy_plan(inv);
}

// The same skeleton with the solvers' own plane transform (plane_fft.hpp: the 1-D row and column
// plans of the compiled-in wisdom) in place of FFTW's 2-D ESTIMATE plan: the floor of today's
// transforms, for a second ratio (README, Benchmarks). BM_FftSkeleton stays the fixed baseline.
// Its y sweep repeats BM_FftSkeleton's rather than sharing a function with it: factoring the sweep
// out slowed that fixed baseline by ≈ 4 % (2.80 → 2.92 ms, alternated runs).
void BM_FftSkeletonPlaneFft(benchmark::State& st) {
  const int nx = 96, ny = 96, nz = 48, nh = nx / 2 + 1;
  const std::size_t modes = static_cast<std::size_t>(nh) * nz, ps = (modes + 3) / 4 * 4;
  ft::FftwArray<double> real(static_cast<std::size_t>(nx) * nz * ny);
  ft::FftwArray<fftw_complex> spec(ps * ny);
  std::fill(real.p, real.p + static_cast<std::size_t>(nx) * nz * ny, 1.0);
  const ft::PlaneFft fft(nx, nz, FFTW_ESTIMATE);
  auto* c = reinterpret_cast<std::complex<double>*>(spec.p);
  for (auto _ : st) {
#pragma omp parallel for schedule(static)
    for (int j = 0; j < ny; ++j)
      fft.forward(real.p + static_cast<std::size_t>(j) * nx * nz, spec.p + j * ps);
#pragma omp parallel for schedule(static)
    for (std::size_t m = 0; m < modes; ++m) {
      std::complex<double> prev = 0.0;
      for (int j = 0; j < ny; ++j) {
        auto& v = c[j * ps + m];
        v = (v + prev) * 0.25;
        prev = v;
      }
      for (int j = ny - 2; j >= 0; --j) c[j * ps + m] += 0.25 * c[(j + 1) * ps + m];
    }
#pragma omp parallel for schedule(static)
    for (int j = 0; j < ny; ++j)
      fft.inverse(spec.p + j * ps, real.p + static_cast<std::size_t>(j) * nx * nz);
    benchmark::DoNotOptimize(real.p);
  }
  st.counters["from_wisdom"] = fft.from_wisdom();
}

void BM_FrontTrackingStep(benchmark::State& st) {
  Case c = parse_case(kCase, "bench");
  c.particle.viscosity_ratio = static_cast<double>(st.range(0)) / 10.0;
  c.fronttrack.base_advection = st.range(1) ? "implicit" : "explicit";
  ft::FrontSolver s(c);
  const double dt = s.automatic_dt();
  s.step(dt);  // warm-up: factorisations, first-touch
  s.flow().timers = ft::StepTimers{};
  for (auto _ : st) s.step(dt);
  const auto& tm = s.flow().timers;
  const double n = static_cast<double>(tm.steps);
  st.counters["advection_ms"] = 1e3 * tm.advection / n;
  st.counters["viscous_ms"] = 1e3 * tm.viscous / n;
  st.counters["poisson_ms"] = 1e3 * tm.poisson / n;
  st.counters["membrane_ms"] = 1e3 * tm.membrane / n;
  st.counters["spread_interp_ms"] = 1e3 * tm.spread_interp / n;
  st.counters["indicator_ms"] = 1e3 * tm.indicator / n;
  st.counters["cg_iterations"] = s.flow().last_viscous_iterations;
  st.counters["threads"] = omp_get_max_threads();
  // The automatic step at the start (Couette flow): the cost of a unit of time is step / dt.
  st.counters["dt"] = dt;
  st.counters["implicit_base"] = static_cast<double>(st.range(1));
}

}  // namespace

BENCHMARK(BM_FftSkeleton)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FftSkeletonPlaneFft)->UseRealTime()->Unit(benchmark::kMillisecond);
// Arguments: 10 λ (λ = 1, 0.2, 5); the base-flow advection implicit (1) or explicit (0).
BENCHMARK(BM_FrontTrackingStep)->Args({10, 1})->Args({10, 0})->Args({2, 1})->Args({50, 1})->UseRealTime()
    ->Unit(benchmark::kMillisecond)->MinTime(5.0);
BENCHMARK_MAIN();
