/*
 * cached_indirect.h: indirect irradiance at a surface point through the cache: a lookup, and
 * on a miss the irradiance-evaluate task followed by the cache-insert step. Camera hits
 * (tile_trace) and, with more than one bounce, the hemisphere rays of deeper records call it.
 */
#pragma once
#include "accel/surface.h"
#include "cache/camera_lookups.h"
#include "tasks/pass_context.h"

namespace icr {

// `level` is the bounce level (0 at camera hits); `stats` is the calling thread's;
// `chain_length`: see cache_insert (camera hits seen through mirrors or glass).
// `camera` (camera hits, level 0 only; null: walk the octree): a lookup one of the tile's sets
// covers is answered from it; one none covers, and the first after this thread made a record,
// gathers the least recently used set afresh around the lookup's point (so a record made by one
// sample is seen by the next, as in a walk), or walks (NearbySets, cache/camera_lookups.h). With a pixel, its last
// answers serve where pixel_irradiance.h says.
Vec3 cached_indirect(const PassContext& pass, const SurfacePoint& sp, uint32_t level, ThreadStats& stats,
                     float chain_length = 0, CameraLookups* camera = nullptr);

}  // namespace icr
