/*
 * cached_indirect.h: indirect irradiance at a surface point through the cache: a lookup, and
 * on a miss the irradiance-evaluate task followed by the cache-insert step. Camera hits
 * (tile_trace) and, with more than one bounce, the hemisphere rays of deeper records call it.
 */
#pragma once
#include "accel/surface.h"
#include "cache/candidates.h"
#include "tasks/pass_context.h"
#include "tasks/pixel_irradiance.h"

namespace icr {

// How far from the point of its gather a candidate set serves lookups, in pixel footprints at
// that point (more where the surface is seen at a grazing angle). It changes no result, only
// the cost: a larger ball serves more samples (of this pixel and the next ones along the row)
// between gathers, but every lookup then weighs more candidates. Measured on the benchmark
// Cornell box with the set kept from pixel to pixel: 2 and 3 gave the cheapest lookups (1.5:
// 2.5x the gathers; 4: more candidates than the gathers saved).
constexpr float kCandidateReachPixels = 3.0f;

// What a camera sample's lookup may answer from (LookupMode): its tile's candidate set (null:
// walk the octree) and its pixel's last answer (null: interpolate every sample).
struct CameraLookups {
  CandidateSet* nearby = nullptr;
  PixelIrradiance* pixel = nullptr;
};

// `level` is the bounce level (0 at camera hits); `stats` is the calling thread's;
// `chain_length`: see cache_insert (camera hits seen through mirrors or glass).
// `camera` (camera hits, level 0 only; null: walk the octree): a lookup the tile's set covers is
// answered from it; one it does not cover, and the first after this thread made a record,
// gathers it afresh around the lookup's point (so a record made by one sample is seen by the
// next, as in a walk). With a pixel, its last answer serves where pixel_irradiance.h says.
Vec3 cached_indirect(const PassContext& pass, const SurfacePoint& sp, uint32_t level, ThreadStats& stats,
                     float chain_length = 0, CameraLookups* camera = nullptr);

}  // namespace icr
