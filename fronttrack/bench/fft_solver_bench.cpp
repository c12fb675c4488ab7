// FFT direct solver at production size (96 × 96 × 48), against the floor it cannot beat: a bare
// FFTW r2c + c2r of every y plane with the same plan type and the same OpenMP split over planes.
// The argument is the OpenMP thread count. BM_ShearHelmholtzSolve is the predictor's solve with the
// Couette advection implicit (shear_helmholtz.hpp) on the paper's box, to be read against
// BM_HelmholtzCellSolveEstimate: the same size and the Estimate plans both use in the flow solver.
#include <benchmark/benchmark.h>
#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <random>
#include <vector>

#include "fft_solver.hpp"
#include "shear_helmholtz.hpp"

using namespace caps::ft;

namespace {

const Grid kGrid{96, 96, 48, 8.0, 4.0, 4.0};

Field random_rhs(Loc loc, bool zero_mean) {
  Field f(kGrid, planes_of(kGrid, loc));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& x : f.data) x = u(rng);
  if (zero_mean) {
    double s = 0.0;
    for (double x : f.data) s += x;
    for (double& x : f.data) x -= s / static_cast<double>(f.data.size());
  }
  return f;
}

void run_solver(benchmark::State& state, Loc loc, Bc bc, double a, double b,
                Planning planning = Planning::Measure) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  FftSolver solver(kGrid, loc, bc, planning);
  const Field f = random_rhs(loc, bc == Bc::Neumann);
  Field phi(kGrid, solver.planes());
  solver.solve(a, b, f, phi);  // factorisation is cached from here on
  for (auto _ : state) {
    solver.solve(a, b, f, phi, 0.0, 1.0);
    benchmark::DoNotOptimize(phi.data.data());
    benchmark::ClobberMemory();
  }
}

void BM_PoissonSolve(benchmark::State& state) {
  run_solver(state, Loc::Centre, Bc::Neumann, 0.0, -1.0);
}
void BM_HelmholtzCellSolve(benchmark::State& state) {
  run_solver(state, Loc::Centre, Bc::Dirichlet, 1.0, 0.01);
}
void BM_HelmholtzFaceSolve(benchmark::State& state) {
  run_solver(state, Loc::YFace, Bc::Dirichlet, 1.0, 0.01);
}
void BM_HelmholtzCellSolveEstimate(benchmark::State& state) {
  run_solver(state, Loc::Centre, Bc::Dirichlet, 1.0, 0.01, Planning::Estimate);
}

// The paper's box 10 × 10 × 5 with U_top = 10 (the cost does not depend on it); c = ρ/2.
void run_shear(benchmark::State& state, Loc loc) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const Grid g{96, 96, 48, 10.0, 10.0, 5.0};
  ShearHelmholtz solver(g, loc, 10.0);
  Field f(g, planes_of(g, loc));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& x : f.data) x = u(rng);
  Field phi(g, planes_of(g, loc));
  solver.solve(1.0, 0.01, 0.5, f, phi);  // factorisation is cached from here on
  for (auto _ : state) {
    solver.solve(1.0, 0.01, 0.5, f, phi, 0.0, loc == Loc::Centre ? 1.0 : 0.0);
    benchmark::DoNotOptimize(phi.data.data());
    benchmark::ClobberMemory();
  }
}
void BM_ShearHelmholtzSolve_Centre(benchmark::State& state) { run_shear(state, Loc::Centre); }
void BM_ShearHelmholtzSolve_YFace(benchmark::State& state) { run_shear(state, Loc::YFace); }

void BM_BareFftwRoundTrip(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const int nx = kGrid.nx, ny = kGrid.ny, nz = kGrid.nz;
  const std::size_t pl = kGrid.plane(), ps = static_cast<std::size_t>(nz) * (nx / 2 + 1);
  const Field f = random_rhs(Loc::Centre, false);
  Field out(kGrid, ny);
  auto* spec = static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * ps * ny));
  auto* scratch = static_cast<double*>(fftw_malloc(sizeof(double) * pl));
  fftw_plan r2c = fftw_plan_dft_r2c_2d(nz, nx, scratch, spec, FFTW_MEASURE);
  fftw_plan c2r = fftw_plan_dft_c2r_2d(nz, nx, spec, scratch, FFTW_MEASURE);
  for (auto _ : state) {
#pragma omp parallel
    {
#pragma omp for schedule(static)
      for (int j = 0; j < ny; ++j)
        fftw_execute_dft_r2c(r2c, const_cast<double*>(f.data.data() + j * pl), spec + j * ps);
#pragma omp for schedule(static)
      for (int j = 0; j < ny; ++j) fftw_execute_dft_c2r(c2r, spec + j * ps, out.data.data() + j * pl);
    }
    benchmark::DoNotOptimize(out.data.data());
    benchmark::ClobberMemory();
  }
  fftw_destroy_plan(r2c);
  fftw_destroy_plan(c2r);
  fftw_free(scratch);
  fftw_free(spec);
}

}  // namespace

// On a shared machine the minimum over repetitions is the meaningful figure:
//   bench_fft_solver --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
void setup(benchmark::internal::Benchmark* b) {
  b->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
  b->ComputeStatistics("min", [](const std::vector<double>& v) {
    return *std::min_element(v.begin(), v.end());
  });
}

BENCHMARK(BM_BareFftwRoundTrip)->Apply(setup);
BENCHMARK(BM_PoissonSolve)->Apply(setup);
BENCHMARK(BM_HelmholtzCellSolve)->Apply(setup);
BENCHMARK(BM_HelmholtzFaceSolve)->Apply(setup);
BENCHMARK(BM_HelmholtzCellSolveEstimate)->Apply(setup);
BENCHMARK(BM_ShearHelmholtzSolve_Centre)->Apply(setup);
BENCHMARK(BM_ShearHelmholtzSolve_YFace)->Apply(setup);

BENCHMARK_MAIN();
