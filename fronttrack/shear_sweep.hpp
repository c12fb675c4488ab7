#pragma once
// The y-sweep kernels of ShearHelmholtz (shear_helmholtz.cpp): the steps of the two-ended Thomas
// elimination of a complex tridiagonal system l x_{j−1} + D_j x_j + l x_{j+1} = r_j (real l,
// complex D_j) on modes [m0, m1) of planes stored as interleaved re/im, with ip one plane of
// complex inverse pivots. The operations are written out with explicit FMAs (where the hardware
// has them), so that every code path — vector body, scalar remainder, any split of the modes
// between threads — rounds identically whatever the compiler's contraction choices.
#include <cmath>
#include <cstddef>

namespace caps::ft::shear_sweep {

// c + a·b and c − a·b with a single rounding where the hardware has FMA.
inline double fma_(double a, double b, double c) {
#ifdef __FMA__
  return std::fma(a, b, c);
#else
  return c + a * b;
#endif
}
inline double fnma(double a, double b, double c) {
#ifdef __FMA__
  return std::fma(-a, b, c);
#else
  return c - a * b;
#endif
}

// x ← x·ip
inline void sweep_scale(double* __restrict x, const double* __restrict ip, std::size_t m0,
                 std::size_t m1) {
  for (std::size_t m = m0; m < m1; ++m) {
    const double r = x[2 * m], i = x[2 * m + 1], pr = ip[2 * m], pi = ip[2 * m + 1];
    x[2 * m] = fnma(i, pi, r * pr);
    x[2 * m + 1] = fma_(r, pi, i * pr);
  }
}
// x ← (x − l·xn)·ip: one elimination step against the already eliminated neighbour xn.
inline void sweep_elim(double* __restrict x, const double* __restrict xn, const double* __restrict ip,
                double l, std::size_t m0, std::size_t m1) {
  for (std::size_t m = m0; m < m1; ++m) {
    const double r = fnma(l, xn[2 * m], x[2 * m]), i = fnma(l, xn[2 * m + 1], x[2 * m + 1]);
    const double pr = ip[2 * m], pi = ip[2 * m + 1];
    x[2 * m] = fnma(i, pi, r * pr);
    x[2 * m + 1] = fma_(r, pi, i * pr);
  }
}
// out ← y − (l·ip)·xn: one back-substitution step (out may be y).
inline void sweep_back(double* out, const double* y, const double* __restrict xn,
                const double* __restrict ip, double l, std::size_t m0, std::size_t m1) {
  for (std::size_t m = m0; m < m1; ++m) {
    const double cr = l * ip[2 * m], ci = l * ip[2 * m + 1], vr = xn[2 * m], vi = xn[2 * m + 1];
    out[2 * m] = y[2 * m] - fnma(ci, vi, cr * vr);
    out[2 * m + 1] = y[2 * m + 1] - fma_(ci, vr, cr * vi);
  }
}
// out ← (r − l·lo − l·hi)·w: the middle row, where the two eliminations meet; lo / hi are absent
// when the middle row is an end row.
template <bool Lo, bool Hi>
void sweep_middle_t(double* __restrict out, const double* __restrict r,
                    const double* __restrict lo, const double* __restrict hi,
                    const double* __restrict w, double l, std::size_t m0, std::size_t m1) {
  for (std::size_t m = m0; m < m1; ++m) {
    double vr = r[2 * m], vi = r[2 * m + 1];
    if constexpr (Lo) {
      vr = fnma(l, lo[2 * m], vr);
      vi = fnma(l, lo[2 * m + 1], vi);
    }
    if constexpr (Hi) {
      vr = fnma(l, hi[2 * m], vr);
      vi = fnma(l, hi[2 * m + 1], vi);
    }
    const double pr = w[2 * m], pi = w[2 * m + 1];
    out[2 * m] = fnma(vi, pi, vr * pr);
    out[2 * m + 1] = fma_(vr, pi, vi * pr);
  }
}
inline void sweep_middle(double* out, const double* r, const double* lo, const double* hi,
                  const double* w, double l, std::size_t m0, std::size_t m1) {
  if (lo && hi)
    sweep_middle_t<true, true>(out, r, lo, hi, w, l, m0, m1);
  else if (lo)
    sweep_middle_t<true, false>(out, r, lo, hi, w, l, m0, m1);
  else if (hi)
    sweep_middle_t<false, true>(out, r, lo, hi, w, l, m0, m1);
  else
    sweep_middle_t<false, false>(out, r, lo, hi, w, l, m0, m1);
}

}  // namespace caps::ft::shear_sweep
