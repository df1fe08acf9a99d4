/*
 * tile_trace.h: the tile-trace task: camera rays through a tile's pixels, shading with direct
 * lighting, and indirect light from the cache (lookup; on a miss, irradiance_evaluate and then
 * cache_insert) or from the path-traced reference.
 */
#pragma once
#include "accel/surface.h"
#include "tasks/pass_context.h"

namespace icr {

void trace_tile(const PassContext& pass, const Tile& tile);

}  // namespace icr
