#pragma once
// A one-line progress report on stderr: simulated time, steps, time per step and ETA.
#include <chrono>
#include <cstdio>

namespace caps {

class Progress {
 public:
  Progress(double t0, double t_end, bool quiet) : t0_(t0), t_end_(t_end), quiet_(quiet) {}
  void update(double t, long step, const char* extra = "") {
    const double wall = seconds();
    if (quiet_ || wall - last_ < 1.0) return;
    last_ = wall;
    const double done = (t - t0_) / (t_end_ - t0_);
    const double eta = done > 0 ? wall * (1 - done) / done : 0.0;
    std::fprintf(stderr, "\rt = %8.3f / %g  step %7ld  %7.3f s/step  ETA %6.0f s %s   ", t, t_end_,
                 step, step > 0 ? wall / step : 0.0, eta, extra);
    std::fflush(stderr);
  }
  void finish() const {
    if (!quiet_) std::fprintf(stderr, "\n");
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  double t0_, t_end_;
  bool quiet_;
  double last_ = -1e9;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace caps
