/*
 * irradiance_evaluate.h: the task run on a cache miss: trace a record's hemisphere rays and
 * turn them into a record (irradiance, harmonic-mean distance, gradients). The rows of strata
 * are a parallel_for inside an isolated region, so idle threads can help with a record near
 * the end of a frame while the waiting thread never picks up an unrelated tile meanwhile.
 * In a deterministic pass with deeper bounces the rows run in order instead (see the .cpp).
 */
#pragma once
#include "accel/surface.h"
#include "cache/record.h"
#include "gi/record_compute.h"
#include "tasks/pass_context.h"

namespace icr {

// `deeper` gives the indirect light at hemisphere hits (null: one bounce, direct light only).
Record evaluate_irradiance(const PassContext& pass, const SurfacePoint& sp, uint32_t level, const DeeperIndirect* deeper);

}  // namespace icr
