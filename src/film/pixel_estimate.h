/*
 * pixel_estimate.h: one pixel's running estimate for adaptive sampling (--noise-threshold T):
 * the mean radiance of its camera samples, and the running variance of their luminance
 * (Welford's update), from which the standard error of the mean follows.
 *
 * A pixel has converged when the standard error of its mean luminance as a screen shows it (the
 * linear error times the sRGB transfer's slope at the mean, core/color.h) is at most T times the
 * displayed mean, that floored at kDisplayFloor. On a screen a dark pixel's noise is magnified
 * (the slope is 12.92 near black against 0.5 at white), so dark pixels take the samples that
 * hide their grain; the floor keeps a nearly black pixel, whose relative error stays large
 * however many samples it takes, from always taking the maximum: its grain is then below
 * T * kDisplayFloor in display values.
 */
#pragma once
#include <cmath>

#include "core/color.h"
#include "core/math.h"

namespace icr {

class PixelEstimate {
 public:
  static constexpr double kDisplayFloor = 0.1;  // a displayed value; linear 0.01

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
  // The standard error as a screen shows it.
  double display_error() const { return standard_error() * linear_to_srgb_slope(std::max(mean_y_, 0.0)); }
  bool converged(double threshold) const {
    return count_ > 1 &&
           display_error() <= threshold * std::max(double(linear_to_srgb(float(std::max(mean_y_, 0.0)))), kDisplayFloor);
  }

 private:
  int count_ = 0;
  Vec3 sum_;
  double mean_y_ = 0, m2_ = 0;
};

// Adaptive sampling's schedule for a maximum of `max_spp` samples: every pixel takes
// adaptive_min_samples() first, then is tested after every adaptive_batch() more
// (tasks/tile_trace.cpp). 8 first samples: a first round of 16 costs more render time than
// the error it saves (perf/quality).
inline int adaptive_min_samples(int max_spp) { return std::min(max_spp, std::max(8, max_spp / 8)); }
inline int adaptive_batch(int max_spp) { return std::max(4, max_spp / 16); }

}  // namespace icr
