/*
 * irradiance_evaluate.cpp: see irradiance_evaluate.h.
 */
#include "tasks/irradiance_evaluate.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "gi/record_compute.h"
#include "tasks/tile_trace.h"

namespace icr {

Record evaluate_irradiance(const FrameContext& frame, const SurfacePoint& sp, uint32_t level) {
  const RenderSettings& settings = frame.shading.settings;
  HemisphereSamples samples = make_hemisphere_samples(settings.rays_per_record);
  const uint32_t seed = record_seed(sp.p, level, settings.seed);

  const bool deeper_bounces = int(level) + 1 < settings.bounces;
  const DeeperIndirect deeper = [&frame](const SurfacePoint& h, uint32_t deeper_level) {
    return cached_indirect(frame, h, deeper_level, frame.stats->local());
  };
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, samples.layout.theta, 4), [&](const tbb::blocked_range<int>& rows) {
      RayCounts counts;
      gather_hemisphere_rows(frame.shading, sp, level, seed, rows.begin(), rows.end(), deeper_bounces ? &deeper : nullptr,
                             samples, counts);
      frame.stats->local().rays += counts;
    });
  });
  return record_from_samples(samples, Frame(sp.ns), sp.p);
}

}  // namespace icr
