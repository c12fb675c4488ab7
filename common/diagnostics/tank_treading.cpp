#include "diagnostics/tank_treading.hpp"

#include <cmath>
#include <numbers>

namespace caps {

int TankTreadingTracker::pick_marker(const Points& x, const Vec3& centre) {
  double r = 0.0;
  for (const auto& p : x) r = std::max(r, (p - centre).norm());
  const Vec3 top = centre + Vec3(0, r, 0);
  int best = 0;
  for (int n = 1; n < static_cast<int>(x.size()); ++n)
    if ((x[n] - top).squaredNorm() < (x[best] - top).squaredNorm()) best = n;
  return best;
}

void TankTreadingTracker::sample(double t, const Points& x, const Vec3& centre) {
  const Vec3 d = x[marker_] - centre;
  const double raw = std::atan2(d.y(), d.x());
  if (!started_) {
    started_ = true;
    theta0_ = theta_ = raw;
    t_prev_ = t_last_rev_ = t;
    return;
  }
  // Unwrap: the change between samples is taken in (−π, π].
  double dtheta = raw - std::remainder(theta_, 2 * std::numbers::pi);
  dtheta = std::remainder(dtheta, 2 * std::numbers::pi);
  const double theta_new = theta_ + dtheta;
  // A revolution completes when the clockwise angle travelled passes the next multiple of 2π.
  const double target = theta0_ - 2 * std::numbers::pi * (turns_ + 1);
  if (theta_new <= target && theta_ > target) {
    const double s = (theta_ - target) / (theta_ - theta_new);
    const double t_rev = t_prev_ + s * (t - t_prev_);
    periods_.push_back(t_rev - t_last_rev_);
    t_last_rev_ = t_rev;
    ++turns_;
  }
  theta_ = theta_new;
  t_prev_ = t;
}

HeldPeriod::HeldPeriod(int turns, bool capsule, const Points& x, const Vec3& centre)
    : turns_(turns), capsule_(capsule), from_start_(TankTreadingTracker::pick_marker(x, centre)) {}

bool HeldPeriod::sample(double t, const Points& x, const Vec3& centre, bool steady) {
  if (capsule_) from_start_.sample(t, x, centre);
  if (steady_) {
    from_steady_.sample(t, x, centre);
  } else if (steady) {
    steady_ = true;
    if (!capsule_ || turns_ == 0) return true;
    from_steady_ = TankTreadingTracker(TankTreadingTracker::pick_marker(x, centre));
    from_steady_.sample(t, x, centre);
    return false;
  }
  return steady_ && static_cast<int>(from_steady_.periods().size()) >= turns_;
}

double HeldPeriod::period() const {
  const auto& p = turns_ == 0 ? from_start_.periods() : from_steady_.periods();
  return capsule_ && !p.empty() ? p.back() : std::nan("");
}

double TankTreadingTracker::revolutions() const {
  return (theta0_ - theta_) / (2 * std::numbers::pi);
}

}  // namespace caps
