#pragma once
// Tank-treading period (the paper's Fig. 5b): a marker node on the membrane circles the
// centroid in the x–y plane (clockwise for u = γ̇y, whose vorticity is −γ̇ ẑ). The tracker
// unwraps the marker's angle and records the time of each completed revolution, interpolated
// linearly between samples; period k is the time between revolutions k − 1 and k.
#include <vector>

#include "types.hpp"

namespace caps {

class TankTreadingTracker {
 public:
  // The marker is the node nearest to centre + (0, r, 0): the top of the shear plane.
  static int pick_marker(const Points& x, const Vec3& centre);

  explicit TankTreadingTracker(int marker = 0) : marker_(marker) {}
  int marker() const { return marker_; }
  void sample(double t, const Points& x, const Vec3& centre);
  const std::vector<double>& periods() const { return periods_; }
  double revolutions() const;  // completed fraction of turns since the first sample

 private:
  int marker_;
  bool started_ = false;
  double theta0_ = 0.0, theta_ = 0.0, t_prev_ = 0.0, t_last_rev_ = 0.0;
  int turns_ = 0;
  std::vector<double> periods_;
};

// The stop rule and the period of a held (quasi-steady) point, the same for both solvers. With
// run.turns = 0 the point stops when the steadiness test is met, and its period is the last
// full turn since t = 0 (the start from the sphere included; NaN before one turn). With
// run.turns = n > 0 a capsule runs on after the test is met until n full turns, timed from that
// moment with a marker picked then, are complete; its period is the last of them (NaN when
// t_end comes first). Drops have no period and stop at steadiness.
class HeldPeriod {
 public:
  HeldPeriod(int turns, bool capsule, const Points& x, const Vec3& centre);
  // One sample; steady: the steadiness test is met at this sample. True: the point may stop.
  bool sample(double t, const Points& x, const Vec3& centre, bool steady);
  bool steady() const { return steady_; }
  double period() const;

 private:
  int turns_;
  bool capsule_, steady_ = false;
  TankTreadingTracker from_start_, from_steady_;
};

}  // namespace caps
