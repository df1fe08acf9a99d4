/*
 * tile_trace.h: the tile-trace task: camera rays through a tile's pixels, shading with direct
 * lighting, and indirect light from the cache (lookup; on a miss, irradiance_evaluate and then
 * cache_insert) or from the path-traced reference.
 */
#pragma once
#include "accel/surface.h"
#include "tasks/frame_context.h"

namespace icr {

void trace_tile(const FrameContext& frame, const Tile& tile);

// Indirect irradiance at a surface point from the cache, computing a record on a miss.
Vec3 cached_indirect(const FrameContext& frame, const SurfacePoint& sp, uint32_t level, ThreadStats& stats);

}  // namespace icr
