/*
 * cached_indirect.cpp: see cached_indirect.h.
 */
#include "tasks/cached_indirect.h"

#include <chrono>

#include "tasks/cache_insert.h"
#include "tasks/irradiance_evaluate.h"

namespace icr {

Vec3 cached_indirect(const PassContext& pass, const SurfacePoint& sp, uint32_t level, ThreadStats& stats) {
  using Clock = std::chrono::steady_clock;
  Vec3 e;
  const bool timed = (stats.lookups & 15) == 0;  // time 1 lookup in 16: clock reads cost more than a hit
  const auto start = timed ? Clock::now() : Clock::time_point();
  ++stats.lookups;
  const bool found = pass.cache->lookup(sp.p, sp.ns, level, e);
  if (timed) stats.interpolate_seconds += 16 * std::chrono::duration<double>(Clock::now() - start).count();
  if (found) {
    ++stats.interpolated;
    return e;
  }
  const auto record_start = Clock::now();
  // Deeper bounces: a record's hemisphere hits take their own indirect light from the cache.
  const DeeperIndirect deeper = [&pass](const SurfacePoint& hit, uint32_t deeper_level) {
    return cached_indirect(pass, hit, deeper_level, pass.stats->local());
  };
  const bool deeper_bounces = int(level) + 1 < pass.shading.settings.bounces;
  Record record = evaluate_irradiance(pass, sp, level, deeper_bounces ? &deeper : nullptr);
  record.level = level;
  cache_insert(pass, record);
  ++stats.records_created;  // still this thread: the evaluation ran isolated
  stats.record_seconds += std::chrono::duration<double>(Clock::now() - record_start).count();
  return record.irradiance;
}

}  // namespace icr
