#pragma once
// FFTW's memory and plans as owning types, shared by the FFT solvers (fft_solver.cpp,
// shear_helmholtz.cpp). Arrays come from fftw_malloc so that plans made on them use the SIMD
// codelets; plans are destroyed under the planner mutex, since FFTW's planner is not
// thread-safe (fft_solver.hpp).
#include <fftw3.h>

#include <algorithm>
#include <cstddef>
#include <mutex>
#include <new>

#include "fft_solver.hpp"

namespace caps::ft {

template <class T>
struct FftwArray {
  T* p = nullptr;
  // n elements (one when n = 0, so that p is always a valid SIMD-aligned pointer).
  explicit FftwArray(std::size_t n = 0)
      : p(static_cast<T*>(fftw_malloc(sizeof(T) * std::max<std::size_t>(n, 1)))) {
    if (!p) throw std::bad_alloc();
  }
  ~FftwArray() { fftw_free(p); }
  FftwArray(const FftwArray&) = delete;
  FftwArray& operator=(const FftwArray&) = delete;
};

struct OwnedPlan {
  fftw_plan p = nullptr;
  OwnedPlan() = default;
  OwnedPlan(const OwnedPlan&) = delete;
  OwnedPlan& operator=(const OwnedPlan&) = delete;
  ~OwnedPlan() {
    if (p) {
      std::lock_guard lock(planner_mutex());
      fftw_destroy_plan(p);
    }
  }
};

}  // namespace caps::ft
