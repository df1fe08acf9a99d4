/*
 * path_tracer.h: the brute-force reference for --gi path. It estimates exactly the transport
 * the cache approximates: indirect diffuse irradiance with `bounces` bounces, next-event
 * estimation at every vertex, emission counted only through direct lighting, and the sky, as
 * in the cache, through escaping rays wherever a further bounce follows (Lights::Sky). Like the
 * cache's hemisphere rays, its rays see only a surface's diffuse part Kd (mirrors, glass and
 * glossy lobes are followed from the camera only: gi/camera_path.h; no caustics).
 */
#pragma once
#include "accel/surface.h"
#include "core/rng.h"
#include "gi/context.h"

namespace icr {

// One-sample estimate of the indirect irradiance at `sp` with `bounces` diffuse bounces. The
// first direction comes from the unit-square sample `first` (a pixel spreads it over its
// samples: tasks/tile_trace.cpp), the rest from rng.
struct UnitSquareSample {
  float u, v;
};
Vec3 path_indirect_irradiance(const ShadingContext& ctx, const SurfacePoint& sp, int bounces, UnitSquareSample first,
                              Rng& rng, RayCounts& counts);

}  // namespace icr
