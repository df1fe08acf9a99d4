/*
 * pixel_estimate.h: one pixel's running estimate for adaptive sampling (--noise-threshold T):
 * the mean radiance of its camera samples, and the running variance of their luminance
 * (Welford's update), from which the standard error of the mean follows.
 *
 * A pixel has converged when the standard error of its mean luminance is at most T times its
 * mean luminance, that mean floored at kDarkFloor: without the floor a nearly black pixel, whose
 * relative error stays large however many samples it takes, would always take the maximum,
 * though its absolute error is already below what any display shows.
 */
#pragma once
#include <cmath>

#include "core/math.h"

namespace icr {

class PixelEstimate {
 public:
  static constexpr double kDarkFloor = 0.05;  // radiance; a mid-grey pixel is about 0.2

  void add(Vec3 radiance) {
    ++count_;
    sum_ += radiance;
    const double y = double(luminance(radiance));
    const double delta = y - mean_y_;
    mean_y_ += delta / double(count_);
    m2_ += delta * (y - mean_y_);
  }
  int count() const { return count_; }
  Vec3 mean() const { return count_ ? sum_ * (1.0f / float(count_)) : Vec3(0); }
  // The standard error of the mean luminance (0 for fewer than two samples).
  double standard_error() const {
    return count_ > 1 ? std::sqrt(m2_ / double(count_ - 1) / double(count_)) : 0.0;
  }
  bool converged(double threshold) const {
    return count_ > 1 && standard_error() <= threshold * std::max(mean_y_, kDarkFloor);
  }

 private:
  int count_ = 0;
  Vec3 sum_;
  double mean_y_ = 0, m2_ = 0;
};

// Adaptive sampling's schedule for a maximum of `max_spp` samples: every pixel takes
// adaptive_min_samples() first, then is tested after every adaptive_batch() more
// (tasks/tile_trace.cpp). 8 first samples, not 16: on the benchmark Cornell box at --spp 64
// a first round of 16 cost 1.3x the render time of 8 for 0.9x its RMSE (perf/quality).
inline int adaptive_min_samples(int max_spp) { return std::min(max_spp, std::max(8, max_spp / 8)); }
inline int adaptive_batch(int max_spp) { return std::max(4, max_spp / 16); }

}  // namespace icr
