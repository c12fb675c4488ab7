#pragma once
// The real 2-D FFT of one y plane (nz × nx, x fastest), in FFTW's r2c layout (nz × (nx/2 + 1)
// complex modes, m = kz·(nx/2 + 1) + kx), unnormalised, for the FFT solvers (fft_solver.hpp,
// shear_helmholtz.hpp). Done as two passes of 1-D transforms: r2c along x of the nz rows, then
// c2c along z of the nx/2 + 1 columns, in place (inverse: the reverse).
//
// Plans, and why (96 × 48, the paper's plane; µs per forward + inverse pair over the 96 planes of
// a field, one core):
//   FFTW's 2-D ESTIMATE plan      21–27 (the previous solvers; 27 with FFTW_UNALIGNED)
//   the 1-D pair, ESTIMATE        21
//   the 1-D pair, MEASURE         13
// MEASURE times candidate plans, so its choice can differ between processes, and a resumed run
// would not repeat an uninterrupted one bit for bit. So the measured plans are frozen: the
// wisdom of the 1-D pair at the plane shapes of the suites (kWisdomShapes) was measured once
// (the `ft_fftw_wisdom` tool) and is compiled in (fftw_wisdom.inc). An ESTIMATE request builds
// its plans from that wisdom, without timing, the same in every process; at another shape, or
// where FFTW cannot use the wisdom (another FFTW build or CPU), it gets FFTW's ESTIMATE plans,
// also the same in every process. A MEASURE request measures (using the wisdom where it holds).
//
// Plans are made on SIMD-aligned arrays; an execute on arrays of another alignment
// (fftw_alignment_of ≠ 0) takes a second set planned with FFTW_UNALIGNED (slower, and not
// bitwise the same). Execution is thread-safe (one plan, different arrays); construction and
// destruction take the planner mutex.
#include <fftw3.h>

#include <string>
#include <utility>
#include <vector>

#include "fftw_memory.hpp"

namespace caps::ft {

class PlaneFft {
 public:
  // flags: FFTW_ESTIMATE (deterministic) or FFTW_MEASURE.
  PlaneFft(int nx, int nz, unsigned flags);
  // out ← FFT(in); in is kept.
  void forward(const double* in, fftw_complex* out) const;
  // out ← FFT⁻¹(in), unnormalised (× nx·nz); in is overwritten.
  void inverse(fftw_complex* in, double* out) const;
  // Whether every aligned plan came from the compiled-in wisdom.
  bool from_wisdom() const { return from_wisdom_; }

 private:
  struct Plans {
    OwnedPlan rows_r2c, cols_fwd, cols_bwd, rows_c2r;
  };
  Plans aligned_, unaligned_;
  bool from_wisdom_ = false;
};

// The (nx, nz) plane shapes of the compiled-in wisdom: every grid of the suites and box checks.
extern const std::vector<std::pair<int, int>> kWisdomShapes;

// FFTW's wisdom text of the aligned plans of PlaneFft at the given shapes, measured now in a
// planner that has forgotten all wisdom (FFTW_MEASURE): what fftw_wisdom.inc holds. Leaves the
// process's wisdom to that.
std::string measure_plane_wisdom(const std::vector<std::pair<int, int>>& shapes);

}  // namespace caps::ft
