/*
 * deterministic_frame.h: the passes of one deterministic frame (--deterministic): the same
 * image, records and cache for any thread count and cache variant, run after run.
 *
 * A frame is a sequence of passes, each run by run_deterministic_pass (the shared cache read
 * only, every tile with its own records) and closed by publish_records (tile order, then
 * creation order). The overture is coarse to fine, as in Ward's original overture: strides of
 * the tile size, half of it, ... down to 2 pixels, so that most records come from passes whose
 * samples lie far apart and rarely compute one spot twice. The finest stride is half the free
 * mode's (4): the final pass's records cannot be shared between tiles, so the overture should
 * leave it less to do (a stride of 1 would save few more records than it costs; perf/determinism).
 */
#pragma once
#include <vector>

#include "render/cluster.h"
#include "tasks/pass_context.h"

namespace icr {

constexpr int kDeterministicFinestStride = 2;

// The overture strides coarse to fine: the largest power-of-two multiple of the finest stride
// within the tile (a stride above the tile samples the same pixels as the tile's own), halved
// down to kDeterministicFinestStride.
std::vector<int> deterministic_overture_strides(int tile);

// Renders final_pass.film: the overture passes at `overture_strides` (none: no overture),
// then the final pass, publishing each pass's records into final_pass.cache (when there is one)
// at its end. Over several ranks of `cluster`, each pass's tiles are shared out among them and
// their records gathered before publishing, and rank 0's film ends up the whole image.
// Returns the overture's seconds.
double render_deterministic_frame(const PassContext& final_pass, const std::vector<int>& overture_strides,
                                  Cluster& cluster);

}  // namespace icr
