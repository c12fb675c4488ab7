// Cost of the front ↔ grid transfer at production size: 10242 nodes (icosphere level 5, radius a)
// on the 96 × 96 × 48 grid of the 10a × 10a × 5a box, centre 1.5a above the wall. Argument:
// number of OpenMP threads (BM_Stencils: and the kernel). "Stencils" is the per-node kernel-weight setup into a reused
// DeltaStencils; the Grid-taking calls (Spread, Interpolate) build a fresh one each time, the
// *Precomputed ones exclude it.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "mesh/icosphere.hpp"
#include "spread_interp.hpp"

using namespace caps;
using namespace caps::ft;

namespace {

const Grid kGrid{96, 96, 48, 10.0, 10.0, 5.0};

const Points& nodes() {
  static const Points x = icosphere(5, 1.0, Vec3(5.0, 1.5, 2.5)).x;
  return x;
}

Points forces() {
  Points F(nodes().size());
  for (std::size_t n = 0; n < F.size(); ++n) F[n] = nodes()[n] - Vec3(5.0, 1.5, 2.5);
  return F;
}

void set_threads(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  st.counters["nodes"] = static_cast<double>(nodes().size());
}

void BM_Stencils(benchmark::State& st) {
  set_threads(st);
  const Kernel k = st.range(1) ? Kernel::Peskin4 : Kernel::Cosine4;
  DeltaStencils s;
  for (auto _ : st) {
    s.assign(kGrid, nodes(), k);
    benchmark::DoNotOptimize(s.y[0].data());
  }
}

void BM_Spread(benchmark::State& st) {
  set_threads(st);
  const Points F = forces();
  Velocity f(kGrid);
  for (auto _ : st) {
    spread(kGrid, nodes(), F, f);
    benchmark::DoNotOptimize(f.u.data.data());
  }
}

void BM_SpreadPrecomputed(benchmark::State& st) {
  set_threads(st);
  const Points F = forces();
  const DeltaStencils s(kGrid, nodes());
  Velocity f(kGrid);
  for (auto _ : st) {
    spread(s, F, f);
    benchmark::DoNotOptimize(f.u.data.data());
  }
}

void BM_Interpolate(benchmark::State& st) {
  set_threads(st);
  Velocity u(kGrid);
  for (auto* c : {&u.u, &u.v, &u.w})
    for (std::size_t i = 0; i < c->data.size(); ++i) c->data[i] = 1e-6 * static_cast<double>(i % 977);
  Points U;
  for (auto _ : st) {
    interpolate(kGrid, u, nodes(), U);
    benchmark::DoNotOptimize(U.data());
  }
}

void BM_InterpolatePrecomputed(benchmark::State& st) {
  set_threads(st);
  Velocity u(kGrid);
  for (auto* c : {&u.u, &u.v, &u.w})
    for (std::size_t i = 0; i < c->data.size(); ++i) c->data[i] = 1e-6 * static_cast<double>(i % 977);
  const DeltaStencils s(kGrid, nodes());
  Points U;
  for (auto _ : st) {
    interpolate(s, u, U);
    benchmark::DoNotOptimize(U.data());
  }
}

}  // namespace

// Arguments: threads; the kernel: 0 the cosine one, 1 Peskin's 4-point (the case files' default).
BENCHMARK(BM_Stencils)->Args({1, 0})->Args({2, 0})->Args({1, 1})->Args({2, 1})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Spread)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpreadPrecomputed)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Interpolate)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InterpolatePrecomputed)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
