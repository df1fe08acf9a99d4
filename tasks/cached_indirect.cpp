/*
 * cached_indirect.cpp: see cached_indirect.h.
 */
#include "tasks/cached_indirect.h"

#include <algorithm>
#include <chrono>

#include "core/clock.h"
#include "tasks/cache_insert.h"
#include "tasks/irradiance_evaluate.h"

namespace icr {
namespace {

// What a timed interval costs beyond the work inside it (the tail of one clock read and the
// head of the next: about 30 ns on this host's kvm-clock, a fifth of a lookup): the smallest
// of many back-to-back intervals, measured once and subtracted from each timed lookup.
double clock_overhead_seconds() {
  static const double overhead = [] {
    double least = 1.0;
    for (int i = 0; i < 256; ++i) {
      const auto a = Clock::now();
      const auto b = Clock::now();
      least = std::min(least, std::chrono::duration<double>(b - a).count());
    }
    return least;
  }();
  return overhead;
}

}  // namespace

Vec3 cached_indirect(const PassContext& pass, const SurfacePoint& sp, uint32_t level, ThreadStats& stats,
                     float chain_length) {
  Vec3 e;
  const bool timed = (stats.lookups & 15) == 0;  // time 1 lookup in 16: clock reads cost more than a hit
  const auto start = timed ? Clock::now() : Clock::time_point();
  ++stats.lookups;
  const bool found = pass.cache->lookup(sp.p, sp.ns, level, e);
  if (timed) {
    const double seconds = seconds_since(start) - clock_overhead_seconds();
    stats.interpolate_seconds += 16 * std::max(0.0, seconds);
  }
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
  cache_insert(pass, record, chain_length);
  ++stats.records_created;  // still this thread: the evaluation ran isolated
  stats.record_seconds += seconds_since(record_start);
  return record.irradiance;
}

}  // namespace icr
