/*
 * cached_indirect.h: indirect irradiance at a surface point through the cache: a lookup, and
 * on a miss the irradiance-evaluate task followed by the cache-insert step. Camera hits
 * (tile_trace) and, with more than one bounce, the hemisphere rays of deeper records call it.
 */
#pragma once
#include "accel/surface.h"
#include "tasks/pass_context.h"

namespace icr {

// `level` is the bounce level (0 at camera hits); `stats` is the calling thread's;
// `chain_length`: see cache_insert (camera hits seen through mirrors or glass).
Vec3 cached_indirect(const PassContext& pass, const SurfacePoint& sp, uint32_t level, ThreadStats& stats,
                     float chain_length = 0);

}  // namespace icr
