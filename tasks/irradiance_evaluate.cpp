/*
 * irradiance_evaluate.cpp: see irradiance_evaluate.h.
 */
#include "tasks/irradiance_evaluate.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "gi/hessian.h"

namespace icr {

namespace {

Record record_by_metric(const PassContext& pass, const HemisphereSamples& samples, const SurfacePoint& sp) {
  Record r = record_from_samples(samples, Frame(sp.ns), sp.p);
  if (pass.shading.settings.error_metric == ErrorMetric::hessian)
    r.radius = hessian_radius(samples, !pass.shading.scene.material(sp.tri).faint_diffuse());
  return r;
}

}  // namespace

Record evaluate_irradiance(const PassContext& pass, const SurfacePoint& sp, uint32_t level, const DeeperIndirect* deeper) {
  const RenderSettings& settings = pass.shading.settings;
  HemisphereSamples samples = make_hemisphere_samples(settings.rays_per_record);
  const uint32_t seed = record_seed(sp.p, level, settings.seed);
  if (deeper && pass.tile_records) {
    // Deterministic pass: the deeper lookups read and grow the tile's records, so the rows
    // run in order on this thread (the pass's other tiles keep the threads busy).
    RayCounts counts;
    gather_hemisphere_rows(pass.shading, sp, level, seed, 0, samples.layout.theta, deeper, samples, counts);
    refine_bright_strata(pass.shading, sp, level, seed, deeper, samples, counts);
    pass.stats->local().rays += counts;
    return record_by_metric(pass, samples, sp);
  }
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, samples.layout.theta, 4), [&](const tbb::blocked_range<int>& rows) {
      RayCounts counts;
      gather_hemisphere_rows(pass.shading, sp, level, seed, rows.begin(), rows.end(), deeper, samples, counts);
      pass.stats->local().rays += counts;
    });
  });
  // The strata next to bright ones, once every row has its first rays (record_compute.h).
  RayCounts counts;
  refine_bright_strata(pass.shading, sp, level, seed, deeper, samples, counts);
  pass.stats->local().rays += counts;
  return record_by_metric(pass, samples, sp);
}

}  // namespace icr
