/*
 * pixel_irradiance.h: one cache lookup per pixel and surface (--lookups pixel). Interpolated
 * irradiance varies far more slowly than a pixel: a pixel's camera samples that hit the surface
 * of its last lookup take that lookup's value instead of interpolating again.
 *
 * A sample at (x, n) takes the value where
 *  - x lies within kPixelReuseFootprints of the pixel's footprints on the surface (stretched
 *    where it is seen at a grazing angle) of the lookup's point, and
 *  - the lookup's anchor (its valid record whose validity reaches farthest beyond the lookup's
 *    point, CandidateSet::interpolate) is valid at (x, n) itself: Ward's whole test
 *    (weights.h), at the sample's own point and normal.
 * The second rule keeps the cache's computation exact: the sample's own lookup would have hit
 * (that record alone makes it a hit), so no record is made or missed that a lookup per sample
 * would not make: with fixed sampling, the same records in the same order at 1 thread (with
 * adaptive sampling a pixel's values decide how many samples it takes, so a pixel at the noise
 * threshold may take another batch). Only the value differs, by the irradiance's change across
 * a pixel (a small fraction of the pixel noise: test_pixel_candidates, perf/results/lookups.md).
 *
 * One per pixel, kept through adaptive sampling's rounds; a miss or a sample elsewhere looks up
 * as usual and its answer replaces the pixel's.
 */
#pragma once
#include "cache/record.h"
#include "cache/weights.h"

namespace icr {

// How near the point of the pixel's lookup a sample must hit, in footprints on the surface: a
// pixel's samples lie within about 1.4 of each other; a wider reach takes few more answers for
// a larger image difference (perf/lookups).
constexpr float kPixelReuseFootprints = 1.5f;

class PixelIrradiance {
 public:
  // The answer of a lookup at x that hit, and its anchor (null: nothing is kept). `footprint`:
  // the pixel's on the surface at x.
  void remember(Vec3 x, float footprint, Vec3 irradiance, const Record* anchor) {
    known_ = anchor != nullptr;
    if (!known_) return;
    point_ = x;
    reach2_ = (kPixelReuseFootprints * footprint) * (kPixelReuseFootprints * footprint);
    irradiance_ = irradiance;
    anchor_position_ = anchor->position;
    anchor_normal_ = anchor->normal;
    anchor_radius_ = anchor->radius;
  }

  // The remembered irradiance, where it answers a sample at (x, n) (see above).
  bool answers(Vec3 x, Vec3 n, float accuracy, Vec3& irradiance) const {
    if (!known_) return false;
    const Vec3 d = x - point_;
    if (dot(d, d) > reach2_) return false;
    if (lookup_weight(x, n, anchor_position_, anchor_normal_, anchor_radius_, accuracy) == 0) return false;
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
