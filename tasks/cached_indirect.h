/*
 * cached_indirect.h: indirect irradiance at a surface point through the cache: a lookup, and
 * on a miss the irradiance-evaluate task followed by the cache-insert step. Camera hits
 * (tile_trace) and, with more than one bounce, the hemisphere rays of deeper records call it.
 */
#pragma once
#include "accel/surface.h"
#include "cache/candidates.h"
#include "tasks/pass_context.h"

namespace icr {

// How far from the point of its gather a pixel's candidate set serves lookups, in pixel
// footprints at that point (more where the surface is seen at a grazing angle): a pixel's
// camera samples on one surface lie within about 1.4 of each other. Lookups beyond it walk
// the octree as usual, so it changes no result, only the cost: a larger ball answers more
// samples, but every lookup then weighs more candidates. Measured on the benchmark Cornell
// box: 1.5 answers 96% of the camera samples' lookups and gave the cheapest lookups (1.0 and
// 2.0 cost more).
constexpr float kCandidateReachPixels = 1.5f;

// `level` is the bounce level (0 at camera hits); `stats` is the calling thread's;
// `chain_length`: see cache_insert (camera hits seen through mirrors or glass).
// `nearby`: the candidate set of the pixel being shaded (null: walk the octree). A lookup it
// covers is answered from it; the first lookup of a pixel, and the first after a record was
// made, gathers it afresh (so a record made by one sample is seen by the next, as in a walk).
Vec3 cached_indirect(const PassContext& pass, const SurfacePoint& sp, uint32_t level, ThreadStats& stats,
                     float chain_length = 0, CandidateSet* nearby = nullptr);

}  // namespace icr
