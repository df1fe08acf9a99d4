/*
 * pixel_irradiance.h: one cache lookup per pixel and surface (--lookups pixel). Interpolated
 * irradiance varies far more slowly than a pixel: a pixel's camera samples that hit the surface
 * of its last lookup take that lookup's value instead of interpolating again.
 *
 * A sample at (x, n) takes the value where
 *  - x lies within kPixelReuseFootprints pixel footprints of the lookup's point, and
 *  - the lookup's heaviest record (largest weight) is valid at (x, n) itself: Ward's whole
 *    test (weights.h), at the sample's own point and normal.
 * The second rule keeps the cache's computation exact: the sample's own lookup would have hit
 * (that record alone makes it a hit), so no record is made or missed that a lookup per sample
 * would not make: the same records, in the same order at 1 thread. Only the value differs, by
 * the irradiance's change across a pixel (gradient-corrected: a small fraction of the noise;
 * measured in perf/results/lookups.md).
 *
 * One per pixel, kept through adaptive sampling's rounds; a miss or a sample elsewhere looks up
 * as usual and its answer replaces the pixel's.
 */
#pragma once
#include "cache/record.h"
#include "cache/weights.h"

namespace icr {

// How near the point of the pixel's lookup a sample must hit, in pixel footprints there: a
// pixel's samples lie within about 1.4 footprints of each other on a surface facing the camera.
constexpr float kPixelReuseFootprints = 1.5f;

class PixelIrradiance {
 public:
  // The answer of a lookup at x that hit, and its heaviest valid record (null: none is kept).
  void remember(Vec3 x, float footprint, Vec3 irradiance, const Record* heaviest) {
    known_ = heaviest != nullptr;
    if (!known_) return;
    point_ = x;
    reach2_ = (kPixelReuseFootprints * footprint) * (kPixelReuseFootprints * footprint);
    irradiance_ = irradiance;
    anchor_position_ = heaviest->position;
    anchor_normal_ = heaviest->normal;
    anchor_radius_ = heaviest->radius;
  }

  // The remembered irradiance, where it answers a sample at (x, n) (see above).
  bool answers(Vec3 x, Vec3 n, float accuracy, Vec3& irradiance) const {
    if (!known_) return false;
    const Vec3 d = x - point_;
    if (dot(d, d) > reach2_) return false;
    if (beyond_reach(x, anchor_position_, anchor_radius_, accuracy) ||
        valid_weight(x, n, anchor_position_, anchor_normal_, anchor_radius_, accuracy) == 0)
      return false;
    irradiance = irradiance_;
    return true;
  }

 private:
  bool known_ = false;
  Vec3 point_{0}, irradiance_{0};
  float reach2_ = 0;
  Vec3 anchor_position_{0}, anchor_normal_{0};
  float anchor_radius_ = 0;
};

}  // namespace icr
